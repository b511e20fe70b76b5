#include "PassportPlots.h"

#include <QFontMetricsF>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <vector>

#include "PlotAxes.h"
#include "PlotMapping.h"
#include "core/base/Units.h"
#include "core/uncertainty/OneAxisUncertainty.h"

namespace apsida::report {

namespace {

using core::units::kDegree;

/// A framed plot area with a title; returns the inner rectangle (room left for the tick labels
/// and the axis titles).
QRectF frame(QPainter& p, const QRectF& r, const QString& title, double u) {
    p.setPen(QPen(Qt::black, 0));
    // A long title (the section's names its azimuth) in a smaller size rather than cut.
    QFont font(QStringLiteral("DejaVu Sans"), 9, QFont::Bold);
    for (int size = 9; size > 6; --size) {
        font.setPointSize(size);
        if (QFontMetricsF(font, p.device()).horizontalAdvance(title) <= r.width())
            break;
    }
    p.setFont(font);
    p.drawText(r.adjusted(0, 0, 0, -r.height() + 16 * u), Qt::AlignLeft, title);
    const QRectF inner = r.adjusted(58 * u, 22 * u, -10 * u, -26 * u);
    p.setPen(QPen(QColor(120, 120, 120), 0));
    p.drawRect(inner);
    return inner;
}

/// A polyline of (x, y) in data units on a plot's mapping, with markers at its points.
void polyline(QPainter& p, const PlotMapping& m, const std::vector<QPointF>& pts,
              const QColor& colour, bool markers) {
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
}

/// The plan's north arrow (top right inside the frame) and scale bar (bottom left).
void northArrowAndScaleBar(QPainter& p, const QRectF& r, const Axes& a, const PassportWords& w,
                           double u) {
    p.save();
    p.setPen(QPen(Qt::black, 1.2 * u));
    p.setBrush(Qt::black);
    const QPointF tip(r.right() - 14 * u, r.top() + 16 * u);
    p.drawLine(tip, tip + QPointF(0, 18 * u));
    const QPointF head[3] = {tip, tip + QPointF(-3.5 * u, 7 * u), tip + QPointF(3.5 * u, 7 * u)};
    p.drawPolygon(head, 3);
    p.setFont(QFont(QStringLiteral("DejaVu Sans"), 8, QFont::Bold));
    p.drawText(QRectF(tip.x() - 8 * u, tip.y() - 13 * u, 16 * u, 12 * u), Qt::AlignCenter, w.roseN);
    // The bar: a round length, its end ticks and its length in metres.
    const double extent = a.mapping.xVisibleMax() - a.mapping.xMin();
    const double length = scaleBarLength(extent);
    const double x0 = a.mapping.map(QPointF(a.mapping.xMin(), 0)).x();
    const double px = a.mapping.map(QPointF(a.mapping.xMin() + length, 0)).x() - x0;
    const QPointF left(r.left() + 10 * u, r.bottom() - 10 * u);
    p.setBrush(Qt::NoBrush);
    p.drawLine(left, left + QPointF(px, 0));
    p.drawLine(left + QPointF(0, -3 * u), left + QPointF(0, 3 * u));
    p.drawLine(left + QPointF(px, -3 * u), left + QPointF(px, 3 * u));
    p.setFont(QFont(QStringLiteral("DejaVu Sans"), 7));
    p.drawText(QRectF(left.x(), left.y() - 13 * u, std::max(px, 60 * u), 10 * u),
               Qt::AlignLeft | Qt::AlignBottom,
               tickLabel(length, length < 1.0 ? 2 : 0) + QStringLiteral(" ") + w.metre);
    p.restore();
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
    const Axes axes = fitAxes(r, fit, true, false);
    const PlotMapping& m = axes.mapping;
    drawAxes(p, r, axes, w.axisEast, w.axisNorth, u);
    p.save();
    p.setClipRect(r);
    p.setPen(QPen(kEllipseLine, 1.5));
    p.setBrush(kEllipseFill);
    for (const auto& o : outlines) {
        const std::vector<QPointF> page = m.map(o);
        p.drawPolygon(page.data(), static_cast<int>(page.size()));
    }
    p.restore();
    polyline(p, m, plan, QColor(20, 60, 160), true);
    northArrowAndScaleBar(p, r, axes, w, u);
    if (outlines.empty())
        return;
    // The caption: a swatch and "95 % ellipses (apsida-1ax), drawn N× enlarged".
    const QString caption =
        w.ellipses.arg(QLatin1String(core::kOneAxisModelName)) + QStringLiteral(", ") +
        (magnification > 1.0 ? w.ellipsesScaled.arg(QString::number(magnification, 'g', 6))
                             : w.ellipsesToScale);
    // On the title's line, right-aligned above the frame, where it covers no data or label.
    const QFont font(QStringLiteral("DejaVu Sans"), 7);
    p.setFont(font);
    const double width = QFontMetricsF(font, p.device()).horizontalAdvance(caption);
    const double left = r.right() - width - 20 * u, top = r.top() - 14 * u;
    const QRectF swatch(left, top + 2.5 * u, 14 * u, 7 * u);
    p.setPen(QPen(kEllipseLine, 1.5));
    p.setBrush(kEllipseFill);
    p.drawEllipse(swatch);
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(Qt::black, 0));
    p.drawText(QRectF(swatch.right() + 4 * u, top, width + 2 * u, 12 * u),
               Qt::AlignLeft | Qt::AlignVCenter, caption);
}

/// Whether the rose is drawn high side up (gravity toolface), as the GUI's does by default: when
/// the stations' median inclination is above 5° (views::WhipstockScene::resolve); else north up
/// (housing-mark heading).
bool roseHighSideUp(const core::ProcessedRun& run) {
    std::vector<double> inclinations;
    for (const core::StationReport& st : run.run.point.stations)
        if (st.ok && st.result)
            inclinations.push_back(st.result->inclination.value);
    if (inclinations.empty())
        return false;
    std::nth_element(inclinations.begin(), inclinations.begin() + inclinations.size() / 2,
                     inclinations.end());
    return inclinations[inclinations.size() / 2] > 5.0 * kDegree;
}

void drawRose(QPainter& p, const QRectF& r, const core::ProcessedRun& run, const PassportWords& w,
              double u) {
    const bool highSide = roseHighSideUp(run);
    const QPointF c = r.center();
    const double radius = std::min(r.width(), r.height()) / 2.0 - 24.0 * u;
    p.setPen(QPen(QColor(120, 120, 120), 0));
    p.drawEllipse(c, radius, radius);
    // Degree ticks every 30°, the four labels outside the ring.
    for (int k = 0; k < 12; ++k) {
        const double a = k * 30.0 * kDegree;
        const QPointF d(std::sin(a), -std::cos(a));
        p.drawLine(c + d * radius, c + d * (radius - 5 * u));
    }
    p.setPen(QPen(Qt::black, 0));
    p.setFont(QFont(QStringLiteral("DejaVu Sans"), 8, QFont::Bold));
    const QString names[] = {highSide ? w.roseHS : w.roseN, highSide ? w.roseR : w.roseE,
                             highSide ? w.roseLS : w.roseS, highSide ? w.roseL : w.roseW};
    for (int k = 0; k < 4; ++k) {
        const double a = k * 90.0 * kDegree;  // clockwise from up
        const QPointF at(c.x() + (radius + 14 * u) * std::sin(a),
                         c.y() - (radius + 11 * u) * std::cos(a));
        p.drawText(QRectF(at.x() - 20 * u, at.y() - 7 * u, 40 * u, 14 * u), Qt::AlignCenter,
                   names[k]);
    }
    p.setFont(QFont(QStringLiteral("DejaVu Sans"), 7));
    // The convention, under the frame (the GUI's rose: the same two).
    p.drawText(QRectF(r.left(), r.bottom() + 3 * u, r.width(), 10 * u),
               Qt::AlignHCenter | Qt::AlignTop, highSide ? w.roseToolface : w.roseHeading);
    const auto& stations = run.run.point.stations;
    const int count = static_cast<int>(stations.size());
    for (int i = 0; i < count; ++i) {
        const core::StationReport& st = stations[static_cast<std::size_t>(i)];
        if (!st.ok || !st.result)
            continue;
        if (highSide && !st.result->toolfaceDefined)
            continue;  // a vertical station has no high side
        const core::AngleEstimate& angle =
            highSide ? st.result->housingToolface : st.result->housingHeading;
        const double a = angle.value, s = angle.sigma;
        // Station i on its own ring, the shallowest inside (views/RoseGeometry.h ringOf).
        const double ring =
            radius * (count <= 1 ? 0.7 : 0.35 + 0.55 * static_cast<double>(i) / (count - 1));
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
        p.drawText(at + QPointF(4 * u, -3 * u), QString::number(i + 1));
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
    // The section along the displacement's azimuth at TD, or the project's, named in its title.
    const QString az = QString::number(sectionAz / kDegree, 'f', 1);
    const QRectF sr = frame(
        p, cells[1],
        w.sectionAt.arg(az, in.description.sectionAzimuth ? w.sectionFromProject : w.sectionFromTd),
        u);
    const Axes sectionAxes = fitAxes(sr, section, true, true);
    drawAxes(p, sr, sectionAxes, w.axisAlong.arg(az), w.axisTvd, u);
    polyline(p, sectionAxes.mapping, section, QColor(20, 60, 160), true);
    // σ of azimuth against depth: its own decimals (0.40, 0.45, …), from 0 when the values lie
    // near it.
    const QRectF er = frame(p, cells[2], w.azError, u);
    std::vector<QPointF> sigmaFit = sigma;
    if (!sigma.empty())
        sigmaFit.emplace_back(sigma.front().x(), 0.0);
    const Axes sigmaAxes = fitAxes(er, sigmaFit, false, false);
    drawAxes(p, er, sigmaAxes, w.axisMd, w.axisSigma, u);
    polyline(p, sigmaAxes.mapping, sigma, QColor(200, 90, 20), true);
    drawRose(p, frame(p, cells[3], w.rose, u), run, w, u);
}

}  // namespace apsida::report
