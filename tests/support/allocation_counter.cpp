// SPDX-License-Identifier: MIT
// Counting replacements of the global allocation functions, for the no-allocation tests: every
// form of operator new/delete and, on glibc without AddressSanitizer, malloc/calloc/realloc
// (SUNDIALS is C and allocates with malloc, which a counting operator new never sees). Link this
// file only into a no-allocation test executable (it replaces the allocator process-wide).
#include "allocation_counter.hpp"

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_new_calls{0};     // operator new / new[] (every form)
std::atomic<long> g_malloc_calls{0};  // malloc / calloc / realloc (incl. those of operator new)

void count(std::atomic<long>& c) noexcept {
  if (g_counting.load(std::memory_order_relaxed)) c.fetch_add(1, std::memory_order_relaxed);
}
void* counted_new(std::size_t n) noexcept {
  count(g_new_calls);
  return std::malloc(n ? n : 1);
}
void* counted_aligned_new(std::size_t n, std::align_val_t a) noexcept {
  count(g_new_calls);
  const std::size_t al = static_cast<std::size_t>(a);
  return std::aligned_alloc(al, (n + al - 1) / al * al);
}
// not inlined into a delete-expression, where GCC would see free() on a new'ed pointer
[[gnu::noinline]] void release(void* p) noexcept {
  std::free(p);
}
}  // namespace

void* operator new(std::size_t n) {
  if (void* p = counted_new(n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  if (void* p = counted_new(n)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  return counted_new(n);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  return counted_new(n);
}
void* operator new(std::size_t n, std::align_val_t a) {
  if (void* p = counted_aligned_new(n, a)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) {
  if (void* p = counted_aligned_new(n, a)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  release(p);
}
void operator delete[](void* p) noexcept {
  release(p);
}
void operator delete(void* p, std::size_t) noexcept {
  release(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  release(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  release(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  release(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  release(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  release(p);
}

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define AUG_TEST_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define AUG_TEST_ASAN 1
#endif

#if defined(__GLIBC__) && !defined(AUG_TEST_ASAN)
// glibc exports its allocator under these names too; an executable's malloc interposes the one
// every shared library (SUNDIALS, libstdc++) calls.
#define AUG_TEST_COUNTS_MALLOC 1
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* malloc(std::size_t n) noexcept {
  count(g_malloc_calls);
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t size) noexcept {
  count(g_malloc_calls);
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t n) noexcept {
  count(g_malloc_calls);
  return __libc_realloc(p, n);
}
}

#else

#endif

namespace aug::test {

bool counts_malloc() noexcept {
#if defined(AUG_TEST_COUNTS_MALLOC)
  return true;
#else
  return false;  // under ASan its allocator must stay in charge
#endif
}

void start_counting() noexcept {
  g_new_calls = 0;
  g_malloc_calls = 0;
  g_counting = true;
}

Allocations stop_counting() noexcept {
  g_counting = false;
  return current_count();
}

Allocations current_count() noexcept {
  return {g_new_calls.load(), g_malloc_calls.load()};
}

}  // namespace aug::test
