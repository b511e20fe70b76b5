#pragma once
// θ and ψ1 from the accelerometers fitted over all positions of a station (conventions §3): the
// gravity part of n_x, n_y turns with the frame while their biases stay, so the fit separates them.

#include <Eigen/Core>
#include <span>

#include "core/base/Result.h"
#include "core/station/PositionMean.h"

namespace apsida::core {

struct AccelerometerFit {
    /// Bias-free specific force at the first position (n_x(ψ1), n_y(ψ1), n_z) [g0].
    Eigen::Vector3d specificForceFirst = Eigen::Vector3d::Zero();
    /// Its covariance from the noise of the position means [g0²].
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    Eigen::Vector2d transverseBias = Eigen::Vector2d::Zero();  ///< fitted (b_x, b_y) [g0]
    double residualRms = 0.0;                                  ///< rms misfit of n_x, n_y [g0]
};

/// Fits n_x = a cos Δψ + c sin Δψ + b_x, n_y = c cos Δψ − a sin Δψ + b_y over the positions,
/// with Δψ_k = F_k − F_1; (a, c) = (n_x, n_y) at ψ1. Needs K ≥ 3 positions spread in angle.
Result<AccelerometerFit> fitAccelerometers(std::span<const PositionMean> positions);

}  // namespace apsida::core
