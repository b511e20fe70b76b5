#pragma once
// The passport's axes: round-number ticks (1, 2 or 5 × 10^k) covering the data, labelled with the
// decimals their step needs (an axis of 0.42–0.71° reads 0.40, 0.45, … 0.75, never "0 … 1"), a
// grid, and a title with its unit on each axis. Our own small layer over QPainter: Qt Charts would
// bring QtWidgets and a QApplication into the passport module, which is Qt Gui only, and is GPLv3.

#include <QPainter>
#include <QRectF>
#include <QString>
#include <vector>

#include "PlotMapping.h"

namespace apsida::report {

struct Ticks {
    double step = 1.0;
    std::vector<double> values;  ///< ascending, each a multiple of step
    int decimals = 0;            ///< enough to tell one tick from the next
};

/// About `target` round-number ticks whose first is at or below `lo` and last at or above `hi`
/// (an empty range is widened around its value).
Ticks niceTicks(double lo, double hi, int target = 5);

/// The ticks of `step` that lie within [lo, hi] (an axis stretched by equal scales).
Ticks ticksWithin(double lo, double hi, double step, int decimals);

/// A tick's label: `decimals` decimals, "-0" read as "0".
QString tickLabel(double value, int decimals);

/// A plot's axes: the mapping fitted to the ticks' bounds (equal scales when asked, then the
/// stretched axis ticked over its whole visible range with the same step) and the ticks.
struct Axes {
    PlotMapping mapping;
    Ticks x, y;
};
Axes fitAxes(const QRectF& rect, const std::vector<QPointF>& data, bool equalScales, bool yDown);

/// The grid, the tick labels (x below the frame, y to its left) and both axis titles (u: device
/// pixels per point).
void drawAxes(QPainter& p, const QRectF& r, const Axes& axes, const QString& xTitle,
              const QString& yTitle, double u);

/// A round length for a scale bar about `share` of `extent`.
double scaleBarLength(double extent, double share = 0.2);

}  // namespace apsida::report
