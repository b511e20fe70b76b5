#include "core/base/Decimation.h"

#include <algorithm>
#include <cmath>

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
