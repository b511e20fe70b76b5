#include "core/simulation/SensorModel.h"

#include <cmath>

namespace apsida::core {

SensorErrors SensorErrors::draw(const SensorErrorMagnitudes& m, std::mt19937_64& rng) {
    std::normal_distribution<double> gauss(0.0, 1.0);
    SensorErrors e;
    e.calibration = m.calibration;
    e.gyroBias = m.gyroBiasSigma * gauss(rng);
    e.gyroTrend = m.gyroTrendSigma * gauss(rng);
    e.gyroScale = m.gyroScaleSigma * gauss(rng);
    for (int i = 0; i < 3; ++i) {
        e.accelBias(i) = m.accelBiasSigma * gauss(rng);
        e.accelScale(i) = m.accelScaleSigma * gauss(rng);
    }
    e.gyroRandomWalk = m.gyroRandomWalk;
    e.accelNoise = m.accelNoise;
    e.frameQuantum = m.frameQuantum;
    return e;
}

SensorModel::SensorModel(const SensorErrors& errors, double sampleInterval, std::uint64_t seed)
    : errors_(errors), gyroSigma_(errors.gyroRandomWalk / std::sqrt(sampleInterval)), rng_(seed) {}

double SensorModel::gyro(double trueRate, const Eigen::Vector3d& trueForce, double time) {
    double w = (1.0 + errors_.gyroScale) * trueRate + errors_.gyroBias + errors_.gyroTrend * time +
               errors_.calibration.gSensitivity.dot(trueForce);
    if (gyroSigma_ > 0.0)
        w += gyroSigma_ * gauss_(rng_);
    return (1.0 + errors_.calibration.scaleFactor) * w;
}

Eigen::Vector3d SensorModel::accel(const Eigen::Vector3d& trueForce) {
    Eigen::Vector3d n =
        trueForce.cwiseProduct(Eigen::Vector3d::Ones() + errors_.accelScale) + errors_.accelBias;
    if (errors_.accelNoise > 0.0) {
        for (int i = 0; i < 3; ++i)
            n(i) += errors_.accelNoise * gauss_(rng_);
    }
    return n;
}

double SensorModel::frameAngle(double trueFrameAngle) const {
    double f = units::wrapTwoPi(trueFrameAngle);
    if (errors_.frameQuantum > 0.0)
        f = std::round(f / errors_.frameQuantum) * errors_.frameQuantum;
    return units::wrapTwoPi(f);
}

}  // namespace apsida::core
