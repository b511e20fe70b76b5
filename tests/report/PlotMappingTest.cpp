// The plan's geometry: data to page with north up and east right, and the 95 % ellipses oriented
// by their azimuth clockwise from north. A swapped or mirrored orientation (the angle taken from
// east, or counter-clockwise) turns the east-elongated ellipse upright or puts the 30° one
// north-west; both are caught here. The covariances are made up, the expected numbers follow
// from them by hand.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/base/Units.h"
#include "core/uncertainty/ErrorEllipse.h"
#include "report/PlotMapping.h"

namespace apsida::report {
namespace {

using core::units::kDegree;

/// The plan of the passport: x east, y north, equal scales, y up the page.
PlotMapping planOf(const std::vector<QPointF>& data) {
    return PlotMapping(QRectF(100, 50, 400, 300), data, true, false);
}

struct Extent {
    double width, height;
    QPointF farthest;  ///< page offset of the outline's point farthest from the centre
};

Extent pageExtent(const PlotMapping& m, const QPointF& centreEastNorth,
                  const std::vector<QPointF>& outline) {
    const QPointF c = m.map(centreEastNorth);
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300, best = -1.0;
    QPointF far;
    for (const QPointF& q : m.map(outline)) {
        x0 = std::min(x0, q.x());
        x1 = std::max(x1, q.x());
        y0 = std::min(y0, q.y());
        y1 = std::max(y1, q.y());
        const QPointF d = q - c;
        const double r = std::hypot(d.x(), d.y());
        // Of the two ends of the major axis, the one on the right of the page.
        if (r > best * (1.0 + 1e-9) || (std::abs(r - best) <= 1e-9 * r && d.x() > far.x())) {
            best = r;
            far = d;
        }
    }
    return {x1 - x0, y1 - y0, far};
}

TEST(PlotMapping, PlanHasNorthUpAndEastRight) {
    const PlotMapping m = planOf({{0, 0}, {100, 100}});  // (east, north)
    const QPointF origin = m.map({0, 0});
    EXPECT_LT(m.map({0, 50}).y(), origin.y()) << "more north is higher on the page";
    EXPECT_DOUBLE_EQ(m.map({0, 50}).x(), origin.x());
    EXPECT_GT(m.map({50, 0}).x(), origin.x()) << "more east is further right";
    EXPECT_DOUBLE_EQ(m.map({50, 0}).y(), origin.y());
    // Equal scales: 100 m east and 100 m north are the same length on the page (300 px).
    EXPECT_NEAR(m.map({100, 0}).x() - origin.x(), origin.y() - m.map({0, 100}).y(), 1e-9);
    EXPECT_NEAR(origin.y() - m.map({0, 100}).y(), 300.0, 1e-9);
}

TEST(PlotMapping, SectionHasDepthDown) {
    const PlotMapping m(QRectF(0, 0, 200, 200), std::vector<QPointF>{{0, 0}, {10, 100}}, true,
                        true);
    EXPECT_GT(m.map({0, 100}).y(), m.map({0, 0}).y());
}

TEST(PlotMapping, EllipseElongatedEastIsWideOnThePage) {
    // σ_N = 1 m, σ_E = 4 m: the 95 % ellipse 9.79 × 2.45 m, its major axis at azimuth 90°.
    Eigen::Matrix3d nev = Eigen::Vector3d(1.0, 16.0, 0.25).asDiagonal();
    const core::Ellipse e = core::pointAccuracy(nev, 45 * kDegree, 10 * kDegree).horizontal;
    EXPECT_NEAR(e.orientation, 90 * kDegree, 1e-12);
    const auto outline = planEllipseOutline(200.0, 300.0, e);
    const PlotMapping m = planOf({{0, 0}, {300, 200}, {400, 400}});
    const Extent x = pageExtent(m, {300, 200}, outline);
    EXPECT_NEAR(x.width / x.height, 4.0, 0.01);
    EXPECT_GT(x.farthest.x(), 0.0);
    EXPECT_NEAR(x.farthest.y(), 0.0, 1e-9 * x.width);
    // To scale: 2 × 9.79 m at 300 px / 400 m.
    EXPECT_NEAR(x.width, 2.0 * 4.0 * core::kEllipseScale95 * 300.0 / 400.0, 1e-6);
}

TEST(PlotMapping, EllipseElongatedNorthIsTallOnThePage) {
    Eigen::Matrix3d nev = Eigen::Vector3d(9.0, 1.0, 0.25).asDiagonal();
    const core::Ellipse e = core::pointAccuracy(nev, 0.0, 0.0).horizontal;
    const PlotMapping m = planOf({{-50, -50}, {50, 50}});
    const Extent x = pageExtent(m, {0, 0}, planEllipseOutline(0.0, 0.0, e));
    EXPECT_NEAR(x.height / x.width, 3.0, 0.01);
}

TEST(PlotMapping, EllipseAtAzimuth30PointsNorthNorthEastOnThePage) {
    // Major axis σ 5 m at azimuth 30°, minor σ 1 m: C = R diag(25, 1) Rᵀ with the major axis's
    // unit vector (north, east) = (cos 30°, sin 30°).
    const double a = 30 * kDegree;
    Eigen::Matrix2d r;
    r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
    Eigen::Matrix3d nev = Eigen::Matrix3d::Identity();
    nev.topLeftCorner<2, 2>() = r * Eigen::Vector2d(25.0, 1.0).asDiagonal() * r.transpose();
    const core::Ellipse e = core::pointAccuracy(nev, 0.5, a).horizontal;
    EXPECT_NEAR(e.orientation, a, 1e-12);
    const PlotMapping m = planOf({{-100, -100}, {100, 100}});
    const Extent x = pageExtent(m, {0, 0}, planEllipseOutline(0.0, 0.0, e));
    // On the page: right (east) and up (north, y decreasing), 30° clockwise from straight up.
    EXPECT_GT(x.farthest.x(), 0.0);
    EXPECT_LT(x.farthest.y(), 0.0);
    EXPECT_NEAR(std::atan2(x.farthest.x(), -x.farthest.y()), a, 0.5 * kDegree);
    EXPECT_NEAR(std::hypot(x.farthest.x(), x.farthest.y()),
                5.0 * core::kEllipseScale95 * 300.0 / 200.0, 1e-6);
}

}  // namespace
}  // namespace apsida::report
