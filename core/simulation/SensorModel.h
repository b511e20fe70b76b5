#pragma once
// The simulated probe's sensor errors (conventions §2, shared/reference/sample-logs/README.md):
// the 1σ magnitudes, one drawn realisation, and the model that turns true rates, specific forces
// and frame angles into logged readings.
//
// Gyro, as logged: GYRO = (1 + GSF) · [(1 + k) ω_x + b + ḃ t + K·n + w]
//   ω_x the true rate along x, n the true specific force [g0], t the time since the start of the
//   run. GSF and K are the *known* calibration (written to the log's ~P GSF, GKX..GKZ, and removed
//   by StationSolver as "true = logged / (1 + GSF) − K·n"); k is the residual, unknown scale error
//   the calibration leaves, drawn with σ gyroScaleSigma. b, ḃ are the g-independent bias and
//   trend, w the white rate noise of σ ARW/√dt per sample.
// Accelerometers: ACC_i = (1 + s_i) n_i + b_i + noise (σ per sample).
// Frame angle: the true F quantised to the angle sensor's step and wrapped to [0, 2π).

#include <Eigen/Core>
#include <cstdint>
#include <random>

#include "core/base/RawLog.h"
#include "core/base/Units.h"

namespace apsida::core {

/// 1σ of each error source, plus the known calibration. Defaults: the sample-logs README.
struct SensorErrorMagnitudes {
    /// Known calibration, written to the log and applied to the readings. Default K as the
    /// reference logs' ~P: GKX 0.02, GKY −0.015, GKZ 0.01 °/h per g; GSF 0.
    GyroCalibration calibration{units::degphToRadps(1.0) * Eigen::Vector3d(0.02, -0.015, 0.01),
                                0.0};
    double gyroBiasSigma = units::degphToRadps(0.033);           ///< [rad/s]
    double gyroTrendSigma = units::degphToRadps(0.05) / 3600.0;  ///< [rad/s²] (0.05 °/h per hour)
    double gyroRandomWalk = 0.01 * units::kDegree / 60.0;        ///< ARW [rad/√s] (0.01 °/√h)
    double gyroScaleSigma = 200.0 * units::kPpm;                 ///< residual scale error [1]
    double accelBiasSigma = 1.5e-4;                              ///< per axis [g0]
    double accelNoise = 2e-4;                                    ///< per sample [g0]
    double accelScaleSigma = 300.0 * units::kPpm;                ///< per axis [1]
    double frameQuantum = 0.05 * units::kDegree;                 ///< angle sensor step [rad]
};

/// One realisation of the errors (what a particular probe has on a particular run).
struct SensorErrors {
    GyroCalibration calibration;  ///< known GSF and K (written to ~P and applied)
    double gyroBias = 0.0;        ///< b [rad/s]
    double gyroTrend = 0.0;       ///< ḃ [rad/s²]
    double gyroRandomWalk = 0.0;  ///< ARW [rad/√s]
    double gyroScale = 0.0;       ///< residual unknown scale error k [1]
    Eigen::Vector3d accelBias = Eigen::Vector3d::Zero();   ///< [g0]
    Eigen::Vector3d accelScale = Eigen::Vector3d::Zero();  ///< [1]
    double accelNoise = 0.0;                               ///< σ per sample [g0]
    double frameQuantum = 0.0;                             ///< [rad]; 0 = not quantised

    /// A perfect probe: no error at all, no calibration.
    static SensorErrors none() { return {}; }
    /// Draws the random errors (normal, zero mean, the σ given) from rng; the ARW, the
    /// accelerometer noise, the quantisation step and the calibration are copied.
    static SensorErrors draw(const SensorErrorMagnitudes& magnitudes, std::mt19937_64& rng);
};

/// Applies one realisation sample by sample. The white noise comes from its own generator,
/// seeded explicitly: the same seed gives the same readings.
class SensorModel {
  public:
    /// @param sampleInterval dt [s] > 0 (the white rate noise is ARW/√dt per sample).
    SensorModel(const SensorErrors& errors, double sampleInterval, std::uint64_t seed);

    /// Logged gyro rate [rad/s] from the true rate along x [rad/s], the true specific force [g0]
    /// and the time since the start of the run [s].
    double gyro(double trueRate, const Eigen::Vector3d& trueForce, double time);
    /// Logged specific force [g0] from the true one.
    Eigen::Vector3d accel(const Eigen::Vector3d& trueForce);
    /// Logged frame angle [rad], quantised and wrapped to [0, 2π).
    [[nodiscard]] double frameAngle(double trueFrameAngle) const;

    [[nodiscard]] const SensorErrors& errors() const { return errors_; }

  private:
    SensorErrors errors_;
    double gyroSigma_;  ///< σ of the white rate noise per sample [rad/s]
    std::mt19937_64 rng_;
    std::normal_distribution<double> gauss_{0.0, 1.0};
};

}  // namespace apsida::core
