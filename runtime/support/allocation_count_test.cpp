#include "support/allocation_count.h"

#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

namespace {

std::atomic<long long> allocations{0};

} // namespace

#if defined(__SANITIZE_ADDRESS__)
// Under AddressSanitizer the sanitizer owns operator new: libstdc++'s own allocations reach it
// directly, so a replacement here would free them with the wrong function. Its allocation hook
// sees every allocation, from malloc and from operator new alike.
// Declared here: GCC ships the sanitizer runtime, not its interface headers.
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*onMalloc)(const volatile void*,
                                                                          std::size_t),
                                                         void (*onFree)(const volatile void*));

namespace {

void CountAllocation(const volatile void*, std::size_t) {
    ++allocations;
}

void IgnoreFree(const volatile void*) {}

// The sanitizer refuses a null hook; the count needs allocations only.
[[maybe_unused]] const int installed =
    __sanitizer_install_malloc_and_free_hooks(CountAllocation, IgnoreFree);

} // namespace
#else
// The replaceable global allocation functions ([new.delete.single]); the array forms and the
// nothrow forms forward to these by default.
void* operator new(std::size_t size) {
    ++allocations;
    if (void* p = std::malloc(size == 0 ? 1 : size)) {
        return p;
    }
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
    std::free(p);
}
#endif

long long aether::rt::AllocationCount() {
    return allocations.load();
}

TEST_CASE("the allocation counter sees heap allocations", "[support]") {
    const long long before = aether::rt::AllocationCount();
    std::vector<int> v(100);
    CHECK(aether::rt::AllocationCount() > before);
}
