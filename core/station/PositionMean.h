#pragma once
// What one frame position of a station contributes: the means over its dwell and their noise.

#include <Eigen/Core>

namespace apsida::core {

/// One frame position of a multi-position station (conventions §3).
struct PositionMean {
    double frameAngle = 0.0;  ///< F_k, the frame angle from the angle sensor [rad]
    double time = 0.0;        ///< t_k, the middle of the dwell used [s]
    double duration = 0.0;    ///< the dwell used, first to last sample [s]
    double rate = 0.0;        ///< mean gyro rate as logged [rad/s]
    /// Variance of that mean [(rad/s)²], from the scatter within the dwell over the effective
    /// number of independent samples; > 0.
    double rateVariance = 0.0;
    Eigen::Vector3d specificForce = Eigen::Vector3d::Zero();  ///< mean accelerometers [g0]
    /// Variance of each accelerometer mean [g0²], as for the rate; > 0.
    Eigen::Vector3d specificForceVariance = Eigen::Vector3d::Zero();
    int samples = 0;  ///< samples averaged
};

/// One equation of the rate model ω_k = cos Δψ_k ω1 + sin Δψ_k ω2 + b + ḃ (t_k − t_1).
struct RateObservation {
    double angleIncrement = 0.0;  ///< Δψ_k = F_k − F_1 [rad]
    double time = 0.0;            ///< t_k [s]
    double duration = 0.0;        ///< the dwell averaged [s]; 0 = an instant
    double rate = 0.0;            ///< ω_k with g-dependent drift and scale factor removed [rad/s]
    double variance = 1.0;        ///< variance of ω_k [(rad/s)²], > 0
};

}  // namespace apsida::core
