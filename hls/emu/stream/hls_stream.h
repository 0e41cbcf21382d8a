// SPDX-License-Identifier: Apache-2.0
// Simulation-only stand-in for the Vitis HLS hls::stream<T> (the C-simulation FIFO model).
//
// The vendor's csim header backs the stream with an unbounded std::deque; this one uses a
// std::vector plus a head index (compacted as it drains), which is faster for the millions of
// pixels a frame pushes through. Like Vitis csim the stream is unbounded: DEPTH is accepted for
// source compatibility but never makes the stream full.
#ifndef LDC_EMU_HLS_STREAM_H
#define LDC_EMU_HLS_STREAM_H

#include <cstddef>
#include <cstdlib>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

namespace hls {

/// FIFO channel between dataflow processes (UG1399 hls::stream; csim semantics).
template <typename T, int DEPTH = 0>
class stream {
  static_assert(DEPTH >= 0, "hls::stream: DEPTH must be >= 0");

 public:
  /// An anonymous stream, named "hls_stream.<n>" in error messages.
  stream() : name_("hls_stream." + std::to_string(next_id())) {}
  /// A named stream (the name only appears in error messages).
  explicit stream(const char* name) : name_(name) {}
  explicit stream(const std::string& name) : name_(name) {}

  stream(const stream&) = delete;
  stream& operator=(const stream&) = delete;

  /// True when nothing is waiting to be read.
  bool empty() { return head_ == data_.size(); }
  /// Never true: like Vitis csim the FIFO is unbounded, whatever DEPTH says.
  bool full() const { return false; }
  /// Number of elements waiting to be read.
  std::size_t size() { return data_.size() - head_; }

  /// Blocking read. On an empty stream (a read that would wait forever in hardware) it prints an
  /// error naming the stream on stderr and stops the program with std::abort(), as Vitis HLS C
  /// simulation stops the run: a C-sim that reads an empty stream has no meaningful result.
  T read() {
    if (head_ == data_.size()) {
      std::cerr << "ERROR: hls::stream '" << name_
                << "' is read while empty: this read would block forever in hardware; stopping "
                   "the C simulation.\n";
      std::cerr.flush();
      std::abort();
    }
    T value = std::move(data_[head_]);
    ++head_;
    compact();
    return value;
  }
  void read(T& value) { value = read(); }
  void operator>>(T& value) { value = read(); }

  /// Non-blocking read: true and the head element in `value` when one is waiting; false, with
  /// `value` left unchanged, when the stream is empty (as in Vitis C simulation).
  bool read_nb(T& value) {
    if (head_ == data_.size()) return false;
    value = read();
    return true;
  }

  /// Blocking write (never blocks: the FIFO is unbounded).
  void write(const T& value) {
    data_.push_back(value);
    const std::size_t n = data_.size() - head_;
    if (n > max_size_) max_size_ = n;
  }
  void operator<<(const T& value) { write(value); }
  /// Non-blocking write: always succeeds.
  bool write_nb(const T& value) {
    write(value);
    return true;
  }

  /// Non-vendor: the largest number of elements ever waiting (a lower bound for the FIFO depth).
  std::size_t emu_max_size() const { return max_size_; }
  /// Non-vendor: the stream's name.
  const std::string& emu_name() const { return name_; }

 private:
  static unsigned next_id() {
    static unsigned counter = 0;
    return ++counter;
  }

  // Drops consumed elements: all at once when drained, else in bulk once they dominate.
  void compact() {
    if (head_ == data_.size()) {
      data_.clear();
      head_ = 0;
    } else if (head_ >= kCompactMin && head_ * 2 >= data_.size()) {
      data_.erase(data_.begin(), data_.begin() + static_cast<std::ptrdiff_t>(head_));
      head_ = 0;
    }
  }

  static constexpr std::size_t kCompactMin = 4096;

  std::string name_;
  std::vector<T> data_;
  std::size_t head_ = 0;
  std::size_t max_size_ = 0;
};

}  // namespace hls

#endif  // LDC_EMU_HLS_STREAM_H
