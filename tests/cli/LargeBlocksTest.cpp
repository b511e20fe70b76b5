// The programs' operator new (app/LargeBlocks.cpp): every size comes back usable and is given
// back; a block of 1 MiB or more lies on a mapping of its own, 2 MiB-aligned, advised as huge
// pages ("hg" in /proc/self/smaps), holding at most 1 MiB more than asked (plus its header page),
// and is unmapped when deleted; a size that cannot be had throws std::bad_alloc (nullptr with
// nothrow). Under a sanitizer the file builds to nothing and only the round trips are checked.

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <memory>
#include <new>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace {

#if defined(__linux__) && !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
constexpr bool kLargeBlocks = true;
#else
constexpr bool kLargeBlocks = false;
#endif

constexpr std::size_t kMiB = std::size_t{1} << 20;

struct Mapping {
    std::uintptr_t begin = 0, end = 0;
    std::string flags;  // VmFlags
};

/// The mapping of /proc/self/smaps that holds address a.
std::optional<Mapping> mappingOf(const void* a) {
    const auto at = reinterpret_cast<std::uintptr_t>(a);
    std::ifstream smaps("/proc/self/smaps");
    std::string line;
    std::optional<Mapping> found;
    while (std::getline(smaps, line)) {
        unsigned long long b = 0, e = 0;
        char dash = 0;
        std::istringstream head(line);
        if (head >> std::hex >> b >> dash >> e && dash == '-') {
            if (found)
                return found;
            if (at >= b && at < e)
                found = Mapping{static_cast<std::uintptr_t>(b), static_cast<std::uintptr_t>(e), {}};
            continue;
        }
        if (found && line.rfind("VmFlags:", 0) == 0)
            found->flags = line.substr(8);
    }
    return found;
}

TEST(LargeBlocks, EverySizeRoundTrips) {
    for (std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{100}, kMiB - 1, kMiB,
                          kMiB + 1, 2 * kMiB, 2 * kMiB + 4096, 3 * kMiB + kMiB / 2, 64 * kMiB}) {
        std::unique_ptr<unsigned char[]> p(new unsigned char[n + 1]);
        for (std::size_t i = 0; i <= n; i += 997)
            p[i] = static_cast<unsigned char>(i * 31U);
        p[n] = 0xA5;
        for (std::size_t i = 0; i < n; i += 997)
            ASSERT_EQ(p[i], static_cast<unsigned char>(i * 31U)) << n;
        EXPECT_EQ(p[n], 0xA5) << n;
        std::vector<double> v(n / 8 + 2, 1.5);
        v.back() = 2.5;
        EXPECT_EQ(v.front() + v.back(), 4.0);
        auto* q = new (std::nothrow) int[n / 4 + 1];
        ASSERT_NE(q, nullptr);
        q[n / 4] = 7;
        delete[] q;
    }
}

TEST(LargeBlocks, ASizeThatCannotBeHadThrows) {
    if (!kLargeBlocks)
        GTEST_SKIP() << "a sanitizer's operator new (AddressSanitizer stops the program instead)";
    // the functions themselves: a new-expression whose block is unused may be left out
    const std::size_t absurd = std::size_t{1} << 62;
    EXPECT_THROW(::operator delete(::operator new(absurd)), std::bad_alloc);
    void* p = ::operator new(absurd, std::nothrow);
    EXPECT_EQ(p, nullptr);
    ::operator delete(p);
}

TEST(LargeBlocks, ALargeBlockLiesOnHugePagesOfItsOwn) {
    if (!kLargeBlocks)
        GTEST_SKIP() << "a sanitizer's operator new";
    struct Case {
        std::size_t bytes;
        std::size_t body;  // the pages that hold it: the tail made a whole huge page if >= 1 MiB
    };
    for (const Case c :
         {Case{kMiB, 2 * kMiB}, Case{2 * kMiB, 2 * kMiB},
          Case{2 * kMiB + kMiB / 2, 2 * kMiB + kMiB / 2}, Case{3 * kMiB + kMiB / 4, 4 * kMiB},
          Case{16 * kMiB + 100, 16 * kMiB + 4096}}) {
        std::vector<double> v(c.bytes / sizeof(double));
        const auto a = reinterpret_cast<std::uintptr_t>(v.data());
        EXPECT_EQ(a % (2 * kMiB), 0u) << c.bytes;
        const std::optional<Mapping> m = mappingOf(v.data());
        ASSERT_TRUE(m) << c.bytes;
        // the advised pages are a mapping of their own (the header page before them is not)
        EXPECT_EQ(m->begin, a) << c.bytes;
        EXPECT_EQ(m->end - a, c.body) << c.bytes;
        EXPECT_NE(m->flags.find(" hg"), std::string::npos) << m->flags << ", " << c.bytes;
    }
}

/// The resident memory of the process [bytes] (/proc/self/statm).
std::size_t residentBytes() {
    std::ifstream statm("/proc/self/statm");
    std::size_t size = 0, resident = 0;
    statm >> size >> resident;
    return resident * 4096;
}

TEST(LargeBlocks, ADeletedLargeBlockIsGivenBack) {
    if (!kLargeBlocks)
        GTEST_SKIP() << "a sanitizer's operator new";
    const std::size_t before = residentBytes();
    auto* p = new unsigned char[64 * kMiB];
    std::memset(p, 1, 64 * kMiB);
    const std::size_t held = residentBytes();
    EXPECT_GE(held, before + 63 * kMiB);
    delete[] p;
    EXPECT_LE(residentBytes(), held - 63 * kMiB);
}

TEST(LargeBlocks, SmallBlocksComeFromMalloc) {
    if (!kLargeBlocks)
        GTEST_SKIP() << "a sanitizer's operator new";
    // malloc's blocks share their mapping (the heap) with others: none starts a mapping of its
    // own a page after a header, so delete gives them to free.
    std::vector<std::unique_ptr<char[]>> small;
    for (int i = 0; i < 1000; ++i)
        small.emplace_back(new char[static_cast<std::size_t>(16 + i * 37)]);
    const std::optional<Mapping> m = mappingOf(small[500].get());
    ASSERT_TRUE(m);
    EXPECT_GT(m->end - m->begin, std::size_t{16 + 500 * 37} + 4096);
}

}  // namespace
