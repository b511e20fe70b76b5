// decimateMinMax, the display decimation of the raw-log view: every bucket's extremes survive, at
// most two points per bucket, time order kept, NaN skipped. MinMaxIndex and the decimation from it
// (what the view runs on every frame of a pan): the same points as the scan, bit for bit, for
// random ranges and bucket counts, ties, NaN runs, irregular and repeated times. Data: synthetic
// curves made here.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <span>

#include "core/base/Decimation.h"

namespace apsida::core {
namespace {

TEST(Decimation, KeepsEveryBucketsExtremesAndAtMostTwoPointsPerBucket) {
    const std::size_t n = 200000, buckets = 500;
    std::vector<double> t(n), v(n);
    std::mt19937_64 rng(7);
    std::normal_distribution<double> noise(0.0, 1.0);
    for (std::size_t i = 0; i < n; ++i) {
        t[i] = 0.01 * static_cast<double>(i);
        v[i] = std::sin(t[i] / 50.0) + 0.1 * noise(rng);
    }
    v[12345] = 40.0;  // spikes a plain stride would miss
    v[150001] = -40.0;
    v[777] = std::nan("");
    const DecimatedSeries d = decimateMinMax(t, v, buckets);
    ASSERT_EQ(d.time.size(), d.value.size());
    EXPECT_LE(d.time.size(), 2 * buckets);
    EXPECT_TRUE(std::is_sorted(d.time.begin(), d.time.end()));
    EXPECT_EQ(*std::max_element(d.value.begin(), d.value.end()), 40.0);
    EXPECT_EQ(*std::min_element(d.value.begin(), d.value.end()), -40.0);
    for (double x : d.value)
        EXPECT_FALSE(std::isnan(x));

    // Per bucket: the output holds the bucket's min and max and no more than two points.
    // The same bucket arithmetic as the implementation, so that boundary samples agree.
    const double perSecond = static_cast<double>(buckets) / (t.back() - t.front());
    std::vector<double> lo(buckets, INFINITY), hi(buckets, -INFINITY);
    std::vector<int> count(buckets, 0);
    const auto bucket = [&](double time) {
        return std::min(buckets - 1, static_cast<std::size_t>((time - t.front()) * perSecond));
    };
    for (std::size_t i = 0; i < n; ++i) {
        if (std::isnan(v[i]))
            continue;
        lo[bucket(t[i])] = std::min(lo[bucket(t[i])], v[i]);
        hi[bucket(t[i])] = std::max(hi[bucket(t[i])], v[i]);
    }
    std::vector<double> outLo(buckets, INFINITY), outHi(buckets, -INFINITY);
    for (std::size_t k = 0; k < d.time.size(); ++k) {
        const std::size_t b = bucket(d.time[k]);
        ++count[b];
        outLo[b] = std::min(outLo[b], d.value[k]);
        outHi[b] = std::max(outHi[b], d.value[k]);
    }
    for (std::size_t b = 0; b < buckets; ++b) {
        EXPECT_LE(count[b], 2) << "bucket " << b;
        EXPECT_EQ(outLo[b], lo[b]) << "bucket " << b;
        EXPECT_EQ(outHi[b], hi[b]) << "bucket " << b;
    }
}

TEST(Decimation, ShortInputComesBackWithoutItsNaNs) {
    const std::vector<double> t{0, 1, 2, 3}, v{1, std::nan(""), 3, 4};
    const DecimatedSeries d = decimateMinMax(t, v, 10);
    EXPECT_EQ(d.time, (std::vector<double>{0, 2, 3}));
    EXPECT_EQ(d.value, (std::vector<double>{1, 3, 4}));
    EXPECT_TRUE(decimateMinMax({}, {}, 10).time.empty());
}

TEST(Decimation, AConstantCurveGivesOnePointPerBucket) {
    std::vector<double> t(10000), v(10000, 2.5);
    for (std::size_t i = 0; i < t.size(); ++i)
        t[i] = static_cast<double>(i);
    EXPECT_EQ(decimateMinMax(t, v, 100).time.size(), 100U);
}

/// A curve with what can trip an index up: ties (values rounded to a coarse grid), NaN alone and
/// in runs longer than a block, ±0, infinities, and times that repeat and jump.
void awkwardCurve(std::size_t n, std::uint64_t seed, std::vector<double>& t,
                  std::vector<double>& v) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    t.assign(n, 0.0);
    v.assign(n, 0.0);
    double time = 3.0;
    for (std::size_t i = 0; i < n; ++i) {
        const double r = u(rng);
        time += r < 0.05 ? 0.0 : (r < 0.06 ? 7.5 : 0.01);  // repeated samples, gaps
        t[i] = time;
        v[i] = std::round(8.0 * std::sin(0.001 * static_cast<double>(i)) + 3.0 * u(rng));
    }
    for (std::size_t i = n / 3; i < n / 3 + 100; ++i)
        v[i] = std::nan("");
    for (std::size_t k = 0; k < n / 500; ++k)
        v[static_cast<std::size_t>(u(rng) * static_cast<double>(n))] = std::nan("");
    v[n / 2] = -0.0;
    v[n / 2 + 1] = 0.0;
    v[n / 5] = INFINITY;
    v[n / 7] = -INFINITY;
}

TEST(Decimation, TheIndexFindsTheExtremesAScanFinds) {
    std::vector<double> t, v;
    awkwardCurve(20011, 3, t, v);
    const MinMaxIndex index(v);
    std::mt19937_64 rng(5);
    for (int trial = 0; trial < 3000; ++trial) {
        std::size_t a = rng() % (v.size() + 1), b = rng() % (v.size() + 1);
        if (trial % 3 == 0)
            b = std::min(v.size(), a + rng() % 100);  // short ranges, within a block or two
        if (a > b)
            std::swap(a, b);
        std::size_t lo = MinMaxIndex::npos, hi = MinMaxIndex::npos;
        for (std::size_t i = a; i < b; ++i) {
            if (std::isnan(v[i]))
                continue;
            if (lo == MinMaxIndex::npos || v[i] < v[lo])
                lo = i;
            if (hi == MinMaxIndex::npos || v[i] > v[hi])
                hi = i;
        }
        const auto [l, h] = index.extremes(a, b);
        ASSERT_EQ(l, lo) << "[" << a << ", " << b << ")";
        ASSERT_EQ(h, hi) << "[" << a << ", " << b << ")";
    }
    std::vector<double> nan(100, std::nan(""));
    const MinMaxIndex none(nan);
    EXPECT_EQ(none.extremes(0, 100).first, MinMaxIndex::npos);
    EXPECT_EQ(MinMaxIndex().extremes(0, 10).second, MinMaxIndex::npos);
}

TEST(Decimation, FromTheIndexIsTheScanBitForBit) {
    std::vector<double> t, v;
    awkwardCurve(300007, 11, t, v);
    const MinMaxIndex index(v);
    std::mt19937_64 rng(13);
    const std::span<const double> time(t), values(v);
    for (int trial = 0; trial < 400; ++trial) {
        std::size_t a = rng() % t.size(), b = rng() % (t.size() + 1);
        if (trial % 4 == 0)
            a = 0, b = t.size();  // the whole log
        if (a > b)
            std::swap(a, b);
        const std::size_t buckets = trial % 5 == 0 ? 1 + rng() % 20 : 1 + rng() % 2500;
        const DecimatedSeries scan =
            decimateMinMax(time.subspan(a, b - a), values.subspan(a, b - a), buckets);
        const DecimatedSeries fast = decimateMinMax(time, index, a, b, buckets);
        ASSERT_EQ(fast.time.size(), scan.time.size())
            << "[" << a << ", " << b << ") in " << buckets;
        for (std::size_t k = 0; k < scan.time.size(); ++k) {
            ASSERT_EQ(std::signbit(fast.value[k]), std::signbit(scan.value[k]));
            ASSERT_EQ(fast.time[k], scan.time[k]) << k;
            ASSERT_EQ(fast.value[k], scan.value[k]) << k;
        }
    }
    EXPECT_TRUE(decimateMinMax(time, index, 5, 5, 100).time.empty());
    EXPECT_TRUE(decimateMinMax(time, index, 0, t.size(), 0).time.empty());
}

}  // namespace
}  // namespace apsida::core
