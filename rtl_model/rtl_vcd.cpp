// SPDX-License-Identifier: Apache-2.0
// VCD writer: header with one scope, clock signal, binary value changes.
#include "rtl_model/rtl_vcd.h"

#include "host/util/error.h"

namespace ldc {
namespace rtl {

namespace {
/// Identifier code n in VCD's printable alphabet '!'..'~' (base 94).
std::string vcd_code(std::size_t n) {
  std::string s;
  do {
    s += static_cast<char>('!' + n % 94);
    n /= 94;
  } while (n != 0);
  return s;
}
}  // namespace

VcdWriter::VcdWriter(const std::string& path, const std::string& top)
    : path_(path), top_(top), buffer_(std::size_t{1} << 20) {
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) throw Error(path + ": cannot open the VCD trace for writing", Error::kOutput);
  std::setvbuf(file_, buffer_.data(), _IOFBF, buffer_.size());
  clk_ = add("clk", 1);
}

VcdWriter::~VcdWriter() {
  if (file_) std::fclose(file_);
}

int VcdWriter::add(const std::string& name, int width) {
  if (header_done_) throw Error(path_ + ": VCD signal '" + name + "' declared after the header");
  if (width < 1 || width > 64) throw Error("VCD signal '" + name + "' must be 1..64 bits wide");
  Signal s;
  s.name = name;
  s.width = width;
  s.code = vcd_code(signals_.size());
  signals_.push_back(s);
  return static_cast<int>(signals_.size() - 1);
}

void VcdWriter::end_header() {
  std::fprintf(file_, "$version ldc cycle model $end\n$timescale 1ns $end\n");
  std::fprintf(file_, "$scope module %s $end\n", top_.c_str());
  for (const Signal& s : signals_)
    std::fprintf(file_, "$var wire %d %s %s $end\n", s.width, s.code.c_str(), s.name.c_str());
  std::fprintf(file_, "$upscope $end\n$enddefinitions $end\n");
  header_done_ = true;
}

void VcdWriter::begin_cycle(std::uint64_t cycle) {
  const unsigned long long t = static_cast<unsigned long long>(cycle) * 10ull;
  if (cycle > 0) {
    std::fprintf(file_, "#%llu\n", t - 5ull);
    set(clk_, 0);
  }
  std::fprintf(file_, "#%llu\n", t);
  set(clk_, 1);
}

void VcdWriter::emit(const Signal& s) {
  if (s.width == 1) {
    std::fputc(s.value ? '1' : '0', file_);
    std::fputs(s.code.c_str(), file_);
    std::fputc('\n', file_);
    return;
  }
  char bits[72];
  int n = 0;
  bits[n++] = 'b';
  int top = s.width - 1;
  while (top > 0 && ((s.value >> top) & 1u) == 0) --top;  // VCD allows dropping leading zeros
  for (int b = top; b >= 0; --b) bits[n++] = ((s.value >> b) & 1u) ? '1' : '0';
  bits[n++] = ' ';
  bits[n] = '\0';
  std::fputs(bits, file_);
  std::fputs(s.code.c_str(), file_);
  std::fputc('\n', file_);
}

void VcdWriter::close() {
  if (!file_) return;
  const bool bad = std::ferror(file_) != 0;
  const bool close_failed = std::fclose(file_) != 0;
  file_ = nullptr;
  if (bad || close_failed) throw Error(path_ + ": writing the VCD trace failed", Error::kOutput);
}

}  // namespace rtl
}  // namespace ldc
