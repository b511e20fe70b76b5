#include "core/base/Decimation.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace apsida::core {

DecimatedSeries decimateMinMax(std::span<const double> time, std::span<const double> values,
                               std::size_t buckets) {
    DecimatedSeries out;
    const std::size_t n = std::min(time.size(), values.size());
    if (n == 0 || buckets == 0)
        return out;
    const auto keep = [&](std::size_t i) {
        out.time.push_back(time[i]);
        out.value.push_back(values[i]);
    };
    if (n <= 2 * buckets) {
        for (std::size_t i = 0; i < n; ++i)
            if (!std::isnan(values[i]))
                keep(i);
        return out;
    }
    out.time.reserve(2 * buckets);
    out.value.reserve(2 * buckets);
    const double t0 = time[0];
    const double span = time[n - 1] - t0;
    const double perSecond = span > 0.0 ? static_cast<double>(buckets) / span : 0.0;
    const auto bucketOf = [&](std::size_t i) {
        const auto b = static_cast<std::size_t>(std::max(0.0, (time[i] - t0) * perSecond));
        return std::min(b, buckets - 1);
    };
    std::size_t i = 0;
    while (i < n) {
        const std::size_t b = bucketOf(i);
        std::size_t lo = n, hi = n;  // indices of the bucket's min and max
        for (; i < n && bucketOf(i) == b; ++i) {
            const double v = values[i];
            if (std::isnan(v))
                continue;
            if (lo == n || v < values[lo])
                lo = i;
            if (hi == n || v > values[hi])
                hi = i;
        }
        if (lo == n)
            continue;
        keep(std::min(lo, hi));
        if (lo != hi)
            keep(std::max(lo, hi));
    }
    return out;
}

}  // namespace apsida::core

namespace apsida::core {

namespace {

constexpr std::uint32_t kNone = UINT32_MAX;

/// The running extremes of a range: the first index of the minimum and of the maximum. The order
/// in which candidates come does not matter: a tie goes to the smaller index.
struct Extremes {
    std::span<const double> v;
    std::size_t lo = MinMaxIndex::npos, hi = MinMaxIndex::npos;

