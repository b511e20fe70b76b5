#pragma once
// One multi-position station, from its position means to its azimuth, inclination, housing-mark
// toolface and heading, each with the σ of the whole predicted budget (conventions §3–§5).

#include <span>
#include <string>

#include "core/base/EarthModel.h"
#include "core/base/Message.h"
#include "core/base/Result.h"
#include "core/station/AccelerometerFit.h"
#include "core/station/ErrorPropagation.h"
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
    /// Near horizontal the sign of cos A may be wrong (the quadrant, A or 180° − A): the variance
    /// that adds, P(wrong sign) · (180° − 2A)², P from how many σ of C the sign stands from zero
    /// [rad²] (P weighed by the firm neighbouring stations too). In azimuth.sigma already (and in
    /// the budget's own part of the station); 0 where the quadrant is firm or set by the user.
    /// processLog's point survey sets it.
    double quadrantVariance = 0.0;
    /// The ML formula's weight (the inverse covariance of S, C from the rates'), for its slopes.
    Eigen::Matrix2d mlWeight = Eigen::Matrix2d::Identity();
};

/// The azimuth the station reports (its chosen formula: sin, tg or ML with its weight) as a
/// function of the state, in the formula's own branch: a mirrored station's slopes have the
/// opposite sign (quadrantMirrored).
AngleOfState reportedAzimuth(const StationResult& result);

/// The noiseless state at which the station's σ are linearised (the model state of its ML
/// azimuth, conventions §4).
StateVector linearisationState(const StationResult& result);

/// Calibrates the positions' rates (scale factor, g-dependent drift), solves the rate model with
/// the chosen estimator, fits the accelerometers and derives every angle with its σ.
Result<StationResult> solveStation(std::span<const PositionMean> positions, const EarthModel& earth,
                                   const StationSettings& settings);

/// Takes the other quadrant branch near horizontal, where a transverse gyro cannot tell A from
/// 180° − A: every azimuth (chosen, sin, tg, ML) becomes its mirror, both headings turn with the
/// chosen azimuth (H = A + TF; the toolface stays), the Earth-rate check is evaluated again at the
/// new azimuth, and quadrantMirrored toggles. The σ stay (the mirror's slopes have the same size).
void mirrorQuadrant(StationResult& result);

/// The state covariance of §4 and §8: the estimator's (ω1, ω2) block (with the bias instability
/// where the budget has one), the accelerometer fit, and the tool's own errors on their indices
/// (gyro scale factor, latitude, input-axis misalignment towards y, residual g-sensitivity, the
/// unobservable z accelerometer bias, the accelerometer scale factors). The frame-angle noise
/// enters twice: F_1 itself, and ψ1 through the increments F_k − F_1 of the fit, so that
/// ψ_h = ψ1 − F_1 keeps only the mean of the K readings' errors: σ²/K for independent readings
/// (frameCorrelation 0), σ² for one common error (1).
StateCovariance stationCovariance(const RateSolution& rates, const AccelerometerFit& accel,
                                  const ErrorBudget& budget, std::size_t positions,
                                  double frameCorrelation);

/// The correlation of a station's frame-angle readings: the budget's, or from the readings
/// (ErrorBudget::frameAngleCorrelation).
double frameReadingCorrelation(std::span<const PositionMean> positions, const ErrorBudget& budget);

}  // namespace apsida::core
