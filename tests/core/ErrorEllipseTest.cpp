#include "core/ErrorEllipse.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/Units.h"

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

TEST(ErrorEllipse, ThreePlanes) {
    // The hole at θ = 90°, A = 90° (horizontal, due east); σ along the hole (east) 3 m, lateral
    // (north) 2 m, vertical 1 m.
    Eigen::Matrix3d nev = Eigen::Vector3d(4.0, 9.0, 1.0).asDiagonal();
    ErrorEllipses e = errorEllipses(nev, degToRad(90.0), degToRad(90.0));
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

    // Vertical hole: the perpendicular ellipse is the horizontal one, seen from the high side
    // taken along A = 0 (north): the same axes.
    nev << 4.0, 1.0, 0.0, 1.0, 2.0, 0.0, 0.0, 0.0, 0.25;
    e = errorEllipses(nev, 0.0, 0.0, kEllipseScale95);
    EXPECT_NEAR(e.perpendicular.semiMajor, e.horizontal.semiMajor, 1e-12);
    EXPECT_NEAR(e.perpendicular.semiMinor, e.horizontal.semiMinor, 1e-12);
    EXPECT_NEAR(e.perpendicular.orientation, e.horizontal.orientation, 1e-12);
    EXPECT_NEAR(e.vertical.semiMinor, 0.5 * kEllipseScale95, 1e-12);
    // The horizontal: λ = 3 ± √2, major at ½ atan2(2, 2) = 22.5° from north.
    EXPECT_NEAR(e.horizontal.semiMajor, kEllipseScale95 * std::sqrt(3.0 + std::sqrt(2.0)), 1e-12);
    EXPECT_NEAR(e.horizontal.orientation, degToRad(22.5), 1e-12);
}

}  // namespace
}  // namespace apsida::test
