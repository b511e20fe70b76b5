// Earth rate and WGS84 normal gravity. Reference values: WGS84 (NIMA TR8350.2): ω = 7.292115e-5
// rad/s, normal gravity 9.7803253359 m/s² at the equator and 9.8321849378 m/s² at the poles, and
// the free-air gradient of about −3.086e-6 s⁻² near the surface.

#include <gtest/gtest.h>

#include "core/base/EarthModel.h"
#include "core/base/Units.h"

namespace apsida::test {
namespace {

using core::EarthModel;
using core::units::degToRad;

TEST(EarthModel, RateAndComponents) {
    EXPECT_DOUBLE_EQ(EarthModel::earthRate(), 7.292115e-5);
    const EarthModel e(degToRad(60.0));
    EXPECT_NEAR(e.horizontalRate(), 7.292115e-5 * 0.5, 1e-18);
    EXPECT_NEAR(core::units::radpsToDegph(e.verticalRate()), 15.041067 * std::sqrt(3.0) / 2.0,
                1e-5);
}

TEST(EarthModel, NormalGravityAtLatitudeAndHeight) {
    EXPECT_NEAR(EarthModel(0.0).normalGravity(), 9.7803253359, 1e-9);
    EXPECT_NEAR(EarthModel(degToRad(90.0)).normalGravity(), 9.8321849378, 1e-9);
    const double g0 = EarthModel(degToRad(60.0), 0.0).normalGravity();
    const double g1 = EarthModel(degToRad(60.0), 1000.0).normalGravity();
    EXPECT_NEAR((g1 - g0) / 1000.0, -3.086e-6, 0.01e-6);
    EXPECT_NEAR(EarthModel(degToRad(45.0)).gravityRatio(), 9.806199 / 9.80665, 2e-6);
}

}  // namespace
}  // namespace apsida::test
