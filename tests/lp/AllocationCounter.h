// Counting global allocator of the lp_tests executable (defined in AllocationCounter.cpp, one
// operator new per executable): while gCountAllocations is set, every operator new adds one to
// gAllocations. Tests that assert "no heap allocation per sample" arm it around their loop.
#pragma once

#include <atomic>

namespace lptest {

extern std::atomic<bool> gCountAllocations;
extern std::atomic<long> gAllocations;

}  // namespace lptest
