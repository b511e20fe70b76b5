#pragma once
// Static-record noise for sensor characterisation: white noise (angle random walk), a flicker
// (bias instability) process made of first-order Gauss-Markov processes with log-spaced
// correlation times, and a rate random walk; and the exact Allan deviation of the sampled process,
// so a test compares the estimate with what the generator really produces, not with a guess.
//
// Units: the series' unit (the tests use °/h) and seconds. With τ0 the sampling period:
//   white         y = N/√τ0 · w_k                      σ_A(τ) = N/√τ
//   flicker       Σ_j x_j, x_j AR(1) with φ_j = e^(−τ0/T_j), T_j log-spaced over
//                 [flickerMinTime, flickerMaxTime], equal variances scaled so that the largest
//                 flicker-only σ_A over τ is 0.664·B (IEEE Std 952's flicker floor)
//   rate walk     r_k = r_{k−1} + K√τ0 · w_k            σ_A(τ) ≈ K√(τ/3)
// The flicker's theoretical σ_A is flat within a few per cent between about 3 T_min and T_max/3.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace apsida::core {

struct StaticNoiseModel {
    double samplePeriod = 0.1;       ///< τ0 [s]
    double whiteNoise = 0.0;         ///< N [unit·√s]
    double biasInstability = 0.0;    ///< B [unit]
    double flickerMinTime = 0.3;     ///< shortest correlation time [s]
    double flickerMaxTime = 1000.0;  ///< longest [s]
    int processesPerDecade = 2;
    double rateRandomWalk = 0.0;  ///< K [unit/√s]
    double bias = 0.0;            ///< constant offset [unit]
};

/// samples of the process (the Gauss-Markov states start in their stationary distribution).
std::vector<double> generateStaticNoise(const StaticNoiseModel& model, std::size_t samples,
                                        std::uint64_t seed);

/// The exact overlapping Allan deviation of the sampled process at each τ = m·τ0 (O(m) per m).
std::vector<double> theoreticalAllanDeviation(const StaticNoiseModel& model,
                                              std::span<const std::size_t> clusters);

/// Only the flicker part of it.
std::vector<double> theoreticalFlickerDeviation(const StaticNoiseModel& model,
                                                std::span<const std::size_t> clusters);

}  // namespace apsida::core
