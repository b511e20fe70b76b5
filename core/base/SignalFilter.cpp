#include "core/base/SignalFilter.h"

#include <cmath>

#include "core/base/Units.h"

namespace apsida::core {

namespace {

/// The centred moving average of v, in place. The window's sum slides along in long double (the
/// sample entering added, the one leaving subtracted; its rounding error grows as √n ulps of the
/// window's sum, about 10⁻¹⁵ of it over millions of samples); the values that leave it after
/// being overwritten wait in a ring of window / 2 + 1. `ring` is scratch.
void movingAverage(std::vector<double>& v, std::size_t window, std::vector<double>& ring) {
    const std::size_t n = v.size();
    if (n == 0)
        return;
    const std::size_t half = window / 2;
    const std::size_t slots = half + 1;
    ring.assign(slots, 0.0);
    long double sum = 0.0L;
    for (std::size_t j = 0; j < std::min(n, half + 1); ++j)
        sum += static_cast<long double>(v[j]);
    // Inside, every window holds `window` samples: one reciprocal.
    const long double inverse = 1.0L / static_cast<long double>(window);
    std::size_t slot = 0;  // i mod slots
    for (std::size_t i = 0; i < n; ++i) {
        if (i > 0) {
            if (i + half < n)
                sum += static_cast<long double>(v[i + half]);
            if (i >= slots)
                sum -= static_cast<long double>(ring[slot]);  // v[i − half − 1]
        }
        ring[slot] = v[i];
        slot = slot + 1 == slots ? 0 : slot + 1;
        const std::size_t lo = i >= half ? i - half : 0;
        const std::size_t hi = std::min(n, i + half + 1);
        v[i] = static_cast<double>(hi - lo == window ? sum * inverse
                                                     : sum / static_cast<long double>(hi - lo));
    }
}

}  // namespace

void smoothZeroPhaseInPlace(std::vector<double>& values, std::size_t window,
                            std::vector<double>& scratch) {
    if (window < 2)
        return;
    window |= 1U;
    movingAverage(values, window, scratch);
    movingAverage(values, window, scratch);
}

void smoothZeroPhaseInPlace(std::vector<double>& values, std::size_t window) {
    std::vector<double> scratch;
    smoothZeroPhaseInPlace(values, window, scratch);
}

std::vector<double> smoothZeroPhase(std::span<const double> values, std::size_t window) {
    std::vector<double> out(values.begin(), values.end());
    smoothZeroPhaseInPlace(out, window);
    return out;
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
