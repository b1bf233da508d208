// A counting malloc hook for the allocation checks of tests, benchmarks and the consumer project:
// interposes malloc, calloc and realloc for the whole process (operator new, Eigen, SimTK, GLPK
// and CLP all end there) and forwards them, and free, to glibc. It defines those C functions, so
// include it in exactly one translation unit of a program. Read the count with
// lpctl_support::allocations() (relaxed atomic: exact in a single-threaded loop).
#pragma once

#include <atomic>
#include <cstddef>

namespace lpctl_support {
inline std::atomic<long> gAllocations{0};
inline long allocations() { return gAllocations.load(std::memory_order_relaxed); }
}  // namespace lpctl_support

// Under AddressSanitizer (LPCTL_SANITIZE) malloc belongs to the sanitizer's allocator: defining it
// here would bypass it (and mix the two heaps), so the count comes from the sanitizer's allocation
// hook instead, which sees the same calls (operator new, malloc, calloc, realloc).
#if defined(__SANITIZE_ADDRESS__)
#define LPCTL_COUNTING_MALLOC_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define LPCTL_COUNTING_MALLOC_ASAN 1
#endif
#endif

#ifdef LPCTL_COUNTING_MALLOC_ASAN
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*)(const volatile void*, std::size_t),
                                                          void (*)(const volatile void*));
namespace lpctl_support {
inline void countAllocation(const volatile void*, std::size_t) {
  gAllocations.fetch_add(1, std::memory_order_relaxed);
}
inline void ignoreFree(const volatile void*) {}
inline const int gHookInstalled = __sanitizer_install_malloc_and_free_hooks(countAllocation, ignoreFree);
}  // namespace lpctl_support
#else
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void __libc_free(void*);
void* malloc(std::size_t n) {
  lpctl_support::gAllocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(n);
}
void* calloc(std::size_t a, std::size_t b) {
  lpctl_support::gAllocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(a, b);
}
void* realloc(void* p, std::size_t n) {
  lpctl_support::gAllocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, n);
}
void free(void* p) { __libc_free(p); }
}
#endif
