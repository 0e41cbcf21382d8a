// SPDX-License-Identifier: Apache-2.0
// Row bands and independent jobs on std::thread: the one threading helper of the host models.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace ldc {

/// `requested` threads (0 = std::thread::hardware_concurrency), at least 1 and at most `work`.
inline int thread_count(int requested, long long work) {
  const int n = requested > 0 ? requested : static_cast<int>(std::thread::hardware_concurrency());
  return static_cast<int>(std::max(1LL, std::min(static_cast<long long>(n), work)));
}

/// Runs fn(begin, end, band) on `bands` contiguous bands of [0, rows), band 0 on the calling
/// thread. fn must not throw.
template <class Fn>
void for_bands(int rows, int bands, Fn fn) {
  if (bands <= 1) {
    fn(0, rows, 0);
    return;
  }
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(bands - 1));
  auto edge = [&](int k) { return static_cast<int>(static_cast<long long>(rows) * k / bands); };
  for (int k = 1; k < bands; ++k) pool.emplace_back(fn, edge(k), edge(k + 1), k);
  fn(0, edge(1), 0);
  for (auto& t : pool) t.join();
}

/// Runs job(i) for i in [0, count) on `threads` workers (0 = hardware_concurrency), each taking
/// the next index; the exception of the lowest failing index is rethrown after all workers finish
/// (later indices are still run: jobs are independent).
template <class Job>
void for_each_job(std::size_t count, int threads, Job job) {
  const int n = thread_count(threads, static_cast<long long>(count));
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::vector<std::exception_ptr> errors(count);
  auto worker = [&] {
    for (std::size_t i = next++; i < count; i = next++) {
      try {
        job(i);
      } catch (...) {
        errors[i] = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int k = 1; k < n; ++k) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (failed)
    for (const std::exception_ptr& e : errors)
      if (e) std::rethrow_exception(e);
}

}  // namespace ldc
