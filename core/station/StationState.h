#pragma once
// The inputs of a station's azimuth and toolface, as one vector with named indices, so that every
// derived angle is a pure function of it and its σ is J Σ Jᵀ over the whole budget (conventions
// §4).

#include <Eigen/Core>

namespace apsida::core {

enum StateIndex : Eigen::Index {
    kOmega1 = 0,     ///< ω1 = ω_x(ψ1), calibrated [rad/s]
    kOmega2 = 1,     ///< ω2 = ω_y(ψ1) [rad/s]
    kForceX = 2,     ///< bias-free n_x at ψ1 [g0]
    kForceY = 3,     ///< bias-free n_y at ψ1 [g0]
    kForceZ = 4,     ///< n_z [g0]
    kGyroScale = 5,  ///< residual gyro scale-factor error k (rates read (1 + k) × true); nominal 0
    kLatitude = 6,   ///< φ [rad]
    kFrameAngle = 7,  ///< F_1, the frame angle of the first position [rad]
    kStateSize = 8
};

using StateVector = Eigen::Matrix<double, kStateSize, 1>;
using StateCovariance = Eigen::Matrix<double, kStateSize, kStateSize>;

/// What the formulas of §4 and §5 need, derived from a state.
struct StationGeometry {
    double omega1 = 0.0;          ///< ω1 / (1 + k) [rad/s]
    double omega2 = 0.0;          ///< ω2 / (1 + k) [rad/s]
    double inclination = 0.0;     ///< θ [rad]
    double toolface = 0.0;        ///< ψ1 [rad]
    double horizontalRate = 0.0;  ///< R = Ω cos φ [rad/s]
    double verticalRate = 0.0;    ///< Ω sin φ [rad/s]
    double s = 0.0;               ///< S = −ω1 cos ψ1 + ω2 sin ψ1 = R sin A
    double c = 0.0;  ///< C = ω1 sin ψ1 + ω2 cos ψ1 − Ω sin φ sin θ = R cos A cos θ
};

StationGeometry stationGeometry(const StateVector& x);

}  // namespace apsida::core
