#pragma once
// The inputs of a station's azimuth and toolface, as one vector with named indices, so that every
// derived angle is a pure function of it and its σ is J Σ Jᵀ over the whole budget (conventions
// §4, §8). The first entries are what the station measured (with the noise of its position
// means); the rest are the tool's own errors (nominal 0, their σ from the tool model), which are
// the same at every station of a run: those are the run's shared sources of the position
// uncertainty (processing/RunUncertainty).

#include <Eigen/Core>
#include <array>

namespace apsida::core {

enum StateIndex : Eigen::Index {
    kOmega1 = 0,     ///< ω1 as measured at ψ1, calibrated (GSF, the nominal K) [rad/s]
    kOmega2 = 1,     ///< ω2 as measured [rad/s]
    kForceX = 2,     ///< n_x at ψ1 as measured, its transverse bias fitted out [g0]
    kForceY = 3,     ///< n_y at ψ1 [g0]
    kForceZ = 4,     ///< n_z as measured [g0]
    kGyroScale = 5,  ///< residual gyro scale-factor error k (rates read (1 + k) × true); nominal 0
    kLatitude = 6,   ///< φ [rad]
    kFrameAngle = 7,      ///< F_1, the frame angle of the first position [rad]
    kMisalignmentY = 8,   ///< m_y: the input axis tilted towards y [rad]; nominal 0
    kGSensitivityX = 9,   ///< δK_x: residual g-sensitivity [rad/s per g0]; nominal 0
    kGSensitivityY = 10,  ///< δK_y
    kAccelBiasZ = 11,     ///< the z accelerometer's bias [g0] (x, y are fitted); nominal 0
    kAccelScaleX = 12,    ///< accelerometer scale-factor errors [1]; nominal 0
    kAccelScaleY = 13,
    kAccelScaleZ = 14,
    kStateSize = 15
};

/// The tool's errors: one value per run, shared by every station (and every continuous point).
inline constexpr std::array<StateIndex, 9> kToolErrors = {
    kGyroScale,  kLatitude,    kMisalignmentY, kGSensitivityX, kGSensitivityY,
    kAccelBiasZ, kAccelScaleX, kAccelScaleY,   kAccelScaleZ};

using StateVector = Eigen::Matrix<double, kStateSize, 1>;
using StateCovariance = Eigen::Matrix<double, kStateSize, kStateSize>;

/// The specific force at ψ1 the accelerometers' errors taken out: n_x/(1 + s_x), n_y/(1 + s_y),
/// (n_z − b_z)/(1 + s_z) [g0].
Eigen::Vector3d correctedForce(const StateVector& x);

/// What the formulas of §4 and §5 need, derived from a state.
struct StationGeometry {
    /// The Earth-rate components at ψ1 with the gyro's scale factor, misalignment and residual
    /// g-sensitivity taken out [rad/s]: the reading is (1 + k)(ω_x + m_y ω_y) + δK·n, and ω_y at
    /// ψ1 is ω2 (ω_x at ψ1 + 90°).
    double omega1 = 0.0;
    double omega2 = 0.0;
    double inclination = 0.0;     ///< θ [rad]
    double toolface = 0.0;        ///< ψ1 [rad]
    double horizontalRate = 0.0;  ///< R = Ω cos φ [rad/s]
    double verticalRate = 0.0;    ///< Ω sin φ [rad/s]
    double s = 0.0;               ///< S = −ω1 cos ψ1 + ω2 sin ψ1 = R sin A
    double c = 0.0;  ///< C = ω1 sin ψ1 + ω2 cos ψ1 − Ω sin φ sin θ = R cos A cos θ
};

StationGeometry stationGeometry(const StateVector& x);

}  // namespace apsida::core
