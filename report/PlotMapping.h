#pragma once
// The passport's plots from data to page: a plot's bounds fitted into its frame, and the 95 %
// ellipses on the plan. Pure geometry (no painter, no display), so the orientation is testable.

#include <QPointF>
#include <QRectF>
#include <span>
#include <vector>

#include "core/uncertainty/ErrorEllipse.h"

namespace apsida::report {

/// Data (x, y) to page points: the data's bounds fitted into a rectangle from its top-left, with
/// equal scales when asked; y grows up the page (the plan: x east, y north) or down it (the
/// section: TVD).
class PlotMapping {
  public:
    PlotMapping(const QRectF& rect, std::span<const QPointF> data, bool equalScales, bool yDown);

    [[nodiscard]] QPointF map(const QPointF& data) const;
    [[nodiscard]] std::vector<QPointF> map(std::span<const QPointF> data) const;

    /// The data's bounds (for the axis labels).
    [[nodiscard]] double xMin() const { return x0_; }
    [[nodiscard]] double xMax() const { return x1_; }
    [[nodiscard]] double yMin() const { return y0_; }
    [[nodiscard]] double yMax() const { return y1_; }
    [[nodiscard]] bool yDown() const { return yDown_; }
    /// The largest values the rectangle shows (beyond the data's on the axis equal scales
    /// stretch).
    [[nodiscard]] double xVisibleMax() const { return x0_ + rect_.width() / sx_; }
    [[nodiscard]] double yVisibleMax() const { return y0_ + rect_.height() / sy_; }

  private:
    QRectF rect_;
    double x0_ = 0.0, x1_ = 0.0, y0_ = 0.0, y1_ = 0.0;
    double sx_ = 1.0, sy_ = 1.0;
    bool yDown_ = false;
};

/// The outline of a horizontal ellipse in plan coordinates (x east, y north [m]) around the point
/// (north, east): the major axis at e.orientation, the azimuth clockwise from north; its size
/// times `magnification`. `segments` points, the first at the end of the major axis.
std::vector<QPointF> planEllipseOutline(double north, double east, const core::Ellipse& e,
                                        double magnification = 1.0, int segments = 72);

/// The plan keeps its largest ellipse within this share of the plot's extent
/// (core::ellipseDisplayScale; the factor is stated in the plot's caption).
inline constexpr double kPlanEllipseShare = 0.08;

}  // namespace apsida::report
