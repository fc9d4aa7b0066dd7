#include "AllocationCounter.h"

#include <cstdlib>
#include <new>
#include <stdexcept>

// AddressSanitizer owns malloc: interposing it as below hands ASan memory from glibc's allocator and
// the binary aborts at start-up. Under ASan the sanitizer's own allocation hook counts instead.
#if defined(__SANITIZE_ADDRESS__)
#define ARCO_ALLOCATION_HOOKS 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ARCO_ALLOCATION_HOOKS 1
#endif
#endif

namespace {

thread_local bool tCounting = false;
thread_local std::size_t tAllocations = 0;

void countAllocation()
{
    if (tCounting)
        ++tAllocations;
}

} // namespace

#if defined(ARCO_ALLOCATION_HOOKS)

#include <cstdio>

// From <sanitizer/allocator_interface.h>, which clang ships and GCC does not, though GCC's libasan
// exports the function: a stable C interface of the sanitizer runtimes.
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*mallocHook)(const volatile void*, std::size_t),
                                                        void (*freeHook)(const volatile void*));

namespace {

// Called by ASan for every allocation, whichever function made it (malloc, new, aligned_alloc...).
void onAllocation(const volatile void*, std::size_t) { countAllocation(); }
void onFree(const volatile void*) {}

// Installed before main; a counter that cannot count must not report zero allocations.
const bool gHooksInstalled = [] {
    const bool ok = __sanitizer_install_malloc_and_free_hooks(onAllocation, onFree) != 0;
    if (!ok)
        std::fprintf(stderr, "AllocationCounter: the sanitizer refused the allocation hooks\n");
    return ok;
}();

} // namespace

#else

namespace {

void* allocate(std::size_t size)
{
    if (size == 0)
        size = 1;
    if (void* p = std::malloc(size))
        return p;
    throw std::bad_alloc();
}

void* allocateAligned(std::size_t size, std::align_val_t alignment)
{
    const std::size_t a = static_cast<std::size_t>(alignment);
    const std::size_t rounded = (size + a - 1) / a * a;
    if (void* p = std::aligned_alloc(a, rounded == 0 ? a : rounded))
        return p;
    throw std::bad_alloc();
}

const bool gHooksInstalled = true;

} // namespace

// Eigen and C code allocate with malloc, not operator new: interpose the C allocator too (glibc
// exports its own implementation as __libc_*), so nothing reaches the heap uncounted.
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);

void* malloc(std::size_t size)
{
    countAllocation();
    return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size)
{
    countAllocation();
    return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size)
{
    countAllocation();
    return __libc_realloc(p, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size)
{
    countAllocation();
    return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size)
{
    countAllocation();
    *out = __libc_memalign(alignment, size);
    return *out ? 0 : 12;  // ENOMEM
}
void* memalign(std::size_t alignment, std::size_t size)
{
    countAllocation();
    return __libc_memalign(alignment, size);
}
}

void* operator new(std::size_t size) { return allocate(size); }
void* operator new[](std::size_t size) { return allocate(size); }
void* operator new(std::size_t size, std::align_val_t a) { return allocateAligned(size, a); }
void* operator new[](std::size_t size, std::align_val_t a) { return allocateAligned(size, a); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

#endif

namespace arco::testing {

AllocationCounter::AllocationCounter() : start_(tAllocations)
{
    if (!gHooksInstalled)
        throw std::runtime_error("AllocationCounter cannot count: the allocation hooks are not installed");
    tCounting = true;
}
AllocationCounter::~AllocationCounter() { tCounting = false; }
std::size_t AllocationCounter::count() const { return tAllocations - start_; }

} // namespace arco::testing
