#include "PassportPlots.h"

#include <QFontMetricsF>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <vector>

#include "PlotMapping.h"
#include "core/base/Units.h"
#include "core/uncertainty/OneAxisUncertainty.h"

namespace apsida::report {

namespace {

using core::units::kDegree;

/// A framed plot area with a title; returns the inner rectangle.
QRectF frame(QPainter& p, const QRectF& r, const QString& title, double u) {
    p.setPen(QPen(Qt::black, 0));
    p.setFont(QFont(QStringLiteral("DejaVu Sans"), 9, QFont::Bold));
    p.drawText(r.adjusted(0, 0, 0, -r.height() + 16 * u), Qt::AlignLeft, title);
    const QRectF inner = r.adjusted(40 * u, 22 * u, -10 * u, -24 * u);
    p.setPen(QPen(QColor(120, 120, 120), 0));
    p.drawRect(inner);
    return inner;
}

/// A polyline of (x, y) in data units on a plot's mapping, with the bounds at the frame's corners
/// (u: device pixels per point).
void polyline(QPainter& p, const QRectF& r, const PlotMapping& m, const std::vector<QPointF>& pts,
              const QColor& colour, bool markers, double u) {
    if (pts.empty())
        return;
    const std::vector<QPointF> page = m.map(pts);
    QPainterPath path(page[0]);
    for (const QPointF& q : page)
        path.lineTo(q);
    p.setPen(QPen(colour, 1.5));
    p.drawPath(path);
    if (markers) {
        p.setBrush(colour);
        for (const QPointF& q : page)
            p.drawEllipse(q, 2.0, 2.0);
        p.setBrush(Qt::NoBrush);
    }
    p.setPen(QPen(Qt::black, 0));
    p.setFont(QFont(QStringLiteral("DejaVu Sans"), 7));
    // The label boxes in points (they were device pixels: 12 px at 300 dpi cut the digits).
    p.drawText(QRectF(r.left() - 40 * u, r.top(), 38 * u, 12 * u), Qt::AlignRight | Qt::AlignTop,
               QString::number(m.yDown() ? m.yMin() : m.yMax(), 'f', 0));
    p.drawText(QRectF(r.left() - 40 * u, r.bottom() - 12 * u, 38 * u, 12 * u),
               Qt::AlignRight | Qt::AlignBottom,
               QString::number(m.yDown() ? m.yMax() : m.yMin(), 'f', 0));
    p.drawText(QRectF(r.left(), r.bottom() + 2 * u, 60 * u, 12 * u), Qt::AlignLeft,
               QString::number(m.xMin(), 'f', 0));
    p.drawText(QRectF(r.right() - 60 * u, r.bottom() + 2 * u, 60 * u, 12 * u), Qt::AlignRight,
               QString::number(m.xMax(), 'f', 0));
}

void polyline(QPainter& p, const QRectF& r, const std::vector<QPointF>& pts, bool equal, bool yDown,
              const QColor& colour, double u) {
    polyline(p, r, PlotMapping(r, pts, equal, yDown), pts, colour, true, u);
}

const QColor kEllipseLine(235, 140, 60);
const QColor kEllipseFill(250, 200, 150, 90);

/// The plan (x east, y north, equal scales) with the 95 % horizontal ellipses at the statement's
/// points, enlarged by a stated factor when they would be too small to see, and their caption.
void drawPlan(QPainter& p, const QRectF& r, const std::vector<QPointF>& plan,
              const AccuracyStatement& acc, const PassportWords& w, double u) {
    std::vector<std::vector<QPointF>> outlines;
    double magnification = 1.0;
    if (acc.stated && !plan.empty()) {
        const PlotMapping path(r, plan, true, false);
        const double extent = std::max(path.xMax() - path.xMin(), path.yMax() - path.yMin());
        double largest = 0.0;
        for (const AccuracyRow& row : acc.rows)
            largest = std::max(largest, row.accuracy.horizontal.semiMajor);
        magnification = core::ellipseDisplayScale(largest, extent, kPlanEllipseShare);
        for (const AccuracyRow& row : acc.rows)
            if (row.accuracy.horizontal.semiMajor > 0.0)
                outlines.push_back(planEllipseOutline(row.north, row.east, row.accuracy.horizontal,
                                                      magnification));
    }
    // The fit holds the ellipses too, a little inside the frame, so that none is cut by it.
    std::vector<QPointF> fit = plan;
    for (const auto& o : outlines)
        fit.insert(fit.end(), o.begin(), o.end());
    const PlotMapping m(outlines.empty() ? r : r.adjusted(4 * u, 4 * u, -4 * u, -4 * u), fit, true,
                        false);
    p.save();
    p.setClipRect(r);
    p.setPen(QPen(kEllipseLine, 1.5));
    p.setBrush(kEllipseFill);
    for (const auto& o : outlines) {
        const std::vector<QPointF> page = m.map(o);
        p.drawPolygon(page.data(), static_cast<int>(page.size()));
    }
    p.restore();
    polyline(p, r, m, plan, QColor(20, 60, 160), true, u);
    if (outlines.empty())
        return;
    // The caption: a swatch and "95 % ellipses (apsida-1ax), drawn N× enlarged".
    const QString caption =
        w.ellipses.arg(QLatin1String(core::kOneAxisModelName)) + QStringLiteral(", ") +
        (magnification > 1.0 ? w.ellipsesScaled.arg(QString::number(magnification, 'g', 6))
                             : w.ellipsesToScale);
    // Centred under the frame, between the axis labels, where it covers no data.
    const QFont font(QStringLiteral("DejaVu Sans"), 7);
    p.setFont(font);
    const double width = QFontMetricsF(font, p.device()).horizontalAdvance(caption);
    const double left = r.center().x() - (width + 18 * u) / 2.0, top = r.bottom() + 2 * u;
    const QRectF swatch(left, top + 2.5 * u, 14 * u, 7 * u);
    p.setPen(QPen(kEllipseLine, 1.5));
    p.setBrush(kEllipseFill);
    p.drawEllipse(swatch);
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(Qt::black, 0));
    p.drawText(QRectF(swatch.right() + 4 * u, top, width + 2 * u, 12 * u),
               Qt::AlignLeft | Qt::AlignVCenter, caption);
}

void drawRose(QPainter& p, const QRectF& r, const core::ProcessedRun& run, const PassportWords& w,
              double u) {
    const QPointF c = r.center();
    const double radius = std::min(r.width(), r.height()) / 2.0 - 14.0 * u;
    p.setPen(QPen(QColor(120, 120, 120), 0));
    p.drawEllipse(c, radius, radius);
    p.setFont(QFont(QStringLiteral("DejaVu Sans"), 8, QFont::Bold));
    const QString names[] = {w.roseN, w.roseE, w.roseS, w.roseW};
    for (int k = 0; k < 4; ++k) {
        const double a = k * 90.0 * kDegree;  // clockwise from north, up
        const QPointF at(c.x() + (radius + 8 * u) * std::sin(a),
                         c.y() - (radius + 8 * u) * std::cos(a));
        p.drawText(QRectF(at.x() - 8 * u, at.y() - 7 * u, 16 * u, 14 * u), Qt::AlignCenter,
                   names[k]);
    }
    int n = 0;
    for (const core::StationReport& st : run.run.point.stations) {
        ++n;
        if (!st.ok || !st.result)
            continue;
        const double a = st.result->housingHeading.value;
        const double s = st.result->housingHeading.sigma;
        const double ring = radius * (0.35 + 0.6 * (n % 5) / 5.0);
        QPainterPath wedge(c);
        wedge.arcTo(QRectF(c.x() - ring, c.y() - ring, 2 * ring, 2 * ring),
                    90.0 - (a + s) / kDegree, 2 * s / kDegree);
        wedge.closeSubpath();
        p.setPen(Qt::NoPen);
        p.setBrush(QColor(80, 140, 220, 90));
        p.drawPath(wedge);
        p.setBrush(QColor(30, 90, 180));
        const QPointF at(c.x() + ring * std::sin(a), c.y() - ring * std::cos(a));
        p.drawEllipse(at, 2.5 * u, 2.5 * u);
        p.setPen(QPen(Qt::black, 0));
        p.setFont(QFont(QStringLiteral("DejaVu Sans"), 6));
        p.drawText(at + QPointF(4 * u, -3 * u), QString::number(n));
        p.setBrush(Qt::NoBrush);
    }
}

}  // namespace

