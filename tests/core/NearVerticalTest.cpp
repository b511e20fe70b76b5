// Near-vertical stations (conventions §5): the exact attitude recovers the housing-mark heading
// exactly at any inclination away from 90°, and the paper's small-tilt form (eq. 13) within 0.1°
// below 3° of inclination.

#include <gtest/gtest.h>

#include <random>

#include "SyntheticStation.h"
#include "core/base/Units.h"
#include "core/station/NearVertical.h"
#include "core/station/StationSolver.h"

namespace apsida::test {
namespace {

using namespace apsida::core;
using units::degToRad;

StationTruth randomNearVertical(std::mt19937_64& rng, double maxInc) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    StationTruth t;
    t.azimuth = 2 * units::kPi * u(rng);
    t.inclination = degToRad(maxInc * u(rng));
    t.toolface = 2 * units::kPi * u(rng);
    t.frameAngle = 2 * units::kPi * u(rng);
    t.latitude = degToRad(40.0 + 35.0 * u(rng));
    t.bias = units::degphToRadps(0.5 * (u(rng) - 0.5));
    t.trend = units::degphToRadps(0.2 * (u(rng) - 0.5)) / 3600.0;
    return t;
}

const StateVector& solvedState(const std::vector<PositionMean>& p, const StationTruth& t,
                               StationResult& keep) {
    StationSettings s;
    s.verticalInclination = degToRad(5.0);  // every station here is treated as vertical
    auto r = solveStation(p, EarthModel(t.latitude), s);
    EXPECT_TRUE(r.ok());
    keep = r.value();
    return keep.state;
}

TEST(NearVertical, ExactFormRecoversTheHeadingExactly) {
    std::mt19937_64 rng(51);
    for (int i = 0; i < 500; ++i) {
        const StationTruth t = randomNearVertical(rng, i % 2 ? 3.0 : 80.0);
        const auto p = makeStation(t, idealIncrements(), equalTimes(5, 40.0), {}, rng);
        StationResult keep;
        const StateVector& x = solvedState(p, t, keep);
        const ExactAttitude e = exactAttitude(x);
        EXPECT_NEAR(angleDiff(e.housingHeading, trueHousingHeading(t)), 0.0, 1e-9);
        EXPECT_NEAR(e.inclination, t.inclination, 1e-12);
        if (t.inclination > degToRad(1.0)) {
            EXPECT_NEAR(angleDiff(e.azimuth, t.azimuth), 0.0, 1e-9);
        }
        if (t.inclination < degToRad(5.0)) {
            EXPECT_NEAR(angleDiff(keep.housingHeading.value, trueHousingHeading(t)), 0.0, 1e-9);
        }
    }
}

TEST(NearVertical, PaperFormWithinATenthOfADegreeBelow3Degrees) {
    std::mt19937_64 rng(52);
    double worst = 0.0;
    for (int i = 0; i < 500; ++i) {
        const StationTruth t = randomNearVertical(rng, 3.0);
        const auto p = makeStation(t, idealIncrements(), equalTimes(5, 40.0), {}, rng);
        StationResult keep;
        const StateVector& x = solvedState(p, t, keep);
        const double err = std::abs(angleDiff(housingHeadingPaper(x), trueHousingHeading(t)));
        worst = std::max(worst, err);
        EXPECT_NEAR(keep.housingHeadingPaper.value, housingHeadingPaper(x), 1e-15);
        // Its σ per Earth-rate component is σ_ω / (Ω cos φ) (paper eq. 15): close to the exact
        // form's near vertical.
        EXPECT_NEAR(keep.housingHeadingPaper.sigma / keep.housingHeading.sigma, 1.0, 0.05);
    }
    EXPECT_LT(units::radToDeg(worst), 0.1);
    // It is a small-tilt form: at 3° it is not exact (so this test can tell the two apart).
    EXPECT_GT(units::radToDeg(worst), 0.005);
}

TEST(NearVertical, PaperAngleIsPsiMinusAzimuthAtZeroTilt) {
    StationTruth t;
    t.azimuth = degToRad(123.0);
    t.toolface = degToRad(33.0);
    t.frameAngle = degToRad(10.0);
    t.latitude = degToRad(61.0);
    t.inclination = 0.0;
    std::mt19937_64 rng(53);
    const auto p = makeStation(t, idealIncrements(), equalTimes(5, 40.0), {}, rng);
    StationResult keep;
    const StateVector& x = solvedState(p, t, keep);
    // At θ = 0 only A − ψ is defined: Φ0 = ψ1 − A.
    EXPECT_NEAR(angleDiff(paperWhipstockAngle(x), t.toolface - t.azimuth), 0.0, 1e-9);
}

}  // namespace
}  // namespace apsida::test
