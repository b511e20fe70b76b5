// decimateMinMax, the display decimation of the raw-log view: every bucket's extremes survive, at
// most two points per bucket, time order kept, NaN skipped. Data: synthetic curves made here.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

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

}  // namespace
}  // namespace apsida::core
