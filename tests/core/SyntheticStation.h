#pragma once
// Position means of a multi-position station generated from a known truth through the attitude
// matrix of conventions §1 and the sensor equations of §2: the tests' forward model.

#include <Eigen/Core>
#include <random>
#include <vector>

#include "core/station/PositionMean.h"
#include "core/station/StationSettings.h"

namespace apsida::test {

struct StationTruth {
    double azimuth = 0.0;      ///< A [rad]
    double inclination = 0.0;  ///< θ [rad]
    double toolface = 0.0;     ///< ψ1, frame toolface at the first position [rad]
    double latitude = 0.0;     ///< φ [rad]
    double frameAngle = 0.0;   ///< F_1 [rad]
    double bias = 0.0;         ///< g-independent drift at t_1 [rad/s]
    double trend = 0.0;        ///< its trend [rad/s²]
    double gyroScale = 0.0;    ///< logged = (1 + gyroScale) × true
    Eigen::Vector3d gSensitivity = Eigen::Vector3d::Zero();  ///< [rad/s per g0]
    Eigen::Vector3d accelBias = Eigen::Vector3d::Zero();     ///< [g0]
    double accelScale = 0.0;                                 ///< common accelerometer scale error
};

struct StationNoise {
    double rateSigma = 0.0;   ///< σ of each position's mean rate [rad/s]
    double accelSigma = 0.0;  ///< σ of each accelerometer mean [g0]
    double frameSigma = 0.0;  ///< σ of each frame-angle reading [rad]
};

/// Five positions 90° apart, back to the first, with equal dwells of `dwell` seconds.
std::vector<double> idealIncrements();
std::vector<double> equalTimes(std::size_t count, double dwell);

/// The position means the probe would log. The variances stored are those of the noise drawn
/// (or 1e-30 where noise is zero, so that every solver accepts them).
std::vector<core::PositionMean> makeStation(const StationTruth& truth,
                                            const std::vector<double>& increments,
                                            const std::vector<double>& times,
                                            const StationNoise& noise, std::mt19937_64& rng);

/// Truth's housing-mark toolface (trade's sense) and heading, in radians [0, 2π).
double trueHousingToolface(const StationTruth& truth);
double trueHousingHeading(const StationTruth& truth);

/// The wrapped difference of two angles [rad], in (−π, π].
double angleDiff(double a, double b);

}  // namespace apsida::test