void drawPassportPlots(QPainter& p, const QRectF& page, const PassportInput& in,
                       const PassportWords& w, const AccuracyStatement& acc, double u) {
    const core::ProcessedRun& run = *in.run;
    p.setFont(QFont(QStringLiteral("DejaVu Sans"), 12, QFont::Bold));
    p.drawText(page.adjusted(0, 0, 0, -page.height() + 24 * u), Qt::AlignLeft, w.plots);
    const double gap = 20 * u, half = (page.width() - gap) / 2.0, top = page.top() + 30 * u;
    const double h = (page.height() - 60 * u) / 2.0;
    const QRectF cells[4] = {QRectF(page.left(), top, half, h),
                             QRectF(page.left() + half + gap, top, half, h),
                             QRectF(page.left(), top + h + gap, half, h),
                             QRectF(page.left() + half + gap, top + h + gap, half, h)};
    std::vector<QPointF> plan, section, sigma;
    double sectionAz = 0.0;
    if (in.description.sectionAzimuth)  // the project's vertical-section azimuth
        sectionAz = *in.description.sectionAzimuth;
    else if (!run.trajectory.empty())
        sectionAz = run.trajectory.back().displacementAzimuth();
    for (const core::TrajectoryPoint& t : run.trajectory) {
        plan.emplace_back(t.east, t.north);
        section.emplace_back(t.north * std::cos(sectionAz) + t.east * std::sin(sectionAz),
                             t.verticalDepth);
    }
    for (const core::SurveyPoint& s : run.run.survey)
        if (s.azimuthDefined)
            sigma.emplace_back(s.station.measuredDepth, s.azimuthSigma / kDegree);
    drawPlan(p, frame(p, cells[0], w.plan, u), plan, acc, w, u);
    polyline(p, frame(p, cells[1], w.section, u), section, true, true, QColor(20, 60, 160), u);
    polyline(p, frame(p, cells[2], w.azError, u), sigma, false, false, QColor(200, 90, 20), u);
    drawRose(p, frame(p, cells[3], w.rose, u), run, w, u);
}

}  // namespace apsida::report
