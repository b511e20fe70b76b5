#pragma once
// The tool model: the sensor data sheet of one tool class (conventions §8) and its operational
// limits. It says how large each error source of a real one-axis tool is (1σ of the draw of one
// tool, one calibration), not what a particular tool's errors are. Two code paths read it and
// share nothing else: the simulator draws a tool from it and makes the raw signals
// (core/simulation), the error budget propagates its magnitudes to the stated σ, ellipses and
// TVD intervals (core/station, core/continuous, core/processing/RunUncertainty). The propagating
// model is `apsida-1ax`; this is its input, and its name is never that one's: the shipped data
// sheet is `datasheet-1ax`, a tool measured by `apsida-cli allan --save-tool` is named after its
// record.
//
// Units are SI inside (rad, rad/s, m, s); io/ToolModelFile reads and writes it as JSON in the
// trade's units (°/h, °/√h, ppm, degrees, metres).

#include <string>

#include "core/base/Units.h"

namespace apsida::core {

struct GyroDataSheet {
    double angleRandomWalk = 0.01 * units::kDegree / 60.0;   ///< ARW [rad/√s] (0.01 °/√h)
    double biasSigma = units::degphToRadps(0.033);           ///< run-to-run constant bias [rad/s]
    double trendSigma = units::degphToRadps(0.05) / 3600.0;  ///< the bias trend [rad/s²]
    /// Bias instability as a first-order Gauss–Markov process: steady-state σ [rad/s] and
    /// correlation time τ [s] (its Allan deviation peaks at about 0.62 σ near 1.9 τ).
    double instabilitySigma = units::degphToRadps(0.05);
    double instabilityTime = 300.0;
    /// Residual temperature coefficient of the bias after compensation [rad/s per °C], about
    /// referenceTemperature.
    double temperatureCoefficient = units::degphToRadps(0.004);
    double referenceTemperature = 25.0;  ///< [°C]
    /// Residual g-sensitivity per axis after the calibration's GKX..GKZ [rad/s per g0].
    double gSensitivitySigma = units::degphToRadps(0.004);
    double scaleFactorSigma = 200.0 * units::kPpm;  ///< residual scale-factor error [1]
    /// Input-axis misalignment towards the frame's y and z axes [rad]: the gyro reads
    /// ω_x + m_y ω_y + m_z ω_z of the frame's whole rate.
    double misalignmentYSigma = 0.05 * units::kDegree;
    double misalignmentZSigma = 0.05 * units::kDegree;
};

struct AccelerometerDataSheet {
    double biasSigma = 1.5e-4;  ///< per axis [g0]
    double noise = 2e-4;        ///< white noise per sample [g0] (the data show their own)
    double scaleFactorSigma = 300.0 * units::kPpm;  ///< per axis [1]
};

struct FrameDataSheet {
    /// Indexing: a position's true angle is the nominal one plus this, drawn per position [rad].
    double indexingSigma = 0.15 * units::kDegree;
    double quantum =
        0.05 * units::kDegree;  ///< the angle sensor's step [rad]; it reads the true angle
};

struct DepthDataSheet {
    /// The cable's depth: logged = true (1 + s) + d0, both per run.
    double scaleFactorSigma = 5e-4;  ///< s [1]
    double offsetSigma = 0.2;        ///< d0 [m]
};

/// What the tool can do at the rig (the survey planner's constraints).
struct OperationalLimits {
    double turnTime = 5.0;      ///< a frame turn of 90° [s]
    double settleTime = 3.0;    ///< after a turn, before a dwell counts [s]
    double minDwell = 20.0;     ///< per position [s]
    double maxDwell = 300.0;    ///< [s]
    double minSpeed = 0.2;      ///< logging speed [m/s]
    double maxSpeed = 1.5;      ///< [m/s]
    double sampleRate = 100.0;  ///< [Hz]
};

struct ToolModel {
    /// An identifier the passport and result.json print (a file's "name"); the defaults are codes,
    /// not sentences, so they read the same in every language. The data sheet's is
    /// `datasheet-1ax` (not `apsida-1ax`: that is the error model that propagates it).
    std::string name = "datasheet-1ax";
    GyroDataSheet gyro;
    AccelerometerDataSheet accelerometers;
    FrameDataSheet frame;
    DepthDataSheet depth;
    double latitudeSigma = 1e-4 * units::kDegree;  ///< of the wellhead latitude given [rad]
    OperationalLimits limits;
};

/// The defaults of the structs above are the data sheet of the issue on honest accuracy (and of the
/// realistic sample logs, shared/reference/sample-logs/realistic/README.md): ARW 0.01 °/√h, bias
/// 0.033 °/h, trend 0.05 °/h per hour, Gauss–Markov 0.05 °/h with τ 300 s, 0.004 °/h per °C about
/// 25 °C, 0.004 °/h/g per axis, scale 200 ppm, misalignment 0.05° towards y and towards z;
/// accelerometers 1.5·10⁻⁴ g bias, 2·10⁻⁴ g noise, 300 ppm scale; frame indexing 0.15°,
/// quantised 0.05°; depth scale 5·10⁻⁴ and offset 0.2 m; latitude 10⁻⁴°.
ToolModel defaultToolModel();  // = ToolModel{}

/// The idealised tool of the project's earlier budget and of the idealised sample logs: the same
/// bias, trend, ARW, scale factors and accelerometers, none of the real tool's sources
/// (instability, temperature, g-sensitivity residual, misalignment, indexing, depth).
ToolModel idealisedToolModel();

}  // namespace apsida::core
