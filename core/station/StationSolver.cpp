#include "core/station/StationSolver.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/base/Conventions.h"
#include "core/base/Units.h"
#include "core/station/AzimuthFormulas.h"
#include "core/station/ErrorPropagation.h"
#include "core/station/NearVertical.h"
#include "core/station/PositionStatistics.h"

namespace apsida::core {

namespace {

std::vector<RateObservation> calibratedRates(std::span<const PositionMean> positions,
                                             const GyroCalibration& gyro) {
    std::vector<RateObservation> obs;
    obs.reserve(positions.size());
    const double scale = 1.0 + gyro.scaleFactor;
    for (const PositionMean& p : positions) {
        RateObservation o;
        o.angleIncrement = p.frameAngle - positions.front().frameAngle;
        o.time = p.time;
        o.duration = p.duration;
        o.rate = p.rate / scale - gyro.gSensitivity.dot(p.specificForce);
        o.variance = p.rateVariance / (scale * scale);
        obs.push_back(o);
    }
    return obs;
}

/// Inverse covariance of (S, C) from the gyro noise of (ω1, ω2): S, C are (ω1, ω2) turned by ψ1.
Eigen::Matrix2d mlWeight(const StateVector& x, const Eigen::Matrix2d& rateCovariance) {
    const double psi = conventions::frameToolfaceFromAccel(correctedForce(x));
    Eigen::Matrix2d rot;
    rot << -std::cos(psi), std::sin(psi), std::sin(psi), std::cos(psi);
    const Eigen::Matrix2d cov = rot * rateCovariance * rot.transpose();
    if (!(cov.determinant() > 0.0))
        return Eigen::Matrix2d::Identity();
    const Eigen::Matrix2d w = cov.inverse();
    return w / w.trace();
}

/// The value of f at the measured state x, its σ linearised at the model state xs.
AngleEstimate estimate(const AngleOfState& f, const StateVector& x, const StateVector& xs,
                       const StateCovariance& p) {
    return {f(x), angleSigma(f, xs, p)};
}

/// The noiseless state of the station's best-estimate attitude: the rates the model predicts at
/// azimuth A with the measured tilt and latitude. Each formula's σ is linearised there, not at its
/// own noisy output, where the sin formula can sit on its clamp |S/R| = 1 with a zero slope.
StateVector modelState(const StateVector& x, double azimuth) {
    const Eigen::Vector3d force = correctedForce(x);
    const Eigen::Matrix3d c =
        conventions::bodyToEnu(azimuth, conventions::inclinationFromAccel(force),
                               conventions::frameToolfaceFromAccel(force));
    const Eigen::Vector3d rate =
        conventions::earthRateBody(c, EarthModel::earthRate(), x(kLatitude));
    StateVector xs = x;
    xs(kOmega1) = rate.x();
    xs(kOmega2) = rate.y();
    xs(kGyroScale) = 0.0;
    return xs;
}

/// σ of the Earth-rate check at a fixed azimuth: the measured rate moves with the state, the
/// expected one with the latitude.
double checkSigma(double azimuth, const StateVector& x, const StateCovariance& p) {
    return angleSigma([azimuth](const StateVector& s) { return earthRateCheck(s, azimuth); }, x, p);
}

}  // namespace

double frameReadingCorrelation(std::span<const PositionMean> positions, const ErrorBudget& budget) {
    if (budget.frameAngleCorrelation)
        return *budget.frameAngleCorrelation;
    // Readings that step by exact multiples of 90° share their quantisation error (an ideal
    // frame); any other step (a real frame's indexing, conventions §8) leaves each its own.
    for (const PositionMean& p : positions) {
        const double step = p.frameAngle - positions.front().frameAngle;
        const double quarter = units::kPi / 2.0;
        if (std::abs(step - quarter * std::round(step / quarter)) > 1e-6)
            return 0.0;
    }
    return 1.0;
}

StateCovariance stationCovariance(const RateSolution& rates, const AccelerometerFit& accel,
                                  const ErrorBudget& budget, std::size_t positions,
                                  double frameCorrelation) {
    StateCovariance p = StateCovariance::Zero();
    p.block<2, 2>(kOmega1, kOmega1) = rates.covariance;
    p.block<3, 3>(kForceX, kForceX) = accel.covariance;
    const Eigen::Vector3d& f = accel.specificForceFirst;
    // The tool's own errors, each on its own index (the transverse accelerometer biases are
    // fitted; the z bias does not turn with the frame and stays).
    p(kGyroScale, kGyroScale) = budget.gyroScaleSigma * budget.gyroScaleSigma;
    p(kLatitude, kLatitude) = budget.latitudeSigma * budget.latitudeSigma;
    p(kMisalignmentY, kMisalignmentY) = budget.misalignmentYSigma * budget.misalignmentYSigma;
    p(kGSensitivityX, kGSensitivityX) = budget.gSensitivitySigma * budget.gSensitivitySigma;
    p(kGSensitivityY, kGSensitivityY) = budget.gSensitivitySigma * budget.gSensitivitySigma;
    p(kAccelBiasZ, kAccelBiasZ) = budget.accelBiasSigma * budget.accelBiasSigma;
    for (StateIndex i : {kAccelScaleX, kAccelScaleY, kAccelScaleZ})
        p(i, i) = budget.accelScaleSigma * budget.accelScaleSigma;
    // Frame-angle readings e_k: F_1 is off by e_1; the rate model and the accelerometer fit share
    // the increments F_k − F_1, so both refer to a frame turned by e_1 − ē, which turns (ω1, ω2)
    // and (n_x, n_y) together (leaving S, C and so A unchanged) and ψ_h = ψ1 − F_1 off by −ē.
    // With correlation ρ between the readings, var(e_1 − ē) = σ²(1 − ρ)(1 − 1/K).
    const double f2 = budget.frameAngleSigma * budget.frameAngleSigma;
    const double shared = f2 * (1.0 - frameCorrelation) *
                          (1.0 - 1.0 / static_cast<double>(std::max<std::size_t>(1, positions)));
    StateVector along = StateVector::Zero();
    along(kOmega1) = rates.omega2;
    along(kOmega2) = -rates.omega1;
    along(kForceX) = f.y();
    along(kForceY) = -f.x();
    p += shared * along * along.transpose();
    p.col(kFrameAngle) += shared * along;
    p.row(kFrameAngle) += shared * along.transpose();
    p(kFrameAngle, kFrameAngle) = f2;
    return p;
}

Result<StationResult> solveStation(std::span<const PositionMean> positions, const EarthModel& earth,
                                   const StationSettings& settings) {
    const std::vector<RateObservation> obs = calibratedRates(positions, settings.gyro);
    // The bias instability correlates the position means beyond their own scatter: generalised
    // least squares (the closed forms: their covariance) with it.
    const Eigen::MatrixXd instability = gaussMarkovMeanCovariance(
        obs, settings.budget.instabilitySigma, settings.budget.instabilityTime);
    Result<RateSolution> rates = solveRates(obs, settings.estimator, instability);
    if (!rates)
        return rates.failure();
    Result<AccelerometerFit> accel = fitAccelerometers(positions);
    if (!accel)
        return accel.failure();

    StationResult r;
    r.rates = std::move(rates).value();
    r.accelerometers = std::move(accel).value();
    StateVector& x = r.state;
    x(kOmega1) = r.rates.omega1;
    x(kOmega2) = r.rates.omega2;
    x.segment<3>(kForceX) = r.accelerometers.specificForceFirst;
    x(kGyroScale) = 0.0;
    x(kLatitude) = earth.latitude();
    x(kFrameAngle) = positions.front().frameAngle;
    r.covariance = stationCovariance(r.rates, r.accelerometers, settings.budget, positions.size(),
                                     frameReadingCorrelation(positions, settings.budget));
    const StateCovariance& p = r.covariance;

    r.inclination = estimate(
        [](const StateVector& s) { return conventions::inclinationFromAccel(correctedForce(s)); },
        x, x, p);

    // H = A − ψ_h = A − ψ1 + F_1 (§5), through the formula that gave A.
    const auto headingFrom = [](const AngleOfState& azimuth) -> AngleOfState {
        return [azimuth](const StateVector& s) {
            const double psi = conventions::frameToolfaceFromAccel(correctedForce(s));
            return units::wrapTwoPi(azimuth(s) - psi + s(kFrameAngle));
        };
    };
    r.housingHeadingPaper =
        estimate([](const StateVector& s) { return housingHeadingPaper(s); }, x, x, p);

    if (r.inclination.value < settings.verticalInclination) {
        r.formula = AzimuthFormula::Vertical;
        r.reason = {
            MessageKind::FormulaVertical,
            {units::radToDeg(r.inclination.value), units::radToDeg(settings.verticalInclination)}};
        r.housingHeading =
            estimate([](const StateVector& s) { return exactAttitude(s).housingHeading; }, x, x, p);
        // Near vertical A is not defined, but atan2(S, C / cos θ) still points the horizontal
        // rate the station measured, whose magnitude is what the check compares.
        r.earthRateCheck = earthRateCheck(x, azimuthTg(x));
        r.earthRateCheckSigma = checkSigma(azimuthTg(x), x, p);
        return r;
    }

    const Eigen::Matrix2d weight = mlWeight(x, r.rates.covariance);
    r.mlWeight = weight;
    const AngleOfState sinA = [](const StateVector& s) { return azimuthSin(s); };
    const AngleOfState tgA = [](const StateVector& s) { return azimuthTg(s); };
    const AngleOfState mlA = [weight](const StateVector& s) { return azimuthMl(s, weight); };
    const StateVector xs = modelState(x, mlA(x));
    r.azimuthSin = estimate(sinA, x, xs, p);
    r.azimuthTg = estimate(tgA, x, xs, p);
    r.azimuthMl = estimate(mlA, x, xs, p);

    switch (settings.formula) {
        case FormulaPolicy::Auto:
            if (r.azimuthSin.sigma < r.azimuthTg.sigma) {
                r.formula = AzimuthFormula::Sin;
                r.reason = {
                    MessageKind::FormulaAutoSin,
                    {units::radToDeg(r.azimuthSin.sigma), units::radToDeg(r.azimuthTg.sigma)}};
            } else {
                r.formula = AzimuthFormula::Tg;
                r.reason = {
                    MessageKind::FormulaAutoTg,
                    {units::radToDeg(r.azimuthTg.sigma), units::radToDeg(r.azimuthSin.sigma)}};
            }
            break;
        case FormulaPolicy::Rule: {
            // The rule is evaluated at the best azimuth available, the ML one.
            const double tanA = std::abs(std::tan(r.azimuthMl.value));
            const double secT = 1.0 / std::abs(std::cos(r.inclination.value));
            r.formula = tanA < secT ? AzimuthFormula::Sin : AzimuthFormula::Tg;
            r.reason = {tanA < secT ? MessageKind::FormulaRuleSin : MessageKind::FormulaRuleTg,
                        {tanA, secT}};
            break;
        }
        case FormulaPolicy::Sin:
            r.formula = AzimuthFormula::Sin;
            r.reason = {MessageKind::FormulaForcedSin};
            break;
        case FormulaPolicy::Tg:
            r.formula = AzimuthFormula::Tg;
            r.reason = {MessageKind::FormulaForcedTg};
            break;
        case FormulaPolicy::Ml:
            r.formula = AzimuthFormula::Ml;
            r.reason = {MessageKind::FormulaForcedMl};
            break;
    }
    const AngleOfState& chosen = r.formula == AzimuthFormula::Sin  ? sinA
                                 : r.formula == AzimuthFormula::Tg ? tgA
                                                                   : mlA;
    r.azimuthDefined = true;
    r.azimuth = r.formula == AzimuthFormula::Sin  ? r.azimuthSin
                : r.formula == AzimuthFormula::Tg ? r.azimuthTg
                                                  : r.azimuthMl;
    r.toolfaceDefined = true;
    r.housingToolface = estimate([](const StateVector& s) { return housingToolface(s); }, x, xs, p);
    r.housingHeading = estimate(headingFrom(chosen), x, xs, p);
    r.earthRateCheck = earthRateCheck(x, r.azimuth.value);
    r.earthRateCheckSigma = checkSigma(r.azimuth.value, xs, p);
    return r;
}

AngleOfState reportedAzimuth(const StationResult& r) {
    switch (r.formula) {
        case AzimuthFormula::Sin:
            return [](const StateVector& s) { return azimuthSin(s); };
        case AzimuthFormula::Tg:
            return [](const StateVector& s) { return azimuthTg(s); };
        case AzimuthFormula::Ml:
        case AzimuthFormula::Vertical:
            break;
    }
    const Eigen::Matrix2d w = r.mlWeight;
    return [w](const StateVector& s) { return azimuthMl(s, w); };
}

StateVector linearisationState(const StationResult& r) {
    // The ML azimuth of the formulas' own branch (a mirrored result holds its mirror).
    const double ml =
        r.quadrantMirrored ? units::wrapTwoPi(units::kPi - r.azimuthMl.value) : r.azimuthMl.value;
    return modelState(r.state, ml);
}

void mirrorQuadrant(StationResult& r) {
    if (!r.azimuthDefined)
        return;
    const double before = r.azimuth.value;
    for (AngleEstimate* e : {&r.azimuth, &r.azimuthSin, &r.azimuthTg, &r.azimuthMl})
        e->value = units::wrapTwoPi(units::kPi - e->value);
    const double turn = r.azimuth.value - before;
    r.housingHeading.value = units::wrapTwoPi(r.housingHeading.value + turn);
    r.housingHeadingPaper.value = units::wrapTwoPi(r.housingHeadingPaper.value + turn);
    r.earthRateCheck = earthRateCheck(r.state, r.azimuth.value);
    r.earthRateCheckSigma =
        checkSigma(r.azimuth.value, modelState(r.state, r.azimuthMl.value), r.covariance);
    r.quadrantMirrored = !r.quadrantMirrored;
}

}  // namespace apsida::core
