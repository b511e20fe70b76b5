#pragma once
// The in-run / out-run comparison of the same well (conventions §6, beyond the paper): the
// continuous passes down and up compared at the depths both reached, and point stations surveyed
// twice at the same depth, against the usual acceptance of the trade — and against what the run's
// own error budget expects of the difference (expectComparison).
//
// The expected 1σ of a difference d = x_out − x_in (azimuth or inclination) under the budget of
// `apsida-1ax` (RunUncertainty.h), each source k with its 1σ effect e_k on a point:
//
//     σ_d² = Σ_k (e_k(out) − e_k(in))²  +  r(in)² + r(out)²
//
// over every source of the run: the tool's constants (gyro scale factor, latitude, misalignments,
// g-sensitivities, temperature coefficient, the accelerometers' z bias and scale factors) and the
// stations both passes rest on (the bottom station closes the in-run and starts the out-run) are
// one value each, so they enter once, through the difference of their effects on the two points
// (for the same depth and nearly the same attitude they nearly cancel); the sources of one pass
// only (its random-walk increments, its bridges, its own stations' azimuth and drift errors) have
// e_k = 0 on the other and so add from both; r is a point's own independent error (a station's
// inclination; a continuous point's inclination noise, the accelerometers' white noise through the
// smoothing). The cable depth's scale factor and offset are the run's: the two points stand at the
// same logged depth, so the same true depth, and they cancel exactly.

#include <vector>

#include "core/base/Units.h"
#include "core/processing/RunSurvey.h"
#include "core/sensor/ToolModel.h"

namespace apsida::core {

struct ComparisonSettings {
    double inclinationTolerance = 0.23 * units::kDegree;  ///< |ΔInc| at most [rad]
    double azimuthTolerance = 1.0 * units::kDegree;       ///< |ΔAz| at most, above … [rad]
    double azimuthToleranceLow = 5.0 * units::kDegree;    ///< … and below …
    double lowInclination = 10.0 * units::kDegree;        ///< … this inclination [rad]
    double stationDepthTolerance = 1.0;  ///< two stations are at the same depth within [m]
};

struct ComparisonRow {
    enum class Kind { Continuous, Station };
    Kind kind = Kind::Continuous;
    double measuredDepth = 0.0;                        ///< [m]
    double inclinationIn = 0.0, inclinationOut = 0.0;  ///< [rad]
    double azimuthIn = 0.0, azimuthOut = 0.0;          ///< [rad]
    double inclinationDifference = 0.0;                ///< out − in [rad]
    double azimuthDifference = 0.0;                    ///< out − in, wrapped to (−π, π] [rad]
    double azimuthTolerance = 0.0;  ///< the one that applies at this inclination [rad]
    bool accepted = false;
    double timeIn = 0.0, timeOut = 0.0;  ///< the two points' times (a station's middle) [s]
    /// The expected 1σ of inclinationDifference and azimuthDifference under the run's budget
    /// (expectComparison; the formula above) [rad]; expectedStated false: not computed.
    double inclinationDifferenceSigma = 0.0, azimuthDifferenceSigma = 0.0;
    bool expectedStated = false;
    /// Both differences within ±2σ of their expected band (kExpectedBand).
    bool withinExpected = false;
};

/// The expected band's half-width in σ: ±2σ (about 95 % of a normal difference).
inline constexpr double kExpectedBand = 2.0;

/// The rows in MD order; empty when the run has no second pass.
std::vector<ComparisonRow> compareInRunOutRun(const RunSurvey& run,
                                              const ComparisonSettings& settings = {});

/// The accelerometers' white noise per sample as a log shows it [g0]: the median |first
/// difference| of ACCX and ACCY over the log, / (0.6745 √2) (robust to the frame's turns and the
/// motion, a few samples among thousands); 0 with fewer than 10 samples.
double accelerometerNoiseOf(const RawSamples& samples);

/// Sets each row's expected σ of its differences and withinExpected, from the run's budget under
/// the tool model (oneAxisBudgetAtPoints) and, for a continuous point's inclination, the
/// accelerometers' white noise σ per sample [g0] through the span's smoothing of `filterWindow`
/// [s] (twice; ContinuousSettings). Rows stay unstated when the budget cannot be built.
void expectComparison(std::vector<ComparisonRow>& rows, const RunSurvey& run, const ToolModel& tool,
                      double accelerometerNoise, double filterWindow);

}  // namespace apsida::core
