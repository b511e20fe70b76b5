#include "PlotMapping.h"

#include <algorithm>
#include <cmath>

#include "core/base/Units.h"

namespace apsida::report {

PlotMapping::PlotMapping(const QRectF& rect, std::span<const QPointF> data, bool equalScales,
                         bool yDown)
    : rect_(rect), yDown_(yDown) {
    if (data.empty())
        return;
    x0_ = x1_ = data[0].x();
    y0_ = y1_ = data[0].y();
    for (const QPointF& q : data) {
        x0_ = std::min(x0_, q.x());
        x1_ = std::max(x1_, q.x());
        y0_ = std::min(y0_, q.y());
        y1_ = std::max(y1_, q.y());
    }
    sx_ = rect.width() / std::max(1e-9, x1_ - x0_);
    sy_ = rect.height() / std::max(1e-9, y1_ - y0_);
    if (equalScales)
        sx_ = sy_ = std::min(sx_, sy_);
}

QPointF PlotMapping::map(const QPointF& q) const {
    const double y =
        yDown_ ? rect_.top() + (q.y() - y0_) * sy_ : rect_.bottom() - (q.y() - y0_) * sy_;
    return {rect_.left() + (q.x() - x0_) * sx_, y};
}

std::vector<QPointF> PlotMapping::map(std::span<const QPointF> data) const {
    std::vector<QPointF> out;
    out.reserve(data.size());
    for (const QPointF& q : data)
        out.push_back(map(q));
    return out;
}

std::vector<QPointF> planEllipseOutline(double north, double east, const core::Ellipse& e,
                                        double magnification, int segments) {
    // The major axis's unit vector in (east, north) for an azimuth α: (sin α, cos α); the minor
    // axis 90° clockwise from it: (cos α, −sin α).
    const double sa = std::sin(e.orientation), ca = std::cos(e.orientation);
    const double a = e.semiMajor * magnification, b = e.semiMinor * magnification;
    std::vector<QPointF> out;
    const int n = std::max(segments, 4);
    out.reserve(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) {
        const double t = 2.0 * core::units::kPi * k / n;
        const double u = a * std::cos(t), v = b * std::sin(t);
        out.emplace_back(east + u * sa + v * ca, north + u * ca - v * sa);
    }
    return out;
}

}  // namespace apsida::report
