#include "SignalFilter.h"

#include <cmath>

#include "Units.h"

namespace apsida::core {

namespace {

std::vector<double> movingAverage(std::span<const double> v, std::size_t window) {
    const std::size_t n = v.size();
    std::vector<double> out(n);
    const std::size_t half = window / 2;
    // Prefix sums make every window O(1); long double keeps them exact enough over millions.
    std::vector<long double> prefix(n + 1, 0.0L);
    for (std::size_t i = 0; i < n; ++i)
        prefix[i + 1] = prefix[i] + static_cast<long double>(v[i]);
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t lo = i >= half ? i - half : 0;
        const std::size_t hi = std::min(n, i + half + 1);
        out[i] = static_cast<double>((prefix[hi] - prefix[lo]) / static_cast<long double>(hi - lo));
    }
    return out;
}

}  // namespace

std::vector<double> smoothZeroPhase(std::span<const double> values, std::size_t window) {
    if (window < 2)
        return {values.begin(), values.end()};
    window |= 1U;
    const std::vector<double> once = movingAverage(values, window);
    return movingAverage(once, window);
}

std::size_t fillGaps(std::vector<double>& v) {
    const std::size_t n = v.size();
    std::size_t filled = 0, i = 0;
    std::size_t lastGood = n;  // none yet
    while (i < n) {
        if (std::isfinite(v[i])) {
            lastGood = i++;
            continue;
        }
        std::size_t j = i;
        while (j < n && !std::isfinite(v[j]))
            ++j;
        if (lastGood == n && j == n)
            return 0;  // nothing finite at all
        for (std::size_t k = i; k < j; ++k) {
            if (lastGood == n)
                v[k] = v[j];
            else if (j == n)
                v[k] = v[lastGood];
            else
                v[k] = v[lastGood] + (v[j] - v[lastGood]) * static_cast<double>(k - lastGood) /
                                         static_cast<double>(j - lastGood);
            ++filled;
        }
        i = j;
    }
    return filled;
}

void unwrapAngles(std::vector<double>& v) {
    double offset = 0.0;
    for (std::size_t i = 1; i < v.size(); ++i) {
        const double raw = v[i] + offset;
        const double jump = raw - v[i - 1];
        if (jump > units::kPi)
            offset -= 2.0 * units::kPi * std::round(jump / (2.0 * units::kPi));
        else if (jump < -units::kPi)
            offset += 2.0 * units::kPi * std::round(-jump / (2.0 * units::kPi));
        v[i] += offset;
    }
}

}  // namespace apsida::core
