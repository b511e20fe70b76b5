#pragma once
// The simulated probe's sensor errors (conventions §2, shared/reference/sample-logs/README.md):
// the 1σ magnitudes, one drawn realisation, and the model that turns true rates, specific forces
// and frame angles into logged readings.
//
// Gyro, as logged (conventions §2, §8):
//   GYRO = (1 + GSF) · [(1 + k + k_ST (T − T0)) (ω_x + m_y ω_y + m_z ω_z)
//                       + b + ḃ t + b_GM(t) + k_T (T − T0) + (K + δK)·n + w]
//   ω the frame's whole true rate (kinematic plus the Earth's) in frame axes, n the true specific
//   force [g0], t the time since the start of the run, T the probe's temperature. GSF and K are
//   the *known* calibration (written to the log's ~P GSF, GKX..GKZ, and removed by StationSolver
//   as "true = logged / (1 + GSF) − K·n"); k is the residual, unknown scale error the calibration
//   leaves. b, ḃ are the g-independent bias and trend, b_GM the bias instability (a first-order
//   Gauss–Markov process, stationary from the start, advanced exactly from sample to sample), k_T
//   the residual temperature coefficient, δK the residual g-sensitivity, m_y and m_z the input
//   axis misalignment, w the white rate noise of σ ARW/√dt per sample. k_ST (a scale factor that
//   drifts with temperature) is the one source no error budget of the project models: it is there
//   to measure how far a stated accuracy degrades under what it does not know.
// Accelerometers: ACC_i = (1 + s_i) n_i + b_i + noise (σ per sample).
// Frame angle: the true F (a station's positions at their nominal angles plus an indexing error
// drawn per position, ProbeSimulator) quantised to the angle sensor's step and wrapped to [0, 2π).
// Cable depth: logged = true (1 + s_d) + d0 (ProbeSimulator).
//
// This is the simulator's own code path: it draws a tool from the magnitudes (each source's σ
// optionally spread by a factor per run and drawn from a heavier-tailed law) and applies the
// physics to the signals; the processing's error budget shares nothing of it but the data sheet.

#include <Eigen/Core>
#include <cstdint>
#include <random>

