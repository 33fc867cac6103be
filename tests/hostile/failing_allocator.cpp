// The failing allocator of failing_allocator.h: the replaced global operator
// new / delete (all variants) and the libxml2 hooks, over malloc.
#include "failing_allocator.h"

#include <libxml/xmlmemory.h>

#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <new>

namespace oom {
namespace {

bool armed = false;
Kind armed_kind = Kind::operator_new;
long fail_at = 0;  // 1-based index of the allocation to fail; 0: none
Mode armed_mode = Mode::once;
Count count;

// Counts one allocation; true when it is the one to fail.
bool should_fail(Kind kind) {
    if (!armed || kind != armed_kind) return false;
    ++count.allocations;
    if (fail_at == 0 || count.allocations < fail_at) return false;
    if (armed_mode == Mode::once && count.allocations != fail_at) return false;
    count.failed = true;
    ++count.failures;
    return true;
}

void* allocate(std::size_t n, std::size_t align) {
    if (should_fail(Kind::operator_new)) return nullptr;
    if (n == 0) n = 1;
    if (align <= alignof(std::max_align_t)) return std::malloc(n);
    return std::aligned_alloc(align, (n + align - 1) / align * align);
}

void* allocate_or_throw(std::size_t n, std::size_t align) {
    void* p = allocate(n, align);
    if (p == nullptr) throw std::bad_alloc();
    return p;
}

volatile int hook_depth = 0;  // read by a signal handler

struct InHook {
    InHook() { hook_depth = hook_depth + 1; }
    ~InHook() { hook_depth = hook_depth - 1; }
    InHook(const InHook&) = delete;
    InHook& operator=(const InHook&) = delete;
};

void* xml_malloc(std::size_t n) {
    const InHook in;
    return should_fail(Kind::libxml) ? nullptr : std::malloc(n);
}
void* xml_realloc(void* p, std::size_t n) {
    const InHook in;
    return should_fail(Kind::libxml) ? nullptr : std::realloc(p, n);
}
char* xml_strdup(const char* s) {
    const InHook in;
    return should_fail(Kind::libxml) ? nullptr : ::strdup(s);
}
void xml_free(void* p) {
    const InHook in;
    std::free(p);
}

}  // namespace

bool in_libxml_hook() { return hook_depth > 0; }

void install_libxml_hooks() { xmlGcMemSetup(xml_free, xml_malloc, xml_malloc, xml_realloc, xml_strdup); }

void arm(Kind kind, long n, Mode mode) {
    count = Count{};
    armed_kind = kind;
    armed_mode = mode;
    fail_at = n;
    armed = true;
}

Count disarm() {
    armed = false;
    return count;
}

}  // namespace oom

constexpr std::size_t kPlain = alignof(std::max_align_t);

void* operator new(std::size_t n) { return oom::allocate_or_throw(n, kPlain); }
void* operator new[](std::size_t n) { return oom::allocate_or_throw(n, kPlain); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return oom::allocate(n, kPlain); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return oom::allocate(n, kPlain); }
void* operator new(std::size_t n, std::align_val_t a) {
    return oom::allocate_or_throw(n, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t n, std::align_val_t a) {
    return oom::allocate_or_throw(n, static_cast<std::size_t>(a));
}
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
    return oom::allocate(n, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
    return oom::allocate(n, static_cast<std::size_t>(a));
}

void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
