#include "core/simulation/SensorModel.h"

#include <cmath>

namespace apsida::core {

SensorErrorMagnitudes SensorErrorMagnitudes::fromToolModel(const ToolModel& t,
                                                           const GyroCalibration& calibration) {
    SensorErrorMagnitudes m;
    m.calibration = calibration;
    m.gyroBiasSigma = t.gyro.biasSigma;
    m.gyroTrendSigma = t.gyro.trendSigma;
    m.gyroRandomWalk = t.gyro.angleRandomWalk;
    m.gyroScaleSigma = t.gyro.scaleFactorSigma;
    m.accelBiasSigma = t.accelerometers.biasSigma;
    m.accelNoise = t.accelerometers.noise;
    m.accelScaleSigma = t.accelerometers.scaleFactorSigma;
    m.frameQuantum = t.frame.quantum;
    m.gyroInstabilitySigma = t.gyro.instabilitySigma;
    m.gyroInstabilityTime = t.gyro.instabilityTime;
    m.gyroTemperatureCoefficient = t.gyro.temperatureCoefficient;
    m.referenceTemperature = t.gyro.referenceTemperature;
    m.gyroGSensitivitySigma = t.gyro.gSensitivitySigma;
    m.misalignmentYSigma = t.gyro.misalignmentYSigma;
    m.misalignmentZSigma = t.gyro.misalignmentZSigma;
    m.frameIndexingSigma = t.frame.indexingSigma;
    m.depthScaleSigma = t.depth.scaleFactorSigma;
    m.depthOffsetSigma = t.depth.offsetSigma;
    return m;
}

double SensorErrors::unitDraw(bool heavyTails, std::mt19937_64& rng) {
    if (!heavyTails)
        return std::normal_distribution<double>(0.0, 1.0)(rng);
    // t(ν) has variance ν/(ν − 2): 5/3 for ν = 5.
    return std::student_t_distribution<double>(5.0)(rng) * std::sqrt(3.0 / 5.0);
}

SensorErrors SensorErrors::draw(const SensorErrorMagnitudes& m, std::mt19937_64& rng) {
    SensorErrors e;
    e.calibration = m.calibration;
    e.heavyTails = m.heavyTails;
    // Every source of the data sheet is drawn the same way: its σ times a spread factor of its own
    // (uniform in [spreadMin, spreadMax] per run), times a unit draw from the normal law or from
    // t(5) at unit variance. The idealised tool's sources take their unit draws first, in their
    // old order, and their spread factors last, after the real tool's sources: with no spread and
    // normal draws the sequence taken from rng is the one it always was.
    const bool spread = m.spreadMax > m.spreadMin;
    std::uniform_real_distribution<double> factor(m.spreadMin, m.spreadMax);
    const auto factorOf = [&](double sigma) {
        if (sigma == 0.0)
            return 0.0;
        return spread ? factor(rng) : m.spreadMin;
    };
    const auto sigmaOf = [&](double sigma) { return sigma * factorOf(sigma); };
    const auto value = [&](double sigma) {
        const double s = sigmaOf(sigma);
        return s == 0.0 ? 0.0 : s * unitDraw(m.heavyTails, rng);
    };
    // One normal distribution for these (it keeps the second of each pair it makes), as before.
    std::normal_distribution<double> gauss(0.0, 1.0);
    const auto unit = [&] { return m.heavyTails ? unitDraw(true, rng) : gauss(rng); };
    const double uBias = unit();
    const double uTrend = unit();
    const double uScale = unit();
    Eigen::Vector3d uAccelBias, uAccelScale;
    for (int i = 0; i < 3; ++i) {
        uAccelBias(i) = unit();
        uAccelScale(i) = unit();
    }
    e.frameQuantum = m.frameQuantum;
    e.referenceTemperature = m.referenceTemperature;
    e.gyroInstabilityTime = m.gyroInstabilityTime;
    // The real tool's sources; a source of σ 0 takes nothing from rng.
    e.gyroInstabilitySigma = sigmaOf(m.gyroInstabilitySigma);
    e.gyroTemperatureCoefficient = value(m.gyroTemperatureCoefficient);
    for (int i = 0; i < 3; ++i)
        e.gSensitivityResidual(i) = value(m.gyroGSensitivitySigma);
    e.misalignmentY = value(m.misalignmentYSigma);
    e.misalignmentZ = value(m.misalignmentZSigma);
    e.frameIndexingSigma = sigmaOf(m.frameIndexingSigma);
    e.depthScale = value(m.depthScaleSigma);
    e.depthOffset = value(m.depthOffsetSigma);
    e.gyroScaleTemperature = value(m.gyroScaleTemperatureSigma);
    // The idealised tool's sources' spread factors (the white noises' σ too: the ARW and the
    // accelerometers' noise per sample, whose draws SensorModel makes from the same law).
    e.gyroBias = sigmaOf(m.gyroBiasSigma) * uBias;
    e.gyroTrend = sigmaOf(m.gyroTrendSigma) * uTrend;
    e.gyroScale = sigmaOf(m.gyroScaleSigma) * uScale;
    for (int i = 0; i < 3; ++i) {
        e.accelBias(i) = sigmaOf(m.accelBiasSigma) * uAccelBias(i);
        e.accelScale(i) = sigmaOf(m.accelScaleSigma) * uAccelScale(i);
    }
    e.gyroRandomWalk = sigmaOf(m.gyroRandomWalk);
    e.accelNoise = sigmaOf(m.accelNoise);
    return e;
}

SensorModel::SensorModel(const SensorErrors& errors, double sampleInterval, std::uint64_t seed)
    : errors_(errors), gyroSigma_(errors.gyroRandomWalk / std::sqrt(sampleInterval)), rng_(seed) {
    if (errors_.gyroInstabilitySigma > 0.0 && errors_.gyroInstabilityTime > 0.0) {
        instabilityDecay_ = std::exp(-sampleInterval / errors_.gyroInstabilityTime);
        instabilityDrive_ =
            errors_.gyroInstabilitySigma * std::sqrt(1.0 - instabilityDecay_ * instabilityDecay_);
    }
}

double SensorModel::unit() {
    // t(5) at unit variance for a heavy-tailed tool (SensorErrors::unitDraw), else the normal law.
    return errors_.heavyTails ? student_(rng_) * kStudentScale : gauss_(rng_);
}

double SensorModel::gyro(const Eigen::Vector3d& rate, const Eigen::Vector3d& trueForce, double time,
                         double temperature) {
    const SensorErrors& e = errors_;
    const double dT = temperature - e.referenceTemperature;
    const double sensed = rate.x() + e.misalignmentY * rate.y() + e.misalignmentZ * rate.z();
    double w = (1.0 + e.gyroScale + e.gyroScaleTemperature * dT) * sensed + e.gyroBias +
               e.gyroTrend * time + e.gyroTemperatureCoefficient * dT +
               (e.calibration.gSensitivity + e.gSensitivityResidual).dot(trueForce);
    if (e.gyroInstabilitySigma > 0.0) {
        // Stationary from the start: the first sample draws from the steady state.
        instability_ = started_ ? instabilityDecay_ * instability_ + instabilityDrive_ * unit()
                                : e.gyroInstabilitySigma * unit();
        started_ = true;
        w += instability_;
    }
    if (gyroSigma_ > 0.0)
        w += gyroSigma_ * unit();
    return (1.0 + e.calibration.scaleFactor) * w;
}

Eigen::Vector3d SensorModel::accel(const Eigen::Vector3d& trueForce) {
    Eigen::Vector3d n =
        trueForce.cwiseProduct(Eigen::Vector3d::Ones() + errors_.accelScale) + errors_.accelBias;
    if (errors_.accelNoise > 0.0) {
        for (int i = 0; i < 3; ++i)
            n(i) += errors_.accelNoise * unit();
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