#include "core/base/RawLog.h"
#include "core/base/Units.h"
#include "core/sensor/ToolModel.h"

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

    // The sources of a real tool (conventions §8); 0 = absent (the idealised tool).
    double gyroInstabilitySigma = 0.0;        ///< Gauss–Markov steady-state σ [rad/s]
    double gyroInstabilityTime = 300.0;       ///< its correlation time τ [s]
    double gyroTemperatureCoefficient = 0.0;  ///< [rad/s per °C]
    double referenceTemperature = 25.0;       ///< T0 [°C]
    double gyroGSensitivitySigma = 0.0;       ///< residual δK per axis [rad/s per g0]
    double misalignmentYSigma = 0.0;          ///< m_y [rad]
    double misalignmentZSigma = 0.0;          ///< m_z [rad]
    double frameIndexingSigma = 0.0;          ///< per position [rad]
    double depthScaleSigma = 0.0;             ///< s_d [1]
    double depthOffsetSigma = 0.0;            ///< d0 [m]
    /// The scale factor's temperature coefficient k_ST [1/°C]: not in any budget (see above).
    double gyroScaleTemperatureSigma = 0.0;

    // How a tool is drawn.
    /// Each source's σ — every one above, the white noises' (ARW, accelerometer noise) and the
    /// instability's included — is multiplied by a factor of its own drawn uniformly in
    /// [spreadMin, spreadMax] per run (1, 1: the σ as given; 2, 2: every σ doubled).
    double spreadMin = 1.0, spreadMax = 1.0;
    /// Draw every source — the per-run values, the per-position indexing and the per-sample white
    /// noises — from Student's t with 5 degrees of freedom scaled to the same σ (heavier tails)
    /// instead of the normal law.
    bool heavyTails = false;

    /// The magnitudes of a tool model's data sheet, with the known calibration given.
    static SensorErrorMagnitudes fromToolModel(const ToolModel& tool,
                                               const GyroCalibration& calibration);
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

    double gyroInstabilitySigma = 0.0;   ///< this tool's Gauss–Markov σ [rad/s] (spread applied)
    double gyroInstabilityTime = 300.0;  ///< [s]
    double gyroTemperatureCoefficient = 0.0;                         ///< k_T [rad/s per °C]
    double referenceTemperature = 25.0;                              ///< T0 [°C]
    Eigen::Vector3d gSensitivityResidual = Eigen::Vector3d::Zero();  ///< δK [rad/s per g0]
    double misalignmentY = 0.0;                                      ///< m_y [rad]
    double misalignmentZ = 0.0;                                      ///< m_z [rad]
    double frameIndexingSigma = 0.0;  ///< this tool's σ per position [rad] (spread applied)
    /// Heavy tails: the per-position indexing errors and the per-sample white noises (ARW,
    /// accelerometer noise, the instability's drive) drawn from t(5) at their σ, as the per-run
    /// values were.
    bool heavyTails = false;
    double depthScale = 0.0;            ///< s_d [1]
    double depthOffset = 0.0;           ///< d0 [m]
    double gyroScaleTemperature = 0.0;  ///< k_ST [1/°C]

    /// A perfect probe: no error at all, no calibration.
    static SensorErrors none() { return {}; }
    /// Draws the random errors (zero mean, the σ given, each spread and drawn as the magnitudes
    /// say) from rng; the ARW's and the accelerometer noise's σ are spread likewise, the
    /// quantisation step and the calibration copied. A source of σ 0 takes nothing from rng, and
    /// with no spread and normal draws the idealised tool draws as it always did.
    static SensorErrors draw(const SensorErrorMagnitudes& magnitudes, std::mt19937_64& rng);

    /// A unit-variance draw: normal, or Student's t(5) scaled by √(3/5).
    static double unitDraw(bool heavyTails, std::mt19937_64& rng);
};

/// Applies one realisation sample by sample. The white noise comes from its own generator,
/// seeded explicitly: the same seed gives the same readings.
class SensorModel {
  public:
    /// @param sampleInterval dt [s] > 0 (the white rate noise is ARW/√dt per sample).
    SensorModel(const SensorErrors& errors, double sampleInterval, std::uint64_t seed);

    /// Logged gyro rate [rad/s] from the frame's true rate in frame axes [rad/s], the true
    /// specific force [g0], the time since the start of the run [s] and the temperature [°C].
    /// Called once per sample, in time order (the instability advances by one sample interval).
    double gyro(const Eigen::Vector3d& trueRate, const Eigen::Vector3d& trueForce, double time,
                double temperature);
    /// Logged specific force [g0] from the true one.
    Eigen::Vector3d accel(const Eigen::Vector3d& trueForce);
    /// Logged frame angle [rad], quantised and wrapped to [0, 2π).
    [[nodiscard]] double frameAngle(double trueFrameAngle) const;

    [[nodiscard]] const SensorErrors& errors() const { return errors_; }

  private:
    SensorErrors errors_;
    double gyroSigma_;               ///< σ of the white rate noise per sample [rad/s]
    double instability_ = 0.0;       ///< b_GM now [rad/s]
    double instabilityDecay_ = 1.0;  ///< e^(−dt/τ)
    double instabilityDrive_ = 0.0;  ///< σ √(1 − e^(−2dt/τ))
    bool started_ = false;
    std::mt19937_64 rng_;
    std::normal_distribution<double> gauss_{0.0, 1.0};
    std::student_t_distribution<double> student_{5.0};
    static constexpr double kStudentScale = 0.7745966692414834;  ///< √(3/5)

    /// A unit-variance draw per sample (white noises, the instability's drive).
    double unit();
};

}  // namespace apsida::core
