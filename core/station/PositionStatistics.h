#pragma once
// The mean of a dwell and the variance of that mean from the scatter of its samples over the
// effective number of independent samples (conventions §3), for white or correlated noise.

#include <Eigen/Core>
#include <span>

#include "core/station/PositionMean.h"

namespace apsida::core {

struct MeanWithVariance {
    double mean = 0.0;
    double varianceOfMean = 0.0;  ///< sample variance / N_eff
    double effectiveSamples = 0.0;
};

/// N_eff = N (1 − ρ1) / (1 + ρ1) from the lag-one autocorrelation ρ1 (an AR(1) view of the noise;
/// for white noise ρ1 ≈ 0 and N_eff ≈ N). ρ1 < 0 is taken as 0, so N_eff never exceeds N.
/// Needs at least 3 samples; fewer give varianceOfMean = +inf.
MeanWithVariance meanWithVariance(std::span<const double> samples);

/// The covariance [(rad/s)²] of the K dwell means of a first-order Gauss–Markov bias (the gyro's
/// bias instability, conventions §8: stationary, σ² e^(−|t − s|/τ)) over the dwells
/// [t_k − d_k/2, t_k + d_k/2]: σ²/(d_k d_l) ∬ e^(−|t − s|/τ), in closed form (an instant where
/// d = 0). Zero for σ = 0.
Eigen::MatrixXd gaussMarkovMeanCovariance(std::span<const RateObservation> observations,
                                          double sigma, double correlationTime);

}  // namespace apsida::core
