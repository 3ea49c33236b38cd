// Counts every heap allocation of the program, for the "no allocation inside a step" checks of
// tests/allocation_test.cpp and bench/speed: link counting_malloc.cpp into the executable.
#pragma once

#include <atomic>

namespace pointmass_test {

/// Allocations so far: every malloc, calloc, realloc and aligned allocation, which Eigen
/// (aligned_malloc) and operator new both reach. Under AddressSanitizer only the main thread's
/// are counted (the runtime allocates bookkeeping for each new thread through the same hook).
std::atomic<long>& AllocationCount();

}  // namespace pointmass_test
