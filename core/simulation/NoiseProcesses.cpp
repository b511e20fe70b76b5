#include "core/simulation/NoiseProcesses.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "core/sensor/AllanDeviation.h"

namespace apsida::core {

namespace {

std::vector<double> correlationTimes(const StaticNoiseModel& model) {
    std::vector<double> t;
    const int perDecade = std::max(1, model.processesPerDecade);
    const double lo = std::log10(model.flickerMinTime);
    const double hi = std::log10(model.flickerMaxTime);
    const int count = std::max(1, static_cast<int>(std::lround((hi - lo) * perDecade)) + 1);
    for (int j = 0; j < count; ++j)
        t.push_back(std::pow(10.0, count == 1 ? lo : lo + (hi - lo) * j / (count - 1)));
    return t;
}

/// Allan variance at m of a stationary AR(1) with unit variance and coefficient φ:
/// σ² = (1/m²)[m + Σ_{d=1}^{2m−1} A(d) φ^d], A(d) = 2 max(m − d, 0) − min(d, 2m − d).
double ar1AllanVariance(double phi, std::size_t m) {
    const auto mi = static_cast<long long>(m);
    double sum = static_cast<double>(mi);
    double power = 1.0;
    for (long long d = 1; d < 2 * mi; ++d) {
        power *= phi;
        if (power < 1e-300)
            break;
        const long long a = 2 * std::max(mi - d, 0LL) - std::min(d, 2 * mi - d);
        sum += static_cast<double>(a) * power;
    }
    const double md = static_cast<double>(mi);
    return sum / (md * md);
}

double unitFlickerVariance(const StaticNoiseModel& model, std::size_t m) {
    double v = 0.0;
    for (double t : correlationTimes(model))
        v += ar1AllanVariance(std::exp(-model.samplePeriod / t), m);
    return v;
}

/// The variance of each Gauss-Markov process that puts the flicker floor at 0.664 B.
double flickerProcessVariance(const StaticNoiseModel& model) {
    if (!(model.biasInstability > 0.0))
        return 0.0;
    double peak = 0.0;
    const double mLo = std::max(1.0, model.flickerMinTime / model.samplePeriod);
    const double mHi = 3.0 * model.flickerMaxTime / model.samplePeriod;
    for (double m = mLo; m <= mHi; m *= std::pow(2.0, 0.25)) {
        peak =
            std::max(peak, unitFlickerVariance(model, static_cast<std::size_t>(std::llround(m))));
    }
    const double floor = kFlickerFloorFactor * model.biasInstability;
    return floor * floor / peak;
}

}  // namespace

std::vector<double> generateStaticNoise(const StaticNoiseModel& model, std::size_t samples,
                                        std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> normal(0.0, 1.0);
    const double whiteSigma = model.whiteNoise / std::sqrt(model.samplePeriod);
    const double walkStep = model.rateRandomWalk * std::sqrt(model.samplePeriod);
    const double q = std::sqrt(flickerProcessVariance(model));
    const std::vector<double> times = q > 0.0 ? correlationTimes(model) : std::vector<double>{};
    std::vector<double> phi, drive, state;
    for (double t : times) {
        const double p = std::exp(-model.samplePeriod / t);
        phi.push_back(p);
        drive.push_back(q * std::sqrt(1.0 - p * p));
        state.push_back(q * normal(rng));
    }
    std::vector<double> out(samples);
    double walk = 0.0;
    for (std::size_t k = 0; k < samples; ++k) {
        double v = model.bias + whiteSigma * normal(rng) + walk;
        for (std::size_t j = 0; j < state.size(); ++j) {
            v += state[j];
            state[j] = phi[j] * state[j] + drive[j] * normal(rng);
        }
        walk += walkStep * normal(rng);
        out[k] = v;
    }
    return out;
}

std::vector<double> theoreticalFlickerDeviation(const StaticNoiseModel& model,
                                                std::span<const std::size_t> clusters) {
    const double q2 = flickerProcessVariance(model);
    std::vector<double> out;
    for (std::size_t m : clusters)
        out.push_back(q2 > 0.0 ? std::sqrt(q2 * unitFlickerVariance(model, m)) : 0.0);
    return out;
}

std::vector<double> theoreticalAllanDeviation(const StaticNoiseModel& model,
                                              std::span<const std::size_t> clusters) {
    std::vector<double> out = theoreticalFlickerDeviation(model, clusters);
    for (std::size_t i = 0; i < clusters.size(); ++i) {
        const double md = static_cast<double>(clusters[i]);
        const double white = model.whiteNoise * model.whiteNoise / (model.samplePeriod * md);
        // Discrete random walk of step s: σ² = s² (2m² + 1) / (6m).
        const double s2 = model.rateRandomWalk * model.rateRandomWalk * model.samplePeriod;
        const double walk = s2 * (2.0 * md * md + 1.0) / (6.0 * md);
        out[i] = std::sqrt(white + out[i] * out[i] + walk);
    }
    return out;
}

}  // namespace apsida::core
