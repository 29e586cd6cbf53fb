// SPDX-License-Identifier: MIT
#pragma once
// The apps' one thread pool: aug_sim's runs, aug_mc's draws and aug_tune's evaluation cases.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace aug::apps {

/// Calls task(i) once for each i in [first, count) on up to `jobs` threads, this one included,
/// handing out the indices in increasing order. After a task throws no further index is handed
/// out; once every thread has joined, the exception of the lowest failing index is rethrown (the
/// same one for any number of threads). A thread the system cannot start leaves fewer workers.
template <class Task>
void parallel_for(std::size_t first, std::size_t count, unsigned jobs, Task&& task) {
  if (first >= count) return;
  std::atomic<std::size_t> next{first};
  std::atomic<bool> failed{false};
  std::mutex mu;
  std::size_t error_at = count;
  std::exception_ptr error;
  const auto work = [&] {
    for (std::size_t i; !failed && (i = next++) < count;) {
      try {
        task(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mu);
        if (i < error_at) error_at = i, error = std::current_exception();
        failed = true;
      }
    }
  };
  const std::size_t n = std::max<std::size_t>(1, std::min<std::size_t>(jobs, count - first));
  std::vector<std::thread> threads;
  for (std::size_t k = 1; k < n; ++k) {
    try {
      threads.emplace_back(work);
    } catch (const std::system_error&) {
      break;
    }
  }
  work();
  for (auto& t : threads)
    t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace aug::apps
