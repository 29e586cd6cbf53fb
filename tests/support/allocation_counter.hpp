// SPDX-License-Identifier: MIT
#pragma once
// Counting the heap allocations of a piece of code (tests/support/allocation_counter.cpp replaces
// the global allocator; link it only into no-allocation test executables).

namespace aug::test {

struct Allocations {
  long new_calls = 0;     ///< operator new / new[] (every form)
  long malloc_calls = 0;  ///< malloc / calloc / realloc, when counts_malloc()
};

/// Whether malloc & co. are counted too (glibc without AddressSanitizer).
bool counts_malloc() noexcept;
/// Zeroes the counts and starts counting.
void start_counting() noexcept;
/// Stops counting; the counts stay readable through current_count().
Allocations stop_counting() noexcept;
Allocations current_count() noexcept;

/// Counts the allocations made while f() runs.
template <class F>
Allocations counting(F&& f) {
  start_counting();
  f();
  return stop_counting();
}

}  // namespace aug::test
