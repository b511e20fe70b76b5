#include "core/sensor/AllanDeviation.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

namespace apsida::core {

namespace {

/// Fills NaN samples by linear interpolation (held at the ends); returns how many.
std::size_t fillMissing(std::vector<double>& y) {
    std::size_t filled = 0;
    std::optional<std::size_t> last;  // the last finite sample
    for (std::size_t i = 0; i < y.size(); ++i) {
        if (!std::isfinite(y[i]))
            continue;
        const std::size_t from = last ? *last + 1 : 0;
        for (std::size_t k = from; k < i; ++k) {
            const double w =
                last ? static_cast<double>(k - *last) / static_cast<double>(i - *last) : 1.0;
            y[k] = last ? y[*last] + w * (y[i] - y[*last]) : y[i];
            ++filled;
        }
        last = i;
    }
    if (last) {
        for (std::size_t k = *last + 1; k < y.size(); ++k) {
            y[k] = y[*last];
            ++filled;
        }
    }
    return filled;
}

}  // namespace

namespace {

double medianStep(std::span<const double> time) {
    std::vector<double> steps;
    steps.reserve(time.size() - 1);
    for (std::size_t i = 1; i < time.size(); ++i)
        steps.push_back(time[i] - time[i - 1]);
    const auto mid = steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2);
    std::nth_element(steps.begin(), mid, steps.end());
    return *mid;
}

}  // namespace

std::optional<std::size_t> firstNonUniformStep(std::span<const double> time, double tolerance) {
    if (time.size() < 2)
        return std::nullopt;
    const double step = medianStep(time);
    for (std::size_t i = 1; i < time.size(); ++i) {
        if (!(std::abs(time[i] - time[i - 1] - step) <= tolerance * step))
            return i;
    }
    return std::nullopt;
}

Result<AllanCurve> allanDeviation(std::span<const double> values, double samplePeriod,
                                  const AllanOptions& options) {
    const std::size_t n = values.size();
    if (n < 18)
        return Error{"the record has " + std::to_string(n) + " samples; at least 18 are needed"};
    if (!(samplePeriod > 0.0) || !std::isfinite(samplePeriod))
        return Error{"the sampling period must be > 0"};
    std::vector<double> y(values.begin(), values.end());
    const auto missing = static_cast<std::size_t>(
        std::count_if(y.begin(), y.end(), [](double v) { return !std::isfinite(v); }));
    if (static_cast<double>(missing) > options.maxMissingFraction * static_cast<double>(n)) {
        return Error{std::to_string(missing) + " of " + std::to_string(n) +
                     " samples are missing; at most " +
                     std::to_string(options.maxMissingFraction * 100.0).substr(0, 4) +
                     " % are interpolated"};
    }
    AllanCurve curve;
    curve.samplePeriod = samplePeriod;
    curve.samples = n;
    curve.interpolated = fillMissing(y);

    // Cumulative sums of the series less its mean (the mean does not change the deviation and
    // keeps the sums small): S_j = Σ_{k<j} y_k, j = 0..n.
    double mean = 0.0;
    for (double v : y)
        mean += v;
    mean /= static_cast<double>(n);
    std::vector<double> s(n + 1, 0.0);
    for (std::size_t k = 0; k < n; ++k)
        s[k + 1] = s[k] + (y[k] - mean);

    const auto maxM = std::max<std::size_t>(
        1, static_cast<std::size_t>(options.maxClusterFraction * static_cast<double>(n)));
    const int perOctave = std::max(1, options.pointsPerOctave);
    std::size_t previous = 0;
    for (int k = 0;; ++k) {
        const auto m = static_cast<std::size_t>(
            std::llround(std::exp2(static_cast<double>(k) / static_cast<double>(perOctave))));
        if (m > maxM || 2 * m > n)
            break;
        if (m == previous)
            continue;
        previous = m;
        const std::size_t terms = n - 2 * m + 1;
        double sum = 0.0;
        for (std::size_t j = 0; j < terms; ++j) {
            const double d = s[j + 2 * m] - 2.0 * s[j + m] + s[j];
            sum += d * d;
        }
        const double md = static_cast<double>(m);
        const double variance = sum / (2.0 * md * md * static_cast<double>(terms));
        curve.points.push_back({md * samplePeriod, std::sqrt(variance), m, terms});
    }
    return curve;
}

