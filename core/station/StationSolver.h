#pragma once
// One multi-position station, from its position means to its azimuth, inclination, housing-mark
// toolface and heading, each with the σ of the whole predicted budget (conventions §3–§5).

#include <span>
#include <string>

#include "core/base/EarthModel.h"
#include "core/base/Message.h"
#include "core/base/Result.h"
#include "core/station/AccelerometerFit.h"
#include "core/station/PositionMean.h"
#include "core/station/RateSolver.h"
#include "core/station/StationSettings.h"
#include "core/station/StationState.h"

namespace apsida::core {

/// An angle with its predicted 1σ [rad].
struct AngleEstimate {
    double value = 0.0;
    double sigma = 0.0;
};

struct StationResult {
    RateSolution rates;  ///< ω1, ω2, b, ḃ with the covariance of (ω1, ω2)
    AccelerometerFit accelerometers;
    StateVector state = StateVector::Zero();
    StateCovariance covariance = StateCovariance::Zero();

    AngleEstimate inclination;
    bool azimuthDefined = false;  ///< false for a `vertical` station
    AngleEstimate azimuth;        ///< by the chosen formula, true north, [0, 2π)
    AzimuthFormula formula = AzimuthFormula::Vertical;
    Message reason;                                  ///< why that formula (its kind, numbers)
    AngleEstimate azimuthSin, azimuthTg, azimuthMl;  ///< every formula, shown beside

    bool toolfaceDefined = false;       ///< false for a `vertical` station
    AngleEstimate housingToolface;      ///< gravity toolface of the housing mark, trade's sense
    AngleEstimate housingHeading;       ///< housing-mark heading A + TF, clockwise from true north
    AngleEstimate housingHeadingPaper;  ///< the paper's small-tilt form F_1 − Φ0 (eq. 13, 15)
    double earthRateCheck = 0.0;        ///< measured minus expected horizontal Earth rate [rad/s]
    double earthRateCheckSigma = 0.0;   ///< its predicted 1σ [rad/s], at the azimuth used
    /// The azimuths are the mirror 180° − A of the formulas' own (mirrorQuadrant): a derivative of
    /// the formula by the state changes its sign.
    bool quadrantMirrored = false;
};

/// Calibrates the positions' rates (scale factor, g-dependent drift), solves the rate model with
/// the chosen estimator, fits the accelerometers and derives every angle with its σ.
Result<StationResult> solveStation(std::span<const PositionMean> positions, const EarthModel& earth,
                                   const StationSettings& settings);

/// Takes the other quadrant branch near horizontal, where a transverse gyro cannot tell A from
/// 180° − A: every azimuth (chosen, sin, tg, ML) becomes its mirror, both headings turn with the
/// chosen azimuth (H = A + TF; the toolface stays), the Earth-rate check is evaluated again at the
/// new azimuth, and quadrantMirrored toggles. The σ stay (the mirror's slopes have the same size).
void mirrorQuadrant(StationResult& result);

/// The state covariance of §4: the estimator's (ω1, ω2) block, the accelerometer fit with the
/// unobservable z bias and the scale factors, the gyro scale factor, latitude and frame angle.
/// The frame-angle noise enters twice: F_1 itself, and ψ1 through the increments F_k − F_1 of the
/// fit, so that ψ_h = ψ1 − F_1 keeps only the mean of the K readings' errors: σ²/K for
/// independent readings, σ² for one common error (budget.frameAngleCorrelation).
StateCovariance stationCovariance(const RateSolution& rates, const AccelerometerFit& accel,
                                  const ErrorBudget& budget, std::size_t positions);

}  // namespace apsida::core
