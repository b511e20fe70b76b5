#include "PlotAxes.h"

#include <QFont>
#include <algorithm>
#include <cmath>

namespace apsida::report {

namespace {

/// The 1, 2 or 5 × 10^k nearest `raw` (on a log scale).
double roundStep(double raw) {
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    const double f = raw / magnitude;
    const double nice = f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0;
    return nice * magnitude;
}

int decimalsOf(double step) {
    return std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
}

}  // namespace

Ticks niceTicks(double lo, double hi, int target) {
    if (!std::isfinite(lo) || !std::isfinite(hi)) {
        lo = 0.0;
        hi = 1.0;
    }
    if (hi < lo)
        std::swap(lo, hi);
    if (hi - lo < 1e-12) {
        const double pad = std::abs(lo) > 1e-12 ? 0.1 * std::abs(lo) : 1.0;
        lo -= pad;
        hi += pad;
    }
    Ticks t;
    t.step = roundStep((hi - lo) / std::max(1, target));
    t.decimals = decimalsOf(t.step);
    const double first = std::floor(lo / t.step + 1e-9) * t.step;
    const double last = std::ceil(hi / t.step - 1e-9) * t.step;
    for (double v = first; v <= last + 0.5 * t.step; v += t.step)
        t.values.push_back(std::abs(v) < 1e-9 * t.step ? 0.0 : v);
    return t;
}

Ticks ticksWithin(double lo, double hi, double step, int decimals) {
    Ticks t;
    t.step = step;
    t.decimals = decimals;
    for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step)
        t.values.push_back(std::abs(v) < 1e-9 * step ? 0.0 : v);
    return t;
}

QString tickLabel(double value, int decimals) {
    if (std::abs(value) < 0.5 * std::pow(10.0, -decimals))
        value = 0.0;  // never "-0.00"
    return QString::number(value, 'f', decimals);
}

Axes fitAxes(const QRectF& rect, const std::vector<QPointF>& data, bool equalScales, bool yDown) {
    double x0 = 0.0, x1 = 1.0, y0 = 0.0, y1 = 1.0;
    if (!data.empty()) {
        x0 = x1 = data[0].x();
        y0 = y1 = data[0].y();
        for (const QPointF& q : data) {
            x0 = std::min(x0, q.x());
            x1 = std::max(x1, q.x());
            y0 = std::min(y0, q.y());
            y1 = std::max(y1, q.y());
        }
    }
    Ticks tx = niceTicks(x0, x1), ty = niceTicks(y0, y1);
    if (equalScales) {  // one step for both axes: the larger
        const Ticks& coarse = tx.step >= ty.step ? tx : ty;
        const double step = coarse.step;
        const int decimals = coarse.decimals;
        tx = ticksWithin(std::floor(x0 / step + 1e-9) * step, std::ceil(x1 / step - 1e-9) * step,
                         step, decimals);
        ty = ticksWithin(std::floor(y0 / step + 1e-9) * step, std::ceil(y1 / step - 1e-9) * step,
                         step, decimals);
        if (tx.values.size() < 2)
            tx.values = {tx.values.empty() ? 0.0 : tx.values[0],
                         (tx.values.empty() ? 0.0 : tx.values[0]) + step};
        if (ty.values.size() < 2)
            ty.values = {ty.values.empty() ? 0.0 : ty.values[0],
                         (ty.values.empty() ? 0.0 : ty.values[0]) + step};
    }
    const std::vector<QPointF> corners = {QPointF(tx.values.front(), ty.values.front()),
                                          QPointF(tx.values.back(), ty.values.back())};
    Axes a{PlotMapping(rect, corners, equalScales, yDown), tx, ty};
    if (equalScales) {  // the stretched axis ticked over all it shows, at most 9 ticks a side
        double step = tx.step;
        int decimals = tx.decimals;
        for (;;) {
            a.x = ticksWithin(a.mapping.xMin(), a.mapping.xVisibleMax(), step, decimals);
            a.y = ticksWithin(a.mapping.yMin(), a.mapping.yVisibleMax(), step, decimals);
            if (std::max(a.x.values.size(), a.y.values.size()) <= 9)
                break;
            step = roundStep(step * 2.2);  // 1 → 2 → 5 → 10
            decimals = decimalsOf(step);
        }
    }
    return a;
}

void drawAxes(QPainter& p, const QRectF& r, const Axes& a, const QString& xTitle,
              const QString& yTitle, double u) {
    const PlotMapping& m = a.mapping;
    p.save();
    p.setFont(QFont(QStringLiteral("DejaVu Sans"), 7));
    for (double v : a.x.values) {
        const double x = m.map(QPointF(v, m.yMin())).x();
        if (x < r.left() - 0.5 || x > r.right() + 0.5)
            continue;
        p.setPen(QPen(QColor(215, 215, 215), 0));
        p.drawLine(QPointF(x, r.top()), QPointF(x, r.bottom()));
        p.setPen(QPen(Qt::black, 0));
        p.drawLine(QPointF(x, r.bottom()), QPointF(x, r.bottom() + 2 * u));
        p.drawText(QRectF(x - 30 * u, r.bottom() + 2 * u, 60 * u, 10 * u),
                   Qt::AlignHCenter | Qt::AlignTop, tickLabel(v, a.x.decimals));
    }
    for (double v : a.y.values) {
        const double y = m.map(QPointF(m.xMin(), v)).y();
        if (y < r.top() - 0.5 || y > r.bottom() + 0.5)
            continue;
        p.setPen(QPen(QColor(215, 215, 215), 0));
        p.drawLine(QPointF(r.left(), y), QPointF(r.right(), y));
        p.setPen(QPen(Qt::black, 0));
        p.drawLine(QPointF(r.left() - 2 * u, y), QPointF(r.left(), y));
        p.drawText(QRectF(r.left() - 40 * u, y - 5 * u, 37 * u, 10 * u),
                   Qt::AlignRight | Qt::AlignVCenter, tickLabel(v, a.y.decimals));
    }
    p.setFont(QFont(QStringLiteral("DejaVu Sans"), 7, QFont::Bold));
    p.drawText(QRectF(r.left(), r.bottom() + 12 * u, r.width(), 10 * u),
               Qt::AlignHCenter | Qt::AlignTop, xTitle);
    p.translate(r.left() - 52 * u, r.center().y());
    p.rotate(-90.0);
    p.drawText(QRectF(-r.height() / 2.0, 0, r.height(), 10 * u), Qt::AlignHCenter | Qt::AlignTop,
               yTitle);
    p.restore();
}

double scaleBarLength(double extent, double share) {
    if (!(extent > 0.0))
        return 1.0;
    const double raw = extent * share;
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    const double f = raw / magnitude;
    return (f < 2.0 ? 1.0 : f < 5.0 ? 2.0 : 5.0) * magnitude;
}

}  // namespace apsida::report
