// SPDX-License-Identifier: Apache-2.0
// Minimal Value Change Dump (IEEE 1364 VCD) writer for the cycle model's optional trace.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace ldc {
namespace rtl {

/// Writes a VCD file: declare signals, end the header, then per clock set the time and report
/// values; only changes are written. One clock = 10 time units (clk rises at t, falls at t + 5).
class VcdWriter {
 public:
  /// Opens `path` for writing; ldc::Error (kOutput) naming the file if it cannot.
  VcdWriter(const std::string& path, const std::string& top);
  ~VcdWriter();
  VcdWriter(const VcdWriter&) = delete;
  VcdWriter& operator=(const VcdWriter&) = delete;

  /// Declares a signal of 1..64 bits; returns its handle. Only before end_header().
  int add(const std::string& name, int width);
  void end_header();
  /// Starts clock `cycle`: writes the rising edge (and the falling edge of the previous clock).
  void begin_cycle(std::uint64_t cycle);
  /// Records the value of signal `id` in the current clock (written only if it changed).
  void set(int id, std::uint64_t value) {
    Signal& s = signals_[static_cast<std::size_t>(id)];
    if (s.known && s.value == value) return;
    s.known = true;
    s.value = value;
    emit(s);
  }
  /// Flushes and closes; ldc::Error (kOutput) if the file could not be written completely.
  void close();

 private:
  struct Signal {
    std::string name, code;
    int width = 1;
    std::uint64_t value = 0;
    bool known = false;
  };
  void emit(const Signal& s);
  std::string path_;
  std::string top_;
  std::FILE* file_ = nullptr;
  std::vector<Signal> signals_;
  int clk_ = -1;
  bool header_done_ = false;
  std::vector<char> buffer_;
};

}  // namespace rtl
}  // namespace ldc
