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
namespace pointmass_test {
bool CanInjectFailures() { return false; }
void FailNthAllocation(long) {}
void FailNthThreadStart(long) {}
}  // namespace pointmass_test
#else
#include <dlfcn.h>
#include <pthread.h>

#include <cerrno>

namespace {
std::atomic<long> g_failAllocationAt{0}, g_failThreadAt{0}, g_threadStarts{0};
/// True when this allocation is the one to fail.
bool FailsNow() {
  const long at = g_failAllocationAt.load(std::memory_order_relaxed);
  if (at == 0 || pointmass_test::AllocationCount().load(std::memory_order_relaxed) != at)
    return false;
  g_failAllocationAt.store(0, std::memory_order_relaxed);
  return true;
}
}  // namespace

namespace pointmass_test {
bool CanInjectFailures() { return true; }
void FailNthAllocation(long n) { g_failAllocationAt = n ? AllocationCount().load() + n : 0; }
void FailNthThreadStart(long n) { g_failThreadAt = n ? g_threadStarts.load() + n : 0; }
}  // namespace pointmass_test

extern "C" int pthread_create(pthread_t* thread, const pthread_attr_t* attr, void* (*start)(void*),
                              void* argument) {
  using Create = int (*)(pthread_t*, const pthread_attr_t*, void* (*)(void*), void*);
  static const Create real = reinterpret_cast<Create>(dlsym(RTLD_NEXT, "pthread_create"));
  if (++g_threadStarts == g_failThreadAt.load()) {
    g_failThreadAt = 0;
    return EAGAIN;
  }
  return real(thread, attr, start, argument);
}

extern "C" void* __libc_malloc(std::size_t);
extern "C" void* __libc_calloc(std::size_t, std::size_t);
extern "C" void* __libc_realloc(void*, std::size_t);
extern "C" void* __libc_memalign(std::size_t, std::size_t);
extern "C" void* malloc(std::size_t n) {
  pointmass_test::AllocationCount().fetch_add(1, std::memory_order_relaxed);
  if (FailsNow()) return nullptr;
  return __libc_malloc(n);
}
extern "C" void* calloc(std::size_t n, std::size_t s) {
  pointmass_test::AllocationCount().fetch_add(1, std::memory_order_relaxed);
  if (FailsNow()) return nullptr;
  return __libc_calloc(n, s);
}
extern "C" void* realloc(void* p, std::size_t n) {
  pointmass_test::AllocationCount().fetch_add(1, std::memory_order_relaxed);
  if (FailsNow()) return nullptr;
  return __libc_realloc(p, n);
}
extern "C" int posix_memalign(void** p, std::size_t a, std::size_t n) {
  pointmass_test::AllocationCount().fetch_add(1, std::memory_order_relaxed);
  if (FailsNow()) return 12;
  *p = __libc_memalign(a, n);
  return *p ? 0 : 12;
}
extern "C" void* aligned_alloc(std::size_t a, std::size_t n) {
  pointmass_test::AllocationCount().fetch_add(1, std::memory_order_relaxed);
  if (FailsNow()) return nullptr;
  return __libc_memalign(a, n);
}
#endif

namespace pointmass_test {

std::atomic<long>& AllocationCount() {
  static std::atomic<long> count{0};
  return count;
}

}  // namespace pointmass_test
