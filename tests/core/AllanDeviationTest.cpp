// The Allan deviation of a static record (core/sensor/AllanDeviation.h) on the noise of
// core/simulation/NoiseProcesses.h: white noise alone follows N/√τ; on a record with a known angle
// random walk, bias instability and rate random walk the coefficients read off the curve are within
// 10 % of those injected and of the exact theoretical curve of the sampled process; the dwell
// advisor sits at the minimum.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/sensor/AllanDeviation.h"
#include "core/simulation/NoiseProcesses.h"

namespace apsida::core {
namespace {

constexpr double kPeriod = 0.1;  // 10 Hz

std::vector<std::size_t> clustersOf(const AllanCurve& curve) {
    std::vector<std::size_t> m;
    for (const AllanPoint& p : curve.points)
        m.push_back(p.cluster);
    return m;
}

TEST(AllanDeviation, WhiteNoiseFollowsInverseSqrtTau) {
    StaticNoiseModel model;
    model.samplePeriod = kPeriod;
    model.whiteNoise = 0.3;  // 0.005 °/√h in °/h·√s
    const std::size_t n = 200000;
    const auto y = generateStaticNoise(model, n, 7);
    const auto curve = allanDeviation(y, kPeriod);
    ASSERT_TRUE(curve.ok()) << curve.error();
    ASSERT_GT(curve->points.size(), 40U);
    EXPECT_DOUBLE_EQ(curve->points.front().tau, kPeriod);
    for (const AllanPoint& p : curve->points) {
        if (p.cluster * 1000 > n)
            break;
        EXPECT_NEAR(p.deviation / (model.whiteNoise / std::sqrt(p.tau)), 1.0, 0.04) << p.tau;
    }
    const NoiseCoefficients c = readNoiseCoefficients(*curve);
    EXPECT_NEAR(c.whiteNoise / model.whiteNoise, 1.0, 0.02);
    EXPECT_GT(c.whitePoints, 20U);
    // The −1/2 region starts at τ0 and runs to the minimum (the last trusted point).
    EXPECT_DOUBLE_EQ(c.whiteTauFirst, kPeriod);
    EXPECT_GT(c.whiteTauLast, 100.0);
    EXPECT_LE(c.whiteTauLast, c.tauAtMinimum);
}

StaticNoiseModel characterisedGyro() {
    // A mid-grade gyro in °/h: ARW 0.005 °/√h, B 0.15 °/h (flicker over 0.3…300 s), a rate random
    // walk rising past ~1500 s. Over 40 seeds, B/theory spans 0.93…1.06 and ARW/injected
    // 1.014…1.018 (the flicker adds 0.2…4 % at τ 0.1…1 s).
    StaticNoiseModel model;
    model.samplePeriod = kPeriod;
    model.whiteNoise = 0.005 * 60.0;
    model.biasInstability = 0.15;
    model.flickerMinTime = 0.3;
    model.flickerMaxTime = 300.0;
    model.rateRandomWalk = 0.00445;
    model.bias = 12.0;
    return model;
}

TEST(AllanDeviation, RecoversArwAndBiasInstabilityOfAKnownRecord) {
    const StaticNoiseModel model = characterisedGyro();
    const std::size_t n = 864000;  // 24 h at 10 Hz: ≥ 300 averages at the minimum (~200 s)
    const auto y = generateStaticNoise(model, n, 2026);
    const auto curve = allanDeviation(y, kPeriod);
    ASSERT_TRUE(curve.ok()) << curve.error();
    const auto theory = theoreticalAllanDeviation(model, clustersOf(*curve));
    const auto flicker = theoreticalFlickerDeviation(model, clustersOf(*curve));

    // The generator produces the curve it claims to (where the estimate has ≥ 100 averages).
    for (std::size_t i = 0; i < theory.size(); ++i) {
        if (curve->points[i].cluster * 100 > n)
            break;
        EXPECT_NEAR(curve->points[i].deviation / theory[i], 1.0, 0.10) << curve->points[i].tau;
    }
    // Its flicker floor is 0.664 B.
    EXPECT_NEAR(*std::max_element(flicker.begin(), flicker.end()), kFlickerFloorFactor * 0.15,
                1e-3 * kFlickerFloorFactor * 0.15);  // the peak on this grid vs the generator's

    const NoiseCoefficients c = readNoiseCoefficients(*curve);
    const double arw = c.whiteNoise / 60.0;  // °/√h
    EXPECT_NEAR(arw / 0.005, 1.0, 0.10) << arw;
    EXPECT_FALSE(c.minimumAtEnd);
    // The white region ends well before the flicker floor.
    EXPECT_LT(c.whiteTauLast, 0.2 * c.tauAtMinimum);
    EXPECT_LE(c.whiteTauFirst, c.whiteTauLast);
    // B against what the process really has: the theoretical minimum over the same τ grid / 0.664;
    // and against the flicker coefficient injected.
    const double theoryB = *std::min_element(theory.begin(), theory.end()) / kFlickerFloorFactor;
    EXPECT_NEAR(c.biasInstability / theoryB, 1.0, 0.10) << c.biasInstability << " vs " << theoryB;
    EXPECT_NEAR(c.biasInstability / model.biasInstability, 1.0, 0.10) << c.biasInstability;
    std::printf(
        "[ allan ] ARW %.5f deg/sqrt(h) (injected 0.005), B %.4f deg/h (theory %.4f, "
        "injected %.4f), minimum at %.0f s\n",
        arw, c.biasInstability, theoryB, model.biasInstability, c.tauAtMinimum);

    // The advisor: a dwell whose theoretical σ is within 5 % of the best the process allows.
    const DwellAdvice advice = adviseDwell(*curve, 10.0, 3000.0, 5);
    EXPECT_FALSE(advice.clamped);
    EXPECT_DOUBLE_EQ(advice.dwell, c.tauAtMinimum);
    EXPECT_DOUBLE_EQ(advice.stationTime, 5.0 * advice.dwell);
    EXPECT_NEAR(advice.positionSigma, c.minimumDeviation, 1e-12);
    const auto at = theoreticalAllanDeviation(
        model,
        std::vector<std::size_t>{static_cast<std::size_t>(std::llround(advice.dwell / kPeriod))});
    EXPECT_LT(at.front(), 1.05 * theoryB * kFlickerFloorFactor);
    std::printf("[ allan ] advised dwell %.0f s, position sigma %.4f deg/h\n", advice.dwell,
                advice.positionSigma);

    const DwellAdvice bounded = adviseDwell(*curve, 10.0, 60.0, 5);
    EXPECT_TRUE(bounded.clamped);
    EXPECT_DOUBLE_EQ(bounded.dwell, 60.0);
    EXPECT_GT(bounded.positionSigma, advice.positionSigma);
}

TEST(AllanDeviation, InterpolatesAFewMissingSamplesAndRefusesMany) {
    StaticNoiseModel model;
    model.whiteNoise = 0.3;
    auto y = generateStaticNoise(model, 10000, 3);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t i = 0; i < y.size(); i += 100)
        y[i] = nan;  // 1 %, the first sample among them
    const auto ok = allanDeviation(y, kPeriod);
    ASSERT_TRUE(ok.ok()) << ok.error();
    EXPECT_EQ(ok->interpolated, 100U);
    for (std::size_t i = 0; i < y.size(); i += 40)
        y[i] = nan;  // now 3.5 %
    const auto refused = allanDeviation(y, kPeriod);
    ASSERT_FALSE(refused.ok());
    EXPECT_NE(refused.error().find("missing"), std::string::npos) << refused.error();
}

TEST(AllanDeviation, PeriodFromTimeStampsAndGapsRefused) {
    std::vector<double> t(100), y(100, 1.0);
    for (std::size_t i = 0; i < t.size(); ++i)
        t[i] = 5.0 + 0.02 * static_cast<double>(i);
    const auto ok = allanDeviation(t, y);
    ASSERT_TRUE(ok.ok()) << ok.error();
    EXPECT_NEAR(ok->samplePeriod, 0.02, 1e-12);
    EXPECT_NEAR(ok->points.front().deviation, 0.0, 1e-12);
    for (std::size_t i = 50; i < t.size(); ++i)
        t[i] += 0.5;
    const auto gap = allanDeviation(t, y);
    ASSERT_FALSE(gap.ok());
    EXPECT_EQ(firstNonUniformStep(t, 0.1), 50U);
    EXPECT_FALSE(allanDeviation(std::vector<double>(10, 1.0), 0.1).ok());
}

}  // namespace
}  // namespace apsida::core
