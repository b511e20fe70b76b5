#include "core/station/PositionStatistics.h"

#include <algorithm>
#include <limits>

namespace apsida::core {

MeanWithVariance meanWithVariance(std::span<const double> samples) {
    MeanWithVariance r;
    const std::size_t n = samples.size();
    if (n == 0) {
        r.varianceOfMean = std::numeric_limits<double>::infinity();
        return r;
    }
    double sum = 0.0;
    for (double v : samples)
        sum += v;
    r.mean = sum / static_cast<double>(n);
    if (n < 3) {
        r.varianceOfMean = std::numeric_limits<double>::infinity();
        r.effectiveSamples = static_cast<double>(n);
        return r;
    }
    double c0 = 0.0, c1 = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const double d = samples[i] - r.mean;
        c0 += d * d;
        if (i + 1 < n)
            c1 += d * (samples[i + 1] - r.mean);
    }
    const double variance = c0 / static_cast<double>(n - 1);
    const double rho = c0 > 0.0 ? std::clamp(c1 / c0, 0.0, 0.999) : 0.0;
    r.effectiveSamples = std::max(1.0, static_cast<double>(n) * (1.0 - rho) / (1.0 + rho));
    r.varianceOfMean = variance / r.effectiveSamples;
    return r;
}

}  // namespace apsida::core
