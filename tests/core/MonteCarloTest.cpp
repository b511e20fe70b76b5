// Monte Carlo of the station error budget (conventions §4): with noise in the gyro and
// accelerometer means, a z-accelerometer bias, a gyro scale-factor error, a latitude error and
// frame-angle readings drawn from the budget's own σ, and ψ1 and F1 random in every draw, the
// predicted σ of each formula (sin, tg, ML), of the housing toolface and of the heading is within
// 10 % of the observed spread; and `auto` is never worse than the paper's rule on average.
//
// APSIDA_MC_DRAWS sets the number of draws (default 2000; the `accuracy` label runs 20000).

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <random>

#include "SyntheticStation.h"
#include "core/base/Units.h"
#include "core/station/StationSolver.h"

namespace apsida::test {
namespace {

using namespace apsida::core;
using units::degToRad;

int draws() {
    const char* env = std::getenv("APSIDA_MC_DRAWS");
    const int n = env ? std::atoi(env) : 0;
    return n >= 100 ? n : 2000;
}

ErrorBudget mcBudget() {
    ErrorBudget b;
    b.gyroScaleSigma = 300e-6;
    b.accelBiasSigma = 2e-4;
    b.accelScaleSigma = 0.0;  // a common scale factor leaves θ and ψ unchanged
    b.latitudeSigma = degToRad(0.05);
    b.frameAngleSigma = degToRad(0.05);
    b.frameAngleCorrelation = 0.0;  // drawStation draws each reading's error independently
    return b;
}

struct Spread {
    double sumSqError = 0.0, sumSqPredicted = 0.0;
    int n = 0;
    void add(double error, double sigma) {
        sumSqError += error * error;
        sumSqPredicted += sigma * sigma;
        ++n;
    }
    [[nodiscard]] double ratio() const { return std::sqrt(sumSqPredicted / sumSqError); }
    [[nodiscard]] double observedDeg() const { return units::radToDeg(std::sqrt(sumSqError / n)); }
};

/// One noisy draw of a station with (A, θ) fixed and everything else random.
std::vector<PositionMean> drawStation(StationTruth& t, const ErrorBudget& b, double rateSigma,
                                      double accelSigma, std::mt19937_64& rng,
                                      double& solverLatitude) {
    std::normal_distribution<double> g(0.0, 1.0);
    std::uniform_real_distribution<double> u(0.0, 2.0 * units::kPi);
    t.toolface = u(rng);
    t.frameAngle = u(rng);
    t.bias = units::degphToRadps(0.3) * g(rng);
    t.trend = units::degphToRadps(0.1) / 3600.0 * g(rng);
    t.gyroScale = b.gyroScaleSigma * g(rng);
    t.accelBias = Eigen::Vector3d(3e-4 * g(rng), 3e-4 * g(rng), b.accelBiasSigma * g(rng));
    solverLatitude = t.latitude + b.latitudeSigma * g(rng);
    StationNoise noise{rateSigma, accelSigma, b.frameAngleSigma};
    return makeStation(t, idealIncrements(), equalTimes(5, 45.0), noise, rng);
}

struct Case {
    double azimuthDeg, inclinationDeg;
};

class StationMonteCarlo : public ::testing::TestWithParam<Case> {};

TEST_P(StationMonteCarlo, PredictedSigmaMatchesObservedSpread) {
    const Case c = GetParam();
    const ErrorBudget budget = mcBudget();
    StationSettings settings;
    settings.budget = budget;
    StationTruth t;
    t.azimuth = degToRad(c.azimuthDeg);
    t.inclination = degToRad(c.inclinationDeg);
    t.latitude = degToRad(60.0);
    std::mt19937_64 rng(1000 + static_cast<unsigned>(c.azimuthDeg * 7 + c.inclinationDeg));
    Spread sinS, tgS, mlS, tfS, hS;
    const int n = draws();
    for (int i = 0; i < n; ++i) {
        double lat = 0.0;
        const auto pos = drawStation(t, budget, units::degphToRadps(0.03), 2e-5, rng, lat);
        const auto r = solveStation(pos, EarthModel(lat), settings);
        ASSERT_TRUE(r.ok()) << r.error();
        sinS.add(angleDiff(r->azimuthSin.value, t.azimuth), r->azimuthSin.sigma);
        tgS.add(angleDiff(r->azimuthTg.value, t.azimuth), r->azimuthTg.sigma);
        mlS.add(angleDiff(r->azimuthMl.value, t.azimuth), r->azimuthMl.sigma);
        tfS.add(angleDiff(r->housingToolface.value, trueHousingToolface(t)),
                r->housingToolface.sigma);
        hS.add(angleDiff(r->housingHeading.value, trueHousingHeading(t)), r->housingHeading.sigma);
    }
    std::printf(
        "A %.0f inc %.0f, %d draws: observed sin %.4f tg %.4f ml %.4f tf %.4f heading %.4f"
        " deg; predicted/observed %.3f %.3f %.3f %.3f %.3f\n",
        c.azimuthDeg, c.inclinationDeg, n, sinS.observedDeg(), tgS.observedDeg(), mlS.observedDeg(),
        tfS.observedDeg(), hS.observedDeg(), sinS.ratio(), tgS.ratio(), mlS.ratio(), tfS.ratio(),
        hS.ratio());
    EXPECT_NEAR(sinS.ratio(), 1.0, 0.10);
    EXPECT_NEAR(tgS.ratio(), 1.0, 0.10);
    EXPECT_NEAR(mlS.ratio(), 1.0, 0.10);
    EXPECT_NEAR(tfS.ratio(), 1.0, 0.10);
    EXPECT_NEAR(hS.ratio(), 1.0, 0.10);
}

INSTANTIATE_TEST_SUITE_P(Stations, StationMonteCarlo,
                         ::testing::Values(Case{40.0, 30.0}, Case{200.0, 60.0}, Case{110.0, 8.0},
                                           Case{320.0, 80.0}, Case{15.0, 3.0}));

TEST(StationMonteCarlo, VerticalHeadingSigmaMatchesObservedSpread) {
    const ErrorBudget budget = mcBudget();
    StationSettings settings;
    settings.budget = budget;
    StationTruth t;
    t.azimuth = degToRad(70.0);
    t.inclination = degToRad(0.3);
    t.latitude = degToRad(60.0);
    std::mt19937_64 rng(77);
    Spread h;
    for (int i = 0, n = draws(); i < n; ++i) {
        double lat = 0.0;
        const auto pos = drawStation(t, budget, units::degphToRadps(0.03), 2e-5, rng, lat);
        const auto r = solveStation(pos, EarthModel(lat), settings);
        ASSERT_TRUE(r.ok());
        ASSERT_EQ(r->formula, AzimuthFormula::Vertical);
        h.add(angleDiff(r->housingHeading.value, trueHousingHeading(t)), r->housingHeading.sigma);
    }
    EXPECT_NEAR(h.ratio(), 1.0, 0.10);
}

TEST(StationMonteCarlo, AutoIsNeverWorseThanTheRuleOnAverage) {
    const ErrorBudget budget = mcBudget();
    std::mt19937_64 rng(78);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    double sumAuto = 0.0, sumRule = 0.0;
    int differ = 0;
    for (int i = 0, n = draws(); i < n; ++i) {
        StationTruth t;
        t.azimuth = 2 * units::kPi * u(rng);
        t.inclination = degToRad(1.0 + 84.0 * u(rng));
        t.latitude = degToRad(45.0 + 25.0 * u(rng));
        double lat = 0.0;
        const auto pos = drawStation(t, budget, units::degphToRadps(0.03), 2e-5, rng, lat);
        StationSettings s;
        s.budget = budget;
        s.formula = FormulaPolicy::Auto;
        const auto a = solveStation(pos, EarthModel(lat), s);
        s.formula = FormulaPolicy::Rule;
        const auto r = solveStation(pos, EarthModel(lat), s);
        ASSERT_TRUE(a.ok() && r.ok());
        const double ea = angleDiff(a->azimuth.value, t.azimuth);
        const double er = angleDiff(r->azimuth.value, t.azimuth);
        sumAuto += ea * ea;
        sumRule += er * er;
        differ += a->formula != r->formula;
    }
    std::printf("auto rms %.4f deg, rule rms %.4f deg, formulas differ at %d stations\n",
                units::radToDeg(std::sqrt(sumAuto / draws())),
                units::radToDeg(std::sqrt(sumRule / draws())), differ);
    EXPECT_GT(differ, 0);
    EXPECT_LE(sumAuto, sumRule);
}

}  // namespace
}  // namespace apsida::test
