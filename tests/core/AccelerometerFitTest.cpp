// The accelerometer fit of conventions §3: the transverse biases stay while gravity turns with the
// frame, so (n_x, n_y) at ψ1 and the biases come out exactly from noiseless readings.

#include <gtest/gtest.h>

#include <random>

#include "SyntheticStation.h"
#include "core/base/Conventions.h"
#include "core/base/Units.h"
#include "core/station/AccelerometerFit.h"

namespace apsida::test {
namespace {

using namespace apsida::core;

TEST(AccelerometerFit, RecoversTiltAndBiasesExactly) {
    std::mt19937_64 rng(21);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int i = 0; i < 300; ++i) {
        StationTruth t;
        t.azimuth = 2 * units::kPi * u(rng);
        t.inclination = units::degToRad(0.2 + 100.0 * u(rng));
        t.toolface = 2 * units::kPi * u(rng);
        t.latitude = units::degToRad(60.0);
        t.accelBias = Eigen::Vector3d(3e-4 * (u(rng) - 0.5), 3e-4 * (u(rng) - 0.5), 0.0);
        const auto p = makeStation(t, idealIncrements(), equalTimes(5, 40), {}, rng);
        const auto fit = fitAccelerometers(p);
        ASSERT_TRUE(fit.ok()) << fit.error();
        const Eigen::Vector3d f = fit->specificForceFirst;
        EXPECT_NEAR(conventions::inclinationFromAccel(f), t.inclination, 1e-12);
        if (t.inclination > units::degToRad(1.0)) {
            EXPECT_NEAR(angleDiff(conventions::frameToolfaceFromAccel(f), t.toolface), 0.0, 1e-10);
        }
        EXPECT_NEAR(fit->transverseBias.x(), t.accelBias.x(), 1e-14);
        EXPECT_NEAR(fit->transverseBias.y(), t.accelBias.y(), 1e-14);
        EXPECT_LT(fit->residualRms, 1e-14);
    }
}

TEST(AccelerometerFit, CovarianceFromTheNoiseOfTheMeans) {
    StationTruth t;
    t.inclination = units::degToRad(30.0);
    std::mt19937_64 rng(22);
    StationNoise noise;
    noise.accelSigma = 1e-4;
    const auto p = makeStation(t, idealIncrements(), equalTimes(5, 40), noise, rng);
    const auto fit = fitAccelerometers(p);
    ASSERT_TRUE(fit.ok());
    // Five positions, (a, c) each seen in both n_x and n_y: var = σ²·(weights of the fit) < σ².
    EXPECT_GT(fit->covariance(0, 0), 0.1e-8);
    EXPECT_LT(fit->covariance(0, 0), 1e-8);
    EXPECT_NEAR(fit->covariance(2, 2), 1e-8 / 5.0, 1e-20);
}

TEST(AccelerometerFit, RefusesTooFewOrUnspreadPositions) {
    StationTruth t;
    t.inclination = units::degToRad(30.0);
    std::mt19937_64 rng(23);
    const auto two = makeStation(t, {0.0, 1.0}, {0.0, 1.0}, {}, rng);
    EXPECT_FALSE(fitAccelerometers(two).ok());
    const auto same = makeStation(t, {0.0, 0.0, 0.0, 0.0}, {0.0, 1.0, 2.0, 3.0}, {}, rng);
    EXPECT_FALSE(fitAccelerometers(same).ok());
}

}  // namespace
}  // namespace apsida::test
