// Counts every heap allocation of the program, for the "no allocation inside a step" checks of
// tests/allocation_test.cpp and bench/speed, and makes allocations and thread starts fail on
// demand, for the "all or nothing" checks: link counting_malloc.cpp into the executable.
#pragma once

#include <atomic>

namespace pointmass_test {

/// Allocations so far: every malloc, calloc, realloc and aligned allocation, which Eigen
/// (aligned_malloc) and operator new both reach. Under AddressSanitizer only the main thread's
/// are counted (the runtime allocates bookkeeping for each new thread through the same hook).
std::atomic<long>& AllocationCount();

/// Failures on demand work here (not under AddressSanitizer, whose runtime owns malloc).
bool CanInjectFailures();
/// The n-th allocation from now (n >= 1) returns null, once; 0 cancels.
void FailNthAllocation(long n);
/// The n-th thread start from now (pthread_create, n >= 1) fails with EAGAIN, once; 0 cancels.
void FailNthThreadStart(long n);

}  // namespace pointmass_test
