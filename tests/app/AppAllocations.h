// The heap allocations counted in app_tests so far (tests/support/CountingMalloc.h, included
// once for the executable in tests/app/CountingMallocHook.cpp). Exact in a single-threaded loop:
// read it before and after the code under test.
#pragma once

namespace lpctl_test {
long appAllocations();
}  // namespace lpctl_test
