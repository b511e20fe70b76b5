// Property tests of the whole station (conventions §3–§5): noiseless readings generated from random
// (A, θ, ψ, φ, F, bias, trend, g-sensitivity, scale factor) through the attitude matrix are solved
// back to 1e-9 rad by least squares and by the corrected form, by the sin, tg and ML formulas and
// by the exact near-vertical form; the formula policies choose as §4 says.

#include <gtest/gtest.h>

#include <random>

#include "MessagePrint.h"
#include "SyntheticStation.h"
#include "core/base/Units.h"
#include "core/station/AzimuthFormulas.h"
#include "core/station/NearVertical.h"
#include "core/station/StationSolver.h"

namespace apsida::test {
namespace {

using namespace apsida::core;
using units::degToRad;
using units::radToDeg;

StationTruth randomTruth(std::mt19937_64& rng, double minInc, double maxInc) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    StationTruth t;
    t.azimuth = 2 * units::kPi * u(rng);
    t.inclination = degToRad(minInc + (maxInc - minInc) * u(rng));
    t.toolface = 2 * units::kPi * u(rng);
    t.latitude = degToRad(-75.0 + 150.0 * u(rng));
    t.frameAngle = 2 * units::kPi * u(rng);
    t.bias = units::degphToRadps(2.0 * (u(rng) - 0.5));
    t.trend = units::degphToRadps(1.0 * (u(rng) - 0.5)) / 3600.0;
    t.gSensitivity = units::degphToRadps(0.05) * Eigen::Vector3d(u(rng), u(rng), u(rng));
    t.gyroScale = 500e-6 * (u(rng) - 0.5);
    return t;
}

StationSettings settingsFor(const StationTruth& t, RateEstimator e, FormulaPolicy f) {
    StationSettings s;
    s.estimator = e;
    s.formula = f;
    s.gyro.gSensitivity = t.gSensitivity;
    s.gyro.scaleFactor = t.gyroScale;
    return s;
}

TEST(StationSolver, NoiselessStationsAreSolvedBackExactly) {
    std::mt19937_64 rng(31);
    for (int i = 0; i < 400; ++i) {
        // Away from the singular directions of each formula (|cos A| and cos θ not tiny).
        StationTruth t = randomTruth(rng, 1.0, 80.0);
        if (std::abs(std::cos(t.azimuth)) < 0.05)
            continue;
        const auto pos = makeStation(t, idealIncrements(), equalTimes(5, 45.0), {}, rng);
        for (RateEstimator e : {RateEstimator::LeastSquares, RateEstimator::Corrected}) {
            const auto r =
                solveStation(pos, EarthModel(t.latitude), settingsFor(t, e, FormulaPolicy::Auto));
            ASSERT_TRUE(r.ok()) << r.error();
            EXPECT_NEAR(r->inclination.value, t.inclination, 1e-12);
            EXPECT_NEAR(angleDiff(r->azimuthSin.value, t.azimuth), 0.0, 1e-9);
            EXPECT_NEAR(angleDiff(r->azimuthTg.value, t.azimuth), 0.0, 1e-9);
            EXPECT_NEAR(angleDiff(r->azimuthMl.value, t.azimuth), 0.0, 1e-9);
            EXPECT_NEAR(angleDiff(r->azimuth.value, t.azimuth), 0.0, 1e-9);
            EXPECT_NEAR(angleDiff(r->housingToolface.value, trueHousingToolface(t)), 0.0, 1e-9);
            EXPECT_NEAR(angleDiff(r->housingHeading.value, trueHousingHeading(t)), 0.0, 1e-9);
            EXPECT_NEAR(angleDiff(exactAttitude(r->state).housingHeading, trueHousingHeading(t)),
                        0.0, 1e-9);
            EXPECT_NEAR(angleDiff(exactAttitude(r->state).azimuth, t.azimuth), 0.0, 1e-9);
            EXPECT_NEAR(r->earthRateCheck, 0.0, 1e-15);
            EXPECT_NEAR(r->rates.bias, t.bias, 1e-14);
        }
    }
}

TEST(StationSolver, LeastSquaresIsExactAtIrregularAnglesAndSixPositions) {
    std::mt19937_64 rng(32);
    const std::vector<double> inc{
        0.0, degToRad(72.0), degToRad(151.0), degToRad(214.0), degToRad(290.0), degToRad(361.0)};
    const std::vector<double> times{0.0, 37.0, 81.0, 118.0, 166.0, 201.0};
    for (int i = 0; i < 200; ++i) {
        StationTruth t = randomTruth(rng, 2.0, 70.0);
        const auto pos = makeStation(t, inc, times, {}, rng);
        const auto r = solveStation(pos, EarthModel(t.latitude),
                                    settingsFor(t, RateEstimator::LeastSquares, FormulaPolicy::Ml));
        ASSERT_TRUE(r.ok()) << r.error();
        EXPECT_NEAR(angleDiff(r->azimuth.value, t.azimuth), 0.0, 1e-9);
        EXPECT_EQ(r->formula, AzimuthFormula::Ml);
    }
}

TEST(StationSolver, VerticalStationsGiveTheHeadingOnly) {
    std::mt19937_64 rng(33);
    StationTruth t = randomTruth(rng, 0.1, 0.4);
    const auto pos = makeStation(t, idealIncrements(), equalTimes(5, 40.0), {}, rng);
    const auto r = solveStation(pos, EarthModel(t.latitude),
                                settingsFor(t, RateEstimator::LeastSquares, FormulaPolicy::Auto));
    ASSERT_TRUE(r.ok()) << r.error();
    EXPECT_EQ(r->formula, AzimuthFormula::Vertical);
    EXPECT_FALSE(r->azimuthDefined);
    EXPECT_FALSE(r->toolfaceDefined);
    EXPECT_EQ(r->reason.kind, MessageKind::FormulaVertical) << r->reason;
    EXPECT_NEAR(r->reason.value(0), radToDeg(r->inclination.value), 1e-12);
    EXPECT_NEAR(angleDiff(r->housingHeading.value, trueHousingHeading(t)), 0.0, 1e-9);
    EXPECT_GT(r->housingHeading.sigma, 0.0);
    EXPECT_NEAR(r->earthRateCheck, 0.0, 1e-15);
}

TEST(StationSolver, FormulaPoliciesChooseAsSection4Says) {
    // θ = 5°, A = 40°: the paper's rule picks sin (|tan A| = 0.84 < sec θ), while sin's σ is
    // 1.30× tg's on gyro noise (conventions §4), so auto picks tg.
    StationTruth t;
    t.azimuth = degToRad(40.0);
    t.inclination = degToRad(5.0);
    t.toolface = degToRad(20.0);
    t.latitude = degToRad(60.0);
    std::mt19937_64 rng(34);
    StationNoise noise;
    noise.rateSigma = units::degphToRadps(0.05);
    noise.accelSigma = 1e-12;
    auto pos = makeStation(t, idealIncrements(), equalTimes(5, 40.0), noise, rng);
    StationSettings s;
    s.budget = ErrorBudget{};  // gyro noise alone
    s.budget.gyroScaleSigma = s.budget.accelBiasSigma = s.budget.accelScaleSigma = 0.0;
    s.budget.latitudeSigma = s.budget.frameAngleSigma = 0.0;
    s.formula = FormulaPolicy::Auto;
    const auto autoR = solveStation(pos, EarthModel(t.latitude), s);
    ASSERT_TRUE(autoR.ok());
    EXPECT_EQ(autoR->formula, AzimuthFormula::Tg);
    EXPECT_NEAR(autoR->azimuthSin.sigma / autoR->azimuthTg.sigma, 1.30, 0.01);
    EXPECT_EQ(autoR->reason.kind, MessageKind::FormulaAutoTg) << autoR->reason;
    EXPECT_NEAR(autoR->reason.value(0), radToDeg(autoR->azimuthTg.sigma), 1e-12);
    EXPECT_NEAR(autoR->reason.value(1), radToDeg(autoR->azimuthSin.sigma), 1e-12);
    s.formula = FormulaPolicy::Rule;
    const auto ruleR = solveStation(pos, EarthModel(t.latitude), s);
    EXPECT_EQ(ruleR->formula, AzimuthFormula::Sin);
    EXPECT_EQ(ruleR->reason.kind, MessageKind::FormulaRuleSin) << ruleR->reason;
    EXPECT_LT(ruleR->reason.value(0), ruleR->reason.value(1));  // |tan A| < sec θ
    for (auto [policy, formula] : {std::pair{FormulaPolicy::Sin, AzimuthFormula::Sin},
                                   std::pair{FormulaPolicy::Tg, AzimuthFormula::Tg},
                                   std::pair{FormulaPolicy::Ml, AzimuthFormula::Ml}}) {
        s.formula = policy;
        const auto r = solveStation(pos, EarthModel(t.latitude), s);
        EXPECT_EQ(r->formula, formula);
        EXPECT_EQ(r->reason.kind, formula == AzimuthFormula::Sin  ? MessageKind::FormulaForcedSin
                                  : formula == AzimuthFormula::Tg ? MessageKind::FormulaForcedTg
                                                                  : MessageKind::FormulaForcedMl);
    }
    // ML is computed beside whatever is chosen and is never predicted worse than either.
    EXPECT_LE(autoR->azimuthMl.sigma, autoR->azimuthTg.sigma * (1 + 1e-9));
    EXPECT_LE(autoR->azimuthMl.sigma, autoR->azimuthSin.sigma * (1 + 1e-9));

    // At high inclination sin wins both ways.
    t.inclination = degToRad(80.0);
    pos = makeStation(t, idealIncrements(), equalTimes(5, 40.0), noise, rng);
    s.formula = FormulaPolicy::Auto;
    EXPECT_EQ(solveStation(pos, EarthModel(t.latitude), s)->formula, AzimuthFormula::Sin);
    s.formula = FormulaPolicy::Rule;
    EXPECT_EQ(solveStation(pos, EarthModel(t.latitude), s)->formula, AzimuthFormula::Sin);
}

TEST(StationSolver, PolicyNames) {
    EXPECT_EQ(formulaPolicyFromString("auto").value(), FormulaPolicy::Auto);
    EXPECT_EQ(formulaPolicyFromString("rule").value(), FormulaPolicy::Rule);
    EXPECT_EQ(formulaPolicyFromString("ml").value(), FormulaPolicy::Ml);
    EXPECT_FALSE(formulaPolicyFromString("cos").ok());
    EXPECT_EQ(toString(AzimuthFormula::Vertical), "vertical");
}

TEST(StationSolver, ScaleFactorErrorsOfSection4) {
    // An uncorrected gyro scale-factor error k: sin gives δA = k tan A, tg gives
    // δA = −k sin A tan φ tan θ (1000 ppm, φ = 60°, A = 45°: −0.12° at θ = 60°, −0.40° at 80°).
    std::mt19937_64 rng(35);
    for (double inc : {60.0, 80.0}) {
        StationTruth t;
        t.azimuth = degToRad(45.0);
        t.inclination = degToRad(inc);
        t.latitude = degToRad(60.0);
        t.toolface = degToRad(70.0);
        t.gyroScale = 1000e-6;
        const auto pos = makeStation(t, idealIncrements(), equalTimes(5, 40.0), {}, rng);
        const auto r = solveStation(pos, EarthModel(t.latitude), StationSettings{});
        ASSERT_TRUE(r.ok());
        const double k = t.gyroScale;
        const double rH = EarthModel(t.latitude).horizontalRate();
        const double rV = EarthModel(t.latitude).verticalRate();
        const double sA = std::sin(t.azimuth), cA = std::cos(t.azimuth);
        const double sT = std::sin(t.inclination), cT = std::cos(t.inclination);
        // Exact: the formulas see S and C + Ω sin φ sin θ scaled by (1 + k).
        const double tgExact =
            std::atan2((1 + k) * rH * sA, ((1 + k) * rH * cA * cT + k * rV * sT) / cT) - t.azimuth;
        const double sinExact = std::asin((1 + k) * sA) - t.azimuth;
        EXPECT_NEAR(angleDiff(r->azimuthTg.value, t.azimuth), tgExact, 1e-10);
        EXPECT_NEAR(angleDiff(r->azimuthSin.value, t.azimuth), sinExact, 1e-10);
        // … and the first-order forms of §4.
        EXPECT_NEAR(units::radToDeg(tgExact), inc == 60.0 ? -0.12 : -0.40, 0.006);
        EXPECT_NEAR(sinExact, k * std::tan(t.azimuth), 1e-6);
        EXPECT_NEAR(tgExact, -k * sA * std::tan(t.latitude) * std::tan(t.inclination), 1e-4);
    }
}

TEST(StationSolver, PropagatesSolverErrors) {
    StationTruth t;
    t.inclination = degToRad(30.0);
    std::mt19937_64 rng(36);
    const auto pos = makeStation(t, {0.0, 1.6, 3.1}, {0.0, 40.0, 80.0}, {}, rng);
    const auto r = solveStation(pos, EarthModel(0.5), StationSettings{});
    ASSERT_FALSE(r.ok());
    EXPECT_FALSE(r.error().empty());
}

}  // namespace
}  // namespace apsida::test
