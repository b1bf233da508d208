#include "tests/lp/AllocationCounter.h"

#include <cstdlib>
#include <new>

namespace lptest {
std::atomic<bool> gCountAllocations{false};
std::atomic<long> gAllocations{0};
}  // namespace lptest

void* operator new(std::size_t size) {
  if (lptest::gCountAllocations.load(std::memory_order_relaxed)) ++lptest::gAllocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