Result<AllanCurve> allanDeviation(std::span<const double> time, std::span<const double> values,
                                  const AllanOptions& options) {
    if (time.size() != values.size())
        return Error{"the time stamps and the values differ in length"};
    if (time.size() < 18)
        return Error{"the record has " + std::to_string(time.size()) +
                     " samples; at least 18 are needed"};
    if (const auto bad = firstNonUniformStep(time, options.stepTolerance)) {
        return Error{"the sampling is not uniform at sample " + std::to_string(*bad) +
                     " (the Allan deviation needs a record without gaps)"};
    }
    const double period = (time.back() - time.front()) / static_cast<double>(time.size() - 1);
    return allanDeviation(values, period, options);
}

double deviationAt(const AllanCurve& curve, double tau) {
    const auto& p = curve.points;
    if (p.empty())
        return std::numeric_limits<double>::quiet_NaN();
    if (tau <= p.front().tau)
        return p.front().deviation;
    if (tau >= p.back().tau)
        return p.back().deviation;
    std::size_t i = 1;
    while (p[i].tau < tau)
        ++i;
    const double w = std::log(tau / p[i - 1].tau) / std::log(p[i].tau / p[i - 1].tau);
    return std::exp((1.0 - w) * std::log(p[i - 1].deviation) + w * std::log(p[i].deviation));
}

NoiseCoefficients readNoiseCoefficients(const AllanCurve& curve, double minAverages) {
    NoiseCoefficients c;
    const auto& p = curve.points;
    if (p.empty())
        return c;
    // The points trusted for the minimum: at least minAverages averages (always the first).
    std::size_t trusted = 1;
    while (trusted < p.size() && static_cast<double>(p[trusted].cluster) * minAverages <=
                                     static_cast<double>(curve.samples))
        ++trusted;
    std::size_t iMin = 0;
    for (std::size_t i = 1; i < trusted; ++i) {
        if (p[i].deviation < p[iMin].deviation)
            iMin = i;
    }
    c.minimumDeviation = p[iMin].deviation;
    c.tauAtMinimum = p[iMin].tau;
    c.minimumAtEnd = iMin + 1 == trusted;
    c.biasInstability = c.minimumDeviation / kFlickerFloorFactor;

    // Local slope: least squares of ln σ on ln τ over the points within an octave either side.
    double sumW = 0.0;
    double sumWLogN = 0.0;
    for (std::size_t i = 0; i <= iMin; ++i) {
        double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
        int count = 0;
        for (const AllanPoint& q : p) {
            const double x = std::log(q.tau / p[i].tau);
            if (std::abs(x) > std::log(2.0) * 1.0001)
                continue;
            const double yv = std::log(q.deviation);
            sx += x;
            sy += yv;
            sxx += x * x;
            sxy += x * yv;
            ++count;
        }
        const double cn = static_cast<double>(count);
        const double det = cn * sxx - sx * sx;
        if (count < 2 || !(det > 0.0))
            continue;
        const double slope = (cn * sxy - sx * sy) / det;
        if (std::abs(slope + 0.5) > 0.1)
            continue;
        // Weight: the number of independent averages, ∝ 1/variance of the estimate.
        const double w = static_cast<double>(curve.samples) / static_cast<double>(p[i].cluster);
        sumW += w;
        sumWLogN += w * std::log(p[i].deviation * std::sqrt(p[i].tau));
        if (c.whitePoints == 0)
            c.whiteTauFirst = p[i].tau;
        c.whiteTauLast = p[i].tau;
        ++c.whitePoints;
    }
    if (c.whitePoints == 0)
        c.whiteTauFirst = c.whiteTauLast = p.front().tau;
    c.whiteNoise = c.whitePoints > 0 ? std::exp(sumWLogN / sumW)
                                     : p.front().deviation * std::sqrt(p.front().tau);
    return c;
}

DwellAdvice adviseDwell(const AllanCurve& curve, double minDwell, double maxDwell, int positions,
                        double minAverages) {
    DwellAdvice a;
    if (curve.points.empty())
        return a;
    const NoiseCoefficients c = readNoiseCoefficients(curve, minAverages);
    a.dwell = std::clamp(c.tauAtMinimum, minDwell, std::max(minDwell, maxDwell));
    a.clamped = a.dwell != c.tauAtMinimum;
    a.positionSigma = deviationAt(curve, a.dwell);
    a.stationTime = static_cast<double>(positions) * a.dwell;
    return a;
}

}  // namespace apsida::core