    void takeLo(std::size_t i) {
        if (lo == MinMaxIndex::npos || v[i] < v[lo] || (v[i] == v[lo] && i < lo))
            lo = i;
    }
    void takeHi(std::size_t i) {
        if (hi == MinMaxIndex::npos || v[i] > v[hi] || (v[i] == v[hi] && i < hi))
            hi = i;
    }
    void scan(std::size_t begin, std::size_t end) {
        // The extreme values first (a comparison with NaN is false: NaN is passed over), then
        // the first sample equal to each: the one the scan in order keeps. Without a value
        // other than NaN the minimum stays +inf and no sample equals it.
        double mn = std::numeric_limits<double>::infinity(), mx = -mn;
        for (std::size_t i = begin; i < end; ++i) {
            mn = v[i] < mn ? v[i] : mn;
            mx = v[i] > mx ? v[i] : mx;
        }
        std::size_t first = begin;
        while (first < end && !(v[first] == mn))
            ++first;
        if (first < end)
            takeLo(first);
        first = begin;
        while (first < end && !(v[first] == mx))
            ++first;
        if (first < end)
            takeHi(first);
    }
};

}  // namespace

MinMaxIndex::MinMaxIndex(std::span<const double> values) : values_(values) {
    const std::size_t n = values.size();
    if (n == 0 || n >= kNone)
        return;
    const auto index = [](std::size_t i) {
        return i == npos ? kNone : static_cast<std::uint32_t>(i);
    };
    const std::size_t blocks = (n + kBlock - 1) / kBlock;
    lo_.emplace_back(blocks);
    hi_.emplace_back(blocks);
    for (std::size_t b = 0; b < blocks; ++b) {
        Extremes e{values};
        e.scan(b * kBlock, std::min(n, (b + 1) * kBlock));
        lo_[0][b] = index(e.lo);
        hi_[0][b] = index(e.hi);
    }
    while (lo_.back().size() > 1) {
        const std::vector<std::uint32_t>& lo = lo_.back();
        const std::vector<std::uint32_t>& hi = hi_.back();
        std::vector<std::uint32_t> upLo((lo.size() + 1) / 2), upHi(upLo.size());
        for (std::size_t j = 0; j < upLo.size(); ++j) {
            Extremes e{values};
            for (std::size_t c = 2 * j; c < std::min(lo.size(), 2 * j + 2); ++c) {
                if (lo[c] != kNone)
                    e.takeLo(lo[c]);
                if (hi[c] != kNone)
                    e.takeHi(hi[c]);
            }
            upLo[j] = index(e.lo);
            upHi[j] = index(e.hi);
        }
        lo_.push_back(std::move(upLo));
        hi_.push_back(std::move(upHi));
    }
}

std::pair<std::size_t, std::size_t> MinMaxIndex::extremes(std::size_t begin,
                                                          std::size_t end) const {
    end = std::min(end, values_.size());
    Extremes e{values_};
    if (begin >= end)
        return {npos, npos};
    std::size_t l = (begin + kBlock - 1) / kBlock, r = end / kBlock;  // whole blocks [l, r)
    if (lo_.empty() || l >= r) {
        e.scan(begin, end);
        return {e.lo, e.hi};
    }
    e.scan(begin, l * kBlock);
    e.scan(r * kBlock, end);
    for (std::size_t level = 0; l < r; ++level, l /= 2, r /= 2) {
        const auto take = [&](std::size_t node) {
            if (lo_[level][node] != kNone)
                e.takeLo(lo_[level][node]);
            if (hi_[level][node] != kNone)
                e.takeHi(hi_[level][node]);
        };
        if (l % 2 == 1)
            take(l++);
        if (r % 2 == 1)
            take(--r);
    }
    return {e.lo, e.hi};
}

std::vector<std::size_t> bucketStarts(std::span<const double> time, std::size_t begin,
                                      std::size_t end, std::size_t buckets) {
    std::vector<std::size_t> starts;
    end = std::min(end, time.size());
    if (begin >= end || end - begin <= 2 * buckets || buckets == 0)
        return starts;
    starts.reserve(buckets);
    // The scan's bucket arithmetic, to the bit: bucketOf is monotone in the sample, so each
    // bucket is one run of samples, and its end is found by bisection.
    const double t0 = time[begin];
    const double span = time[end - 1] - t0;
    const double perSecond = span > 0.0 ? static_cast<double>(buckets) / span : 0.0;
    const auto bucketOf = [&](std::size_t i) {
        const auto b = static_cast<std::size_t>(std::max(0.0, (time[i] - t0) * perSecond));
        return std::min(b, buckets - 1);
    };
    for (std::size_t i = begin; i < end;) {
        starts.push_back(i);
        const std::size_t b = bucketOf(i);
        std::size_t lo = i + 1, hi = end;  // the first sample of a later bucket, in [lo, hi]
        while (lo < hi) {
            const std::size_t mid = lo + (hi - lo) / 2;
            if (bucketOf(mid) == b)
                lo = mid + 1;
            else
                hi = mid;
        }
        i = lo;
    }
    return starts;
}

DecimatedSeries decimateRuns(std::span<const double> time, const MinMaxIndex& index,
                             std::span<const std::size_t> starts, std::size_t end) {
    const std::span<const double> values = index.values();
    DecimatedSeries out;
    out.time.reserve(2 * starts.size());
    out.value.reserve(2 * starts.size());
    const auto keep = [&](std::size_t k) {
        out.time.push_back(time[k]);
        out.value.push_back(values[k]);
    };
    for (std::size_t r = 0; r < starts.size(); ++r) {
        const auto [mn, mx] =
            index.extremes(starts[r], r + 1 < starts.size() ? starts[r + 1] : end);
        if (mn == MinMaxIndex::npos)
            continue;
        keep(std::min(mn, mx));
        if (mn != mx)
            keep(std::max(mn, mx));
    }
    return out;
}

DecimatedSeries decimateMinMax(std::span<const double> time, const MinMaxIndex& index,
                               std::size_t begin, std::size_t end, std::size_t buckets) {
    const std::span<const double> values = index.values();
    end = std::min({end, time.size(), values.size()});
    begin = std::min(begin, end);
    const std::size_t n = end - begin;
    // The short and the empty cases as the scan has them.
    if (n <= 2 * buckets || buckets == 0)
        return decimateMinMax(time.subspan(begin, n), values.subspan(begin, n), buckets);
    return decimateRuns(time, index, bucketStarts(time, begin, end, buckets), end);
}

}  // namespace apsida::core
