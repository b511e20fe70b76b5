#include "core/uncertainty/ErrorEllipse.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "core/base/Units.h"

namespace apsida::test {
namespace {

using namespace apsida::core;
using units::degToRad;

TEST(ErrorEllipse, Scales) {
    EXPECT_NEAR(ellipseScale(0.95), 2.4477, 1e-4);
    EXPECT_NEAR(ellipseScale(0.95), kEllipseScale95, 1e-12);
    EXPECT_NEAR(ellipseScale(1.0 - std::exp(-0.5)), 1.0, 1e-12);  // the 1σ ellipse holds 39.3 %
    EXPECT_TRUE(std::isnan(ellipseScale(1.0)));
}

TEST(ErrorEllipse, DiagonalAndRotated) {
    Eigen::Matrix2d c;
    c << 4.0, 0.0, 0.0, 1.0;
    Ellipse e = ellipseOf(c);
    EXPECT_NEAR(e.semiMajor, 2.0, 1e-12);
    EXPECT_NEAR(e.semiMinor, 1.0, 1e-12);
    EXPECT_NEAR(e.orientation, 0.0, 1e-12);
    e = ellipseOf(c, kEllipseScale95);
    EXPECT_NEAR(e.semiMajor, 2.0 * 2.4477468, 1e-6);

    // Major axis along 30° from the first axis: R diag(9, 1) Rᵀ.
    const double a = degToRad(30.0);
    Eigen::Matrix2d r;
    r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
    const Eigen::Matrix2d d = r * Eigen::Vector2d(9.0, 1.0).asDiagonal() * r.transpose();
    e = ellipseOf(d);
    EXPECT_NEAR(e.semiMajor, 3.0, 1e-12);
    EXPECT_NEAR(e.semiMinor, 1.0, 1e-12);
    EXPECT_NEAR(e.orientation, a, 1e-12);
    // At 150° the orientation stays in [0, π).
    r << std::cos(5 * a), -std::sin(5 * a), std::sin(5 * a), std::cos(5 * a);
    e = ellipseOf(r * Eigen::Vector2d(9.0, 1.0).asDiagonal() * r.transpose());
    EXPECT_NEAR(e.orientation, 5 * a, 1e-12);
    // A circle.
    e = ellipseOf(Eigen::Matrix2d::Identity() * 2.0);
    EXPECT_NEAR(e.semiMajor, std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(e.semiMinor, std::sqrt(2.0), 1e-12);
    EXPECT_EQ(e.orientation, 0.0);
}

/// The three planes as the views take them (views/UncertaintyGeometry: planeCovariance of the
/// plan block, of the hole's vertical plane and of the plane normal to it) at inclination θ and
/// azimuth A, k-scaled.
struct Planes {
    Ellipse horizontal, vertical, perpendicular;
};
Planes planesOf(const Eigen::Matrix3d& nev, double inc, double az, double k) {
    const Eigen::Vector3d along(std::cos(az), std::sin(az), 0.0);
    const Eigen::Vector3d down(0.0, 0.0, 1.0);
    return {ellipseOf(nev.topLeftCorner<2, 2>(), k),
            ellipseOf(planeCovariance(nev, along, down), k),
            ellipseOf(planeCovariance(nev, highSideNev(inc, az), rightSideNev(az)), k)};
}

TEST(ErrorEllipse, ThreePlanes) {
    // The hole at θ = 90°, A = 90° (horizontal, due east); σ along the hole (east) 3 m, lateral
    // (north) 2 m, vertical 1 m.
    Eigen::Matrix3d nev = Eigen::Vector3d(4.0, 9.0, 1.0).asDiagonal();
    Planes e = planesOf(nev, degToRad(90.0), degToRad(90.0), kEllipseScale1Sigma);
    EXPECT_NEAR(e.horizontal.semiMajor, 3.0, 1e-12);
    EXPECT_NEAR(e.horizontal.semiMinor, 2.0, 1e-12);
    EXPECT_NEAR(e.horizontal.orientation, degToRad(90.0), 1e-12);  // major axis east
    // Vertical plane: along (east) 3, down 1: major along the hole's horizontal.
    EXPECT_NEAR(e.vertical.semiMajor, 3.0, 1e-12);
    EXPECT_NEAR(e.vertical.semiMinor, 1.0, 1e-12);
    EXPECT_NEAR(e.vertical.orientation, 0.0, 1e-12);
    // Perpendicular: high side is up (σ 1), right is south (σ 2): major toward the right.
    EXPECT_NEAR(e.perpendicular.semiMajor, 2.0, 1e-12);
    EXPECT_NEAR(e.perpendicular.semiMinor, 1.0, 1e-12);
    EXPECT_NEAR(e.perpendicular.orientation, degToRad(90.0), 1e-12);
    // The statement of the CLI, the exports and the passport: the plan ellipse and the
    // perpendicular half-widths at 95 %, σ_TVD.
    const PointAccuracy a = pointAccuracy(nev, degToRad(90.0), degToRad(90.0));
    EXPECT_NEAR(a.horizontal.semiMajor, 3.0 * kEllipseScale95, 1e-12);
    EXPECT_NEAR(a.horizontal.semiMinor, 2.0 * kEllipseScale95, 1e-12);
    EXPECT_NEAR(a.horizontal.orientation, degToRad(90.0), 1e-12);
    EXPECT_TRUE(a.orientationDefined);
    EXPECT_NEAR(a.highSide, 1.0 * kEllipseScale95, 1e-12);  // up
    EXPECT_NEAR(a.lateral, 2.0 * kEllipseScale95, 1e-12);   // south
    EXPECT_NEAR(a.sigmaVertical, 1.0, 1e-12);
    EXPECT_NEAR(a.vertical95, kNormalScale95, 1e-12);

    // Vertical hole: the perpendicular ellipse is the horizontal one, seen from the high side
    // taken along A = 0 (north): the same axes.
    nev << 4.0, 1.0, 0.0, 1.0, 2.0, 0.0, 0.0, 0.0, 0.25;
    e = planesOf(nev, 0.0, 0.0, kEllipseScale95);
    EXPECT_NEAR(e.perpendicular.semiMajor, e.horizontal.semiMajor, 1e-12);
    EXPECT_NEAR(e.perpendicular.semiMinor, e.horizontal.semiMinor, 1e-12);
    EXPECT_NEAR(e.perpendicular.orientation, e.horizontal.orientation, 1e-12);
    EXPECT_NEAR(e.vertical.semiMinor, 0.5 * kEllipseScale95, 1e-12);
    // The horizontal: λ = 3 ± √2, major at ½ atan2(2, 2) = 22.5° from north.
    EXPECT_NEAR(e.horizontal.semiMajor, kEllipseScale95 * std::sqrt(3.0 + std::sqrt(2.0)), 1e-12);
    EXPECT_NEAR(e.horizontal.orientation, degToRad(22.5), 1e-12);
    const PointAccuracy v = pointAccuracy(nev, 0.0, 0.0);
    EXPECT_NEAR(v.horizontal.semiMajor, e.horizontal.semiMajor, 1e-12);
    EXPECT_NEAR(v.horizontal.orientation, e.horizontal.orientation, 1e-12);
    EXPECT_NEAR(v.highSide, 2.0 * kEllipseScale95, 1e-12);            // along north: σ_N = 2
    EXPECT_NEAR(v.lateral, std::sqrt(2.0) * kEllipseScale95, 1e-12);  // along east
    // A circle has no major axis.
    EXPECT_FALSE(pointAccuracy(Eigen::Matrix3d::Identity(), 0.3, 1.0).orientationDefined);
    EXPECT_FALSE(pointAccuracy(Eigen::Matrix3d::Zero(), 0.3, 1.0).orientationDefined);
}

// The outline drawn by the views: every point on the k-ellipse (xᵀC⁻¹x = k²), its reach along
// the major axis the semi-major of ellipseOf, and neighbouring covariances give neighbouring
// points (the symmetric root): the uncertainty tube joins rings point by point.
TEST(ErrorEllipse, OutlineLiesOnTheEllipseAndFollowsTheCovariance) {
    Eigen::Matrix2d c;
    c << 4.0, 1.5, 1.5, 1.0;
    const auto outline = ellipseOutline(c, kEllipseScale95, 360);
    ASSERT_EQ(outline.size(), 360U);
    const Ellipse e = ellipseOf(c, kEllipseScale95);
    const Eigen::Vector2d major(std::cos(e.orientation), std::sin(e.orientation));
    double reach = 0.0;
    for (const Eigen::Vector2d& x : outline) {
        EXPECT_NEAR(x.dot(c.inverse() * x), kEllipseScale95 * kEllipseScale95, 1e-9);
        reach = std::max(reach, std::abs(x.dot(major)));
    }
    EXPECT_NEAR(reach, e.semiMajor, 1e-3 * e.semiMajor);

    Eigen::Matrix2d nearby = c;
    nearby(0, 0) += 0.01;
    const auto next = ellipseOutline(nearby, kEllipseScale95, 360);
    for (std::size_t j = 0; j < outline.size(); ++j)
        EXPECT_LT((next[j] - outline[j]).norm(), 0.02);

    for (const Eigen::Vector2d& x : ellipseOutline(Eigen::Matrix2d::Zero(), 1.0, 8))
        EXPECT_EQ(x.norm(), 0.0);
}

TEST(ErrorEllipse, HighSideAndRightAreNormalToTheHole) {
    for (double inc : {0.0, 0.3, 1.2, 1.5707963}) {
        for (double az : {0.0, 1.0, 4.0}) {
            const Eigen::Vector3d t(std::sin(inc) * std::cos(az), std::sin(inc) * std::sin(az),
                                    std::cos(inc));
            const Eigen::Vector3d h = highSideNev(inc, az), r = rightSideNev(az);
            EXPECT_NEAR(t.dot(h), 0.0, 1e-12);
            EXPECT_NEAR(t.dot(r), 0.0, 1e-12);
            EXPECT_NEAR(h.dot(r), 0.0, 1e-12);
            // Right-handed (hole, high side, right) as seen looking down-hole: t × h = r.
            EXPECT_LT((t.cross(h) - r).norm(), 1e-12) << inc << " " << az;
        }
    }
}

// The display enlargement the views (4 % of the well's extent) and the passport (8 % of its plan)
// state in their legends: a round 1, 2, 5 × 10ⁿ, never below 1.
TEST(ErrorEllipse, DisplayScaleIsARoundFactorWithinTheShare) {
    EXPECT_EQ(ellipseDisplayScale(15.45, 2900.0, 0.04), 5.0);    // 116 m / 15.45 = 7.5
    EXPECT_EQ(ellipseDisplayScale(0.5, 2900.0, 0.04), 200.0);    // 464
    EXPECT_EQ(ellipseDisplayScale(200.0, 2900.0, 0.04), 1.0);    // already large: true size
    EXPECT_EQ(ellipseDisplayScale(10.0, 2000.0, 0.08), 10.0);    // 16
    EXPECT_EQ(ellipseDisplayScale(0.05, 2000.0, 0.08), 2000.0);  // 3200
    EXPECT_EQ(ellipseDisplayScale(1.6, 2000.0, 0.08), 100.0);    // exactly 100
    EXPECT_EQ(ellipseDisplayScale(0.0, 2900.0, 0.04), 1.0);
    EXPECT_EQ(ellipseDisplayScale(10.0, 0.0, 0.04), 1.0);
}

}  // namespace
}  // namespace apsida::test
