// The ellipses as the views draw them (views/UncertaintyGeometry, no display needed): plan outlines
// with north up and east across (a covariance elongated east reaches k·σ_E east), section
// outlines in the section plane, rings normal to the hole and the points chosen. Numbers: diagonal
// covariances read by hand.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "core/base/Units.h"
#include "core/uncertainty/ErrorEllipse.h"
#include "views/UncertaintyGeometry.h"

namespace apsida::views {
namespace {

using core::units::degToRad;

core::TrajectoryPoint pointAt(double north, double east, double tvd, double incDeg, double azDeg) {
    core::TrajectoryPoint p;
    p.station = {1000.0, degToRad(incDeg), degToRad(azDeg)};
    p.north = north;
    p.east = east;
    p.verticalDepth = tvd;
    return p;
}

// σ_N 1 m, σ_E 3 m, σ_V 0.5 m, uncorrelated.
const Eigen::Matrix3d kCovariance = Eigen::Vector3d(1.0, 9.0, 0.25).asDiagonal();

TEST(UncertaintyGeometry, PlanOutlineIsNorthUpEastAcross) {
    const auto p = pointAt(100.0, 50.0, 900.0, 30.0, 0.0);
    const auto outline = planOutline(p, kCovariance, core::kEllipseScale95, 360);
    double eastMin = 1e9, eastMax = -1e9, northMin = 1e9, northMax = -1e9;
    for (const auto& q : outline) {
        eastMin = std::min(eastMin, q[0]);
        eastMax = std::max(eastMax, q[0]);
        northMin = std::min(northMin, q[1]);
        northMax = std::max(northMax, q[1]);
    }
    const double k = core::kEllipseScale95;
    EXPECT_NEAR(eastMax - 50.0, 3.0 * k, 1e-3);
    EXPECT_NEAR(50.0 - eastMin, 3.0 * k, 1e-3);
    EXPECT_NEAR(northMax - 100.0, 1.0 * k, 1e-3);
    EXPECT_NEAR(100.0 - northMin, 1.0 * k, 1e-3);
}

TEST(UncertaintyGeometry, SectionOutlineInTheSectionPlane) {
    const auto p = pointAt(100.0, 50.0, 900.0, 30.0, 90.0);
    // Along east: the horizontal semi-axis is σ_E; depth plotted as −TVD, semi-axis σ_V.
    const auto outline = sectionOutline(p, kCovariance, degToRad(90.0), 1.0, 360);
    double xMax = -1e9, yMin = 1e9, yMax = -1e9;
    for (const auto& q : outline) {
        xMax = std::max(xMax, q[0]);
        yMin = std::min(yMin, q[1]);
        yMax = std::max(yMax, q[1]);
    }
    EXPECT_NEAR(xMax - 50.0, 3.0, 1e-3);
    EXPECT_NEAR(yMax + 900.0, 0.5, 1e-3);
    EXPECT_NEAR(-900.0 - yMin, 0.5, 1e-3);
}

TEST(UncertaintyGeometry, RingIsNormalToTheHole) {
    const auto p = pointAt(10.0, 20.0, 500.0, 60.0, 45.0);
    Eigen::Matrix3d c;
    c << 2.0, 0.3, 0.1, 0.3, 1.0, -0.2, 0.1, -0.2, 0.5;
    // The hole's direction in world axes (east, north, up).
    const double inc = degToRad(60.0), az = degToRad(45.0);
    const Eigen::Vector3d t(std::sin(inc) * std::sin(az), std::sin(inc) * std::cos(az),
                            -std::cos(inc));
    const auto ring = perpendicularRing(p, c, core::kEllipseScale95, 64);
    ASSERT_EQ(ring.size(), 64U);
    for (const auto& q : ring) {
        const Eigen::Vector3d d(q[0] - 20.0, q[1] - 10.0, q[2] + 500.0);
        EXPECT_NEAR(d.dot(t), 0.0, 1e-9);
        EXPECT_GT(d.norm(), 0.1);
    }
}

// Correlated covariances, so that a swapped or mirrored axis fails: in plan the far end of a
// north-east major axis (azimuth 30°) lies up and right; in a section a positive along/down term
// puts the far end deeper as it goes along; a ring with a large high-side variance reaches up, one
// with a large lateral variance reaches to the right looking down-hole.
TEST(UncertaintyGeometry, CorrelatedCovariancesPointTheRightWay) {
    const double k = core::kEllipseScale95;
    const double a = degToRad(30.0);
    const Eigen::Vector3d major(std::cos(a), std::sin(a), 0.0);  // NEV
    const Eigen::Matrix3d plan =
        9.0 * major * major.transpose() + 0.01 * Eigen::Matrix3d::Identity();
    const auto p = pointAt(100.0, 50.0, 900.0, 30.0, 0.0);
    const auto outline = planOutline(p, plan, k, 720);
    const auto far = *std::max_element(outline.begin(), outline.end(), [](auto& x, auto& y) {
        return std::hypot(x[0] - 50.0, x[1] - 100.0) < std::hypot(y[0] - 50.0, y[1] - 100.0);
    });
    const double azimuth = std::atan2(far[0] - 50.0, far[1] - 100.0);  // east over north
    EXPECT_NEAR(std::remainder(azimuth - a, core::units::kPi), 0.0, degToRad(0.5));

    const Eigen::Vector3d alongDown(std::cos(0.0), 0.0, 1.0);  // north and down together
    const Eigen::Matrix3d tilted =
        4.0 * alongDown * alongDown.transpose() + 0.01 * Eigen::Matrix3d::Identity();
    const auto section = sectionOutline(p, tilted, 0.0, 1.0, 720);
    const auto deep = *std::max_element(section.begin(), section.end(), [](auto& x, auto& y) {
        return x[0] < y[0];  // farthest along the section
    });
    EXPECT_LT(deep[1], -900.0);  // deeper than the point (−TVD below −900)

    const double inc = degToRad(60.0), az = degToRad(45.0);
    const auto q = pointAt(0.0, 0.0, 500.0, 60.0, 45.0);
    const Eigen::Vector3d high = core::highSideNev(inc, az), right = core::rightSideNev(az);
    const Eigen::Matrix3d upward = 4.0 * high * high.transpose() + 1e-4 * right * right.transpose();
    double top = -1e9;
    for (const auto& x : perpendicularRing(q, upward, k, 720))
        top = std::max(top, x[2] + 500.0);
    EXPECT_NEAR(top, k * 2.0 * std::sin(inc), 1e-3);  // the high side points up by sin θ
    const Eigen::Matrix3d sideways =
        4.0 * right * right.transpose() + 1e-4 * high * high.transpose();
    // Right of the hole looking down-hole at azimuth 45°: world (east, north) ∝ (cos A, −sin A).
    double reach = -1e9;
    for (const auto& x : perpendicularRing(q, sideways, k, 720))
        reach = std::max(reach, x[0] * std::cos(az) - x[1] * std::sin(az));
    EXPECT_NEAR(reach, k * 2.0, 1e-3);
}

TEST(UncertaintyGeometry, EveryStationAndThinnedContinuousPoints) {
    std::vector<core::SurveyPoint> survey(3);
    for (int i = 0; i < 100; ++i) {
        core::SurveyPoint s;
        s.source = core::SurveySource::Continuous;
        survey.push_back(s);
    }
    survey.emplace_back();  // a closing station
    const auto chosen = ellipsePoints(survey, 20);
    EXPECT_EQ(chosen.front(), 0U);
    EXPECT_EQ(chosen.back(), survey.size() - 1);
    EXPECT_TRUE(std::is_sorted(chosen.begin(), chosen.end()));
    EXPECT_EQ(std::count_if(chosen.begin(), chosen.end(), [](std::size_t i) { return i < 3; }), 3);
    const auto continuous = std::count_if(chosen.begin(), chosen.end(), [&](std::size_t i) {
        return survey[i].source == core::SurveySource::Continuous;
    });
    EXPECT_LE(continuous, 20);
    EXPECT_GE(continuous, 15);
}

}  // namespace
}  // namespace apsida::views
