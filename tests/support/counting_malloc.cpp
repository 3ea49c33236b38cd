// Every allocation is counted at malloc: under AddressSanitizer through its malloc hook,
// otherwise by interposing glibc's malloc family over __libc_malloc.
#include "counting_malloc.hpp"

#include <cstddef>
#include <cstdlib>

#if defined(__SANITIZE_ADDRESS__)
// GCC ships the runtime's hook but not its header (sanitizer/allocator_interface.h).
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*,
                                                                             std::size_t),
                                                         void (*free_hook)(const volatile void*));
namespace {
// Only the test's own thread is counted here: the sanitizer runtime allocates bookkeeping for each
// new thread through these hooks. (The build without sanitizers counts every thread.)
thread_local bool t_counted = false;
[[maybe_unused]] const bool g_mainCounted = (t_counted = true);
void CountMalloc(const volatile void*, std::size_t) {
  if (t_counted) pointmass_test::AllocationCount().fetch_add(1);
}
void IgnoreFree(const volatile void*) {}
[[maybe_unused]] const int g_hooks =
    __sanitizer_install_malloc_and_free_hooks(&CountMalloc, &IgnoreFree);
}  // namespace
#else
extern "C" void* __libc_malloc(std::size_t);
extern "C" void* __libc_calloc(std::size_t, std::size_t);
extern "C" void* __libc_realloc(void*, std::size_t);
extern "C" void* __libc_memalign(std::size_t, std::size_t);
extern "C" void* malloc(std::size_t n) {
  pointmass_test::AllocationCount().fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(n);
}
extern "C" void* calloc(std::size_t n, std::size_t s) {
  pointmass_test::AllocationCount().fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(n, s);
}
extern "C" void* realloc(void* p, std::size_t n) {
  pointmass_test::AllocationCount().fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, n);
}
extern "C" int posix_memalign(void** p, std::size_t a, std::size_t n) {
  pointmass_test::AllocationCount().fetch_add(1, std::memory_order_relaxed);
  *p = __libc_memalign(a, n);
  return *p ? 0 : 12;
}
extern "C" void* aligned_alloc(std::size_t a, std::size_t n) {
  pointmass_test::AllocationCount().fetch_add(1, std::memory_order_relaxed);
  return __libc_memalign(a, n);
}
#endif

namespace pointmass_test {

std::atomic<long>& AllocationCount() {
  static std::atomic<long> count{0};
  return count;
}

}  // namespace pointmass_test
