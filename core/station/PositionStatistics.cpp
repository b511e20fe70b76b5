#include "core/station/PositionStatistics.h"

#include <algorithm>
#include <cmath>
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

namespace {

/// ∫_a^b ∫_c^d e^(−|t − s|/τ) ds dt for [a, b] before [c, d] (b ≤ c), or the same interval.
double expKernelIntegral(double a, double b, double c, double d, double tau) {
    if (a == c && b == d) {
        const double len = b - a;
        return 2.0 * tau * tau * (len / tau - 1.0 + std::exp(-len / tau));
    }
    return tau * tau *
           (std::exp(-(c - b) / tau) - std::exp(-(d - b) / tau) - std::exp(-(c - a) / tau) +
            std::exp(-(d - a) / tau));
}

}  // namespace

Eigen::MatrixXd gaussMarkovMeanCovariance(std::span<const RateObservation> obs, double sigma,
                                          double tau) {
    const auto k = static_cast<Eigen::Index>(obs.size());
    Eigen::MatrixXd c = Eigen::MatrixXd::Zero(k, k);
    if (!(sigma > 0.0) || !(tau > 0.0))
        return c;
    // A dwell shorter than a microsecond is taken as one of a microsecond (the limit is finite).
    constexpr double kMin = 1e-6;
    for (Eigen::Index i = 0; i < k; ++i) {
        for (Eigen::Index j = i; j < k; ++j) {
            const RateObservation& p = obs[static_cast<std::size_t>(i)];
            const RateObservation& q = obs[static_cast<std::size_t>(j)];
            const double dp = std::max(p.duration, kMin), dq = std::max(q.duration, kMin);
            double a = p.time - 0.5 * dp, b = p.time + 0.5 * dp;
            double cc = q.time - 0.5 * dq, d = q.time + 0.5 * dq;
            if (cc < a) {
                std::swap(a, cc);
                std::swap(b, d);
            }
            // Dwells do not overlap (a turn lies between them); clamp rounding.
            if (i != j && cc < b)
                cc = b;
            const double v = sigma * sigma * expKernelIntegral(a, b, cc, d, tau) / (dp * dq);
            c(i, j) = c(j, i) = v;
        }
    }
    return c;
}

}  // namespace apsida::core
