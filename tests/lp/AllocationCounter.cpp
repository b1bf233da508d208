#include "tests/lp/AllocationCounter.h"

#include <cstdlib>
#include <new>

namespace lptest {
std::atomic<bool> gCountAllocations{false};
std::atomic<long> gAllocations{0};
}  // namespace lptest

// Every form of the ordinary global new/delete is replaced, not only the two plain ones: under
// AddressSanitizer the forms left out are the sanitizer's, and a nothrow new (std::stable_sort's
// temporary buffer) freed by our delete is an alloc-dealloc mismatch. (The aligned forms are
// left to the runtime as a pair.)
namespace {

void* countedMalloc(std::size_t size) noexcept {
  if (lptest::gCountAllocations.load(std::memory_order_relaxed)) ++lptest::gAllocations;
  return std::malloc(size ? size : 1);
}

}  // namespace

void* operator new(std::size_t size) {
  if (void* p = countedMalloc(size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return ::operator new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return countedMalloc(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return countedMalloc(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
