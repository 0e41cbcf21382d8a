// SPDX-License-Identifier: Apache-2.0
// Explicit RAM and FIFO primitives of the cycle model, with per-clock port-use assertions.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace ldc {
namespace rtl {

/// A model invariant was broken (a bug in the model, never a property of the input): a second
/// use of a RAM port in one clock, a FIFO overflow, a read of a slot that does not hold the row.
class InvariantError : public std::logic_error {
 public:
  explicit InvariantError(const std::string& what) : std::logic_error("rtl model: " + what) {}
};

/// One simple-dual-port block RAM: one write port and one synchronous read port, `depth` words.
/// Each port may be used at most once per clock, and a read may not address the word written in
/// the same clock (that would depend on the RAM's read-during-write mode); both are asserted.
/// end_cycle() closes the clock.
template <class Word>
class BankRam {
 public:
  BankRam(const char* name, std::size_t depth) : name_(name), mem_(depth, Word{0}) {}

  void write(std::size_t addr, Word value) {
    if (wr_used_) fail("second write in one clock");
    if (addr >= mem_.size()) fail("write address out of range");
    if (rd_used_ && rd_addr_ == addr) fail("read and write of the same word in one clock");
    wr_used_ = true;
    wr_addr_ = addr;
    mem_[addr] = value;
  }
  Word read(std::size_t addr) {
    if (rd_used_) fail("second read in one clock");
    if (addr >= mem_.size()) fail("read address out of range");
    if (wr_used_ && wr_addr_ == addr) fail("read and write of the same word in one clock");
    rd_used_ = true;
    rd_addr_ = addr;
    return mem_[addr];
  }
  void end_cycle() { wr_used_ = rd_used_ = false; }
  std::size_t depth() const { return mem_.size(); }

 private:
  [[noreturn]] [[gnu::cold]] [[gnu::noinline]] void fail(const char* what) const {
    throw InvariantError(std::string("bank ") + name_ + ": " + what);
  }
  const char* name_;
  std::vector<Word> mem_;
  bool wr_used_ = false, rd_used_ = false;
  std::size_t wr_addr_ = 0, rd_addr_ = 0;
};

/// Synchronous FIFO of `depth` entries with an occupancy high-water mark. Push on full or pop on
/// empty is an invariant violation (the model's flow control must prevent both).
template <class T>
class Fifo {
 public:
  Fifo(const char* name, int depth) : name_(name), ring_(static_cast<std::size_t>(depth)) {
    if (depth < 1) throw std::invalid_argument(std::string(name) + ": FIFO depth must be >= 1");
  }
  int size() const { return count_; }
  int depth() const { return static_cast<int>(ring_.size()); }
  bool empty() const { return count_ == 0; }
  bool full() const { return count_ == depth(); }
  int high_water() const { return hwm_; }
  void clear_high_water() { hwm_ = count_; }
  const T& front() const {
    if (count_ == 0) fail("front of an empty FIFO");
    return ring_[head_];
  }
  void push(const T& v) {
    if (full()) fail("push on a full FIFO");
    std::size_t tail = head_ + static_cast<std::size_t>(count_);
    if (tail >= ring_.size()) tail -= ring_.size();
    ring_[tail] = v;
    if (++count_ > hwm_) hwm_ = count_;
  }
  void pop() {
    if (count_ == 0) fail("pop on an empty FIFO");
    if (++head_ == ring_.size()) head_ = 0;
    --count_;
  }
  void reset() {
    head_ = 0;
    count_ = 0;
    hwm_ = 0;
  }

 private:
  [[noreturn]] [[gnu::cold]] [[gnu::noinline]] void fail(const char* what) const {
    throw InvariantError(std::string(name_) + ": " + what);
  }
  const char* name_;
  std::vector<T> ring_;
  std::size_t head_ = 0;
  int count_ = 0;
  int hwm_ = 0;
};

}  // namespace rtl
}  // namespace ldc
