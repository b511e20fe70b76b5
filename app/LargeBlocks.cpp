// Large blocks on transparent huge pages (issue 17): the replaceable global operator new and
// operator delete of the programs (apsida-cli, apsida, the benchmark probe; not the libraries).
//
// Why: a log's columns and the processing's series are blocks of megabytes. glibc maps each one
// with 4 KiB pages, and the first touch of every page is a page fault; on this project's
// virtual machines a fault costs 10–15 µs, so the 25 MB of a 1-hour log's columns alone cost
// ~6 000 faults, ~80 ms — more than their parse. Here a block of at least kLargeBytes is mapped
// on its own, its start aligned to 2 MiB, and advised MADV_HUGEPAGE (the machine's THP mode is
// `madvise`): one fault per 2 MiB. The part of a block past its last whole 2 MiB page stays on
// 4 KiB pages when it is less than 1 MiB, else is rounded up to a whole huge page: no block
// holds more than 1 MiB beyond what it asked for (the peak RSS of issue 17).
//
// Every other request goes to malloc as before. A large block is known at its release by its
// 2 MiB alignment and a tagged header in the page just before it (malloc never returns a
// pointer so aligned with such a tag in the 32 bytes before it). Built out under a sanitizer,
// which brings its own operator new; off on systems without mmap.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>

#if defined(__linux__) && !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
#define APSIDA_LARGE_BLOCKS 1
#endif

#if defined(APSIDA_LARGE_BLOCKS)
#include <sys/mman.h>

namespace {

constexpr std::size_t kPage = std::size_t{1} << 12;
constexpr std::size_t kHuge = std::size_t{1} << 21;
constexpr std::size_t kLargeBytes = std::size_t{1} << 20;
constexpr std::uint64_t kTag = 0x41707369644c4267ULL;  // "ApsidLBg"

struct Header {
    std::uint64_t tag;        // kTag ^ the block's address
    std::size_t mappedBytes;  // from the header page to the end of the block
    std::uint64_t spare[2];
};
static_assert(sizeof(Header) == 32);

std::uintptr_t roundUp(std::uintptr_t v, std::uintptr_t to) {
    return (v + to - 1) & ~(to - 1);
}

Header* headerOf(void* block) {
    return reinterpret_cast<Header*>(static_cast<char*>(block) - sizeof(Header));
}

/// A block of `bytes` (>= kLargeBytes) on pages of its own, or nullptr.
void* mapLarge(std::size_t bytes) {
    if (bytes > (std::size_t{1} << 46))
        return nullptr;
    // The pages of the block: its last partial 2 MiB page made whole when that wastes no more
    // than 1 MiB (its 4 KiB pages would be up to 256 faults), else left on 4 KiB pages.
    std::size_t body = roundUp(bytes, kPage);
    if (body % kHuge >= kHuge / 2)
        body = roundUp(body, kHuge);
    const std::size_t want = kPage + body + kHuge;
    void* m = ::mmap(nullptr, want, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (m == MAP_FAILED)
        return nullptr;
    const auto base = reinterpret_cast<std::uintptr_t>(m);
    const std::uintptr_t block = roundUp(base + kPage, kHuge);
    const std::uintptr_t keepFrom = block - kPage;
    const std::uintptr_t keepTo = block + body;
    if (keepFrom > base)
        ::munmap(m, keepFrom - base);
    if (base + want > keepTo)
        ::munmap(reinterpret_cast<void*>(keepTo), base + want - keepTo);
    if (body >= kHuge)
        ::madvise(reinterpret_cast<void*>(block), body, MADV_HUGEPAGE);
    auto* p = reinterpret_cast<void*>(block);
    Header* h = headerOf(p);
    h->tag = kTag ^ static_cast<std::uint64_t>(block);
    h->mappedBytes = kPage + body;
    return p;
}

bool isLarge(void* p) {
    const auto a = reinterpret_cast<std::uintptr_t>(p);
    return a != 0 && (a & (kHuge - 1)) == 0 && headerOf(p)->tag == (kTag ^ a);
}

void release(void* p) {
    if (p == nullptr)
        return;
    if (isLarge(p)) {
        Header* h = headerOf(p);
        const std::size_t mapped = h->mappedBytes;
        h->tag = 0;
        ::munmap(static_cast<char*>(p) - kPage, mapped);
        return;
    }
    std::free(p);
}

void* allocate(std::size_t bytes) {
    for (;;) {
        void* p = bytes >= kLargeBytes ? mapLarge(bytes) : std::malloc(bytes == 0 ? 1 : bytes);
        if (p == nullptr && bytes >= kLargeBytes)
            p = std::malloc(bytes);  // no mapping to be had: as the default would
        if (p != nullptr)
            return p;
        std::new_handler handler = std::get_new_handler();
        if (handler == nullptr)
            throw std::bad_alloc();
        handler();
    }
}

}  // namespace

void* operator new(std::size_t bytes) {
    return allocate(bytes);
}

void* operator new[](std::size_t bytes) {
    return allocate(bytes);
}

void* operator new(std::size_t bytes, const std::nothrow_t&) noexcept {
    try {
        return allocate(bytes);
    } catch (...) {
        return nullptr;
    }
}

void* operator new[](std::size_t bytes, const std::nothrow_t&) noexcept {
    try {
        return allocate(bytes);
    } catch (...) {
        return nullptr;
    }
}

void operator delete(void* p) noexcept {
    release(p);
}

void operator delete[](void* p) noexcept {
    release(p);
}

void operator delete(void* p, std::size_t) noexcept {
    release(p);
}

void operator delete[](void* p, std::size_t) noexcept {
    release(p);
}

void operator delete(void* p, const std::nothrow_t&) noexcept {
    release(p);
}

void operator delete[](void* p, const std::nothrow_t&) noexcept {
    release(p);
}

#endif
