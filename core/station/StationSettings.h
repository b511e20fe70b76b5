#pragma once
// Settings of a station's solution: the estimator, the formula policy, the calibration applied to
// the gyro, and the error budget beyond the noise measured in the data.

#include <Eigen/Core>
#include <optional>
#include <string_view>

#include "core/base/RawLog.h"
#include "core/base/Result.h"
#include "core/base/Units.h"
#include "core/sensor/ToolModel.h"
#include "core/station/RateSolver.h"

namespace apsida::core {

/// Which azimuth formula a station uses (conventions §4).
enum class FormulaPolicy {
    Auto,  ///< the one of sin and tg with the smaller full-budget σ (ties go to tg)
    Rule,  ///< the paper's rule: sin when |tan A| < 1/cos θ, else tg
    Sin,
    Tg,
    Ml,
};

enum class AzimuthFormula { Sin, Tg, Ml, Vertical };

std::string_view toString(FormulaPolicy policy);
std::string_view toString(AzimuthFormula formula);
Result<FormulaPolicy> formulaPolicyFromString(std::string_view name);

/// The 1σ of the error sources that the data of one station cannot show. The defaults are the
/// idealised tool's (the sources the project's budget had before conventions §8); a run takes
/// its budget from the tool model (fromToolModel).
struct ErrorBudget {
    double gyroScaleSigma = 200.0 * units::kPpm;   ///< residual gyro scale-factor error [1]
    double accelBiasSigma = 1.5e-4;                ///< accelerometer bias [g0]; x, y are fitted
    double accelScaleSigma = 300.0 * units::kPpm;  ///< accelerometer scale factor [1]
    double latitudeSigma = 1e-4 * units::kDegree;  ///< latitude [rad]
    /// Frame-angle sensor [rad]: 0.05° quantisation, σ = q/√12.
    double frameAngleSigma = 0.05 * units::kDegree / 3.4641016151377544;
    /// Correlation of the frame-angle errors of one station's K readings: 1 = one error common to
    /// all (quantised readings of exact turns: the readings step by exactly 90.00°, as in the
    /// idealised simulator and sample logs), 0 = independent readings (a real frame's indexing
    /// puts each position off its nominal angle, and each reading's quantisation error is its
    /// own). None: from the data — 1 when every increment F_k − F_1 is a multiple of 90° to
    /// 10⁻⁶ rad, else 0. ψ_h = ψ1 − F_1 keeps σ²(ρ + (1 − ρ)/K); the azimuth does not depend on it.
    std::optional<double> frameAngleCorrelation;
    double misalignmentYSigma = 0.0;  ///< the gyro's input axis towards y [rad]
    double gSensitivitySigma = 0.0;   ///< residual g-sensitivity per axis [rad/s per g0]
    /// The gyro's bias instability (Gauss–Markov σ [rad/s], τ [s]): correlates the position means
    /// beyond what their own scatter shows.
    double instabilitySigma = 0.0;
    double instabilityTime = 300.0;

    /// The station's budget of a tool model's data sheet.
    static ErrorBudget fromToolModel(const ToolModel& tool);
};

struct StationSettings {
    RateEstimator estimator = RateEstimator::LeastSquares;
    FormulaPolicy formula = FormulaPolicy::Auto;
    /// Below this inclination the azimuth is not reported: formula `vertical`, heading only.
    double verticalInclination = 0.5 * units::kDegree;
    GyroCalibration gyro;
    ErrorBudget budget;
};

}  // namespace apsida::core
