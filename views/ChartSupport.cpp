#include "ChartSupport.h"

#include <vtkAxis.h>
#include <vtkBrush.h>
#include <vtkChartXY.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPlotArea.h>
#include <vtkStringArray.h>
#include <vtkTable.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace apsida::views::chart {

std::vector<double> niceTicks(double lo, double hi, int count) {
    std::vector<double> ticks;
    if (!(hi > lo) || count < 1 || !std::isfinite(lo) || !std::isfinite(hi))
        return ticks;
    const double raw = (hi - lo) / count;
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    double step = magnitude;
    for (double m : {1.0, 2.0, 5.0, 10.0}) {
        step = m * magnitude;
        if (step >= raw)
            break;
    }
    for (double t = std::ceil(lo / step) * step; t <= hi + 1e-9 * step; t += step)
        ticks.push_back(std::abs(t) < 1e-9 * step ? 0.0 : t);
    return ticks;
}

void labelDownward(vtkAxis* axis, int count) {
    const std::vector<double> ticks = niceTicks(axis->GetMinimum(), axis->GetMaximum(), count);
    vtkNew<vtkDoubleArray> positions;
    vtkNew<vtkStringArray> labels;
    for (double t : ticks) {
        positions->InsertNextValue(t);
        char text[32];
        std::snprintf(text, sizeof text, "%g", t == 0.0 ? 0.0 : -t);
        labels->InsertNextValue(text);
    }
    axis->SetCustomTickPositions(positions, labels);
}

void equalScale(vtkChartXY* chart, double xMin, double xMax, double yMin, double yMax) {
    const int* p1 = chart->GetPoint1();
    const int* p2 = chart->GetPoint2();
    double w = p2[0] - p1[0], h = p2[1] - p1[1];
    if (w < 10 || h < 10)
        w = h = 1.0;  // not laid out yet: a square guess, corrected at the next layout
    const double spanX = std::max(xMax - xMin, 1.0), spanY = std::max(yMax - yMin, 1.0);
    const double perPixel = 1.08 * std::max(spanX / w, spanY / h);
    const double cx = 0.5 * (xMin + xMax), cy = 0.5 * (yMin + yMax);
    vtkAxis* x = chart->GetAxis(vtkAxis::BOTTOM);
    vtkAxis* y = chart->GetAxis(vtkAxis::LEFT);
    x->SetBehavior(vtkAxis::FIXED);
    y->SetBehavior(vtkAxis::FIXED);
    x->SetRange(cx - 0.5 * perPixel * w, cx + 0.5 * perPixel * w);
    y->SetRange(cy - 0.5 * perPixel * h, cy + 0.5 * perPixel * h);
}

void addColumn(vtkTable* table, const char* name, const std::vector<double>& values) {
    vtkNew<vtkDoubleArray> column;
    column->SetName(name);
    column->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
    for (std::size_t i = 0; i < values.size(); ++i)
        column->SetValue(static_cast<vtkIdType>(i), values[i]);
    table->AddColumn(column);
}

vtkPlotArea* addArea(vtkChartXY* chart, const char* xName, const std::vector<double>& x,
                     const std::vector<double>& lo, const char* name, const std::vector<double>& hi,
                     const unsigned char (&rgba)[4]) {
    auto* area = vtkPlotArea::SafeDownCast(chart->AddPlot(vtkChart::AREA));
    if (!area)
        return nullptr;
    area->SetColor(rgba[0], rgba[1], rgba[2], rgba[3]);
    area->GetBrush()->SetColor(rgba[0], rgba[1], rgba[2], rgba[3]);
    setAreaData(area, xName, x, lo, name, hi);
    return area;
}

void setAreaData(vtkPlotArea* area, const char* xName, const std::vector<double>& x,
                 const std::vector<double>& lo, const char* name, const std::vector<double>& hi) {
    vtkNew<vtkTable> table;
    addColumn(table, xName, x);
    addColumn(table, "lo", lo);
    addColumn(table, name, hi);
    area->SetInputData(table);
    area->SetInputArray(0, xName);
    area->SetInputArray(1, "lo");
    area->SetInputArray(2, name);
}

vtkPlotArea* addMaskedArea(vtkChartXY* chart, const char* xName, const std::vector<double>& x,
                           const std::vector<double>& lo, const char* name,
                           const std::vector<double>& hi, const std::vector<char>& valid,
                           const unsigned char (&rgba)[4]) {
    // No mask for VTK: vtkPlotArea 9.1 appends its masked points to a list it never clears
    // whenever an axis moves and draws each segment once per entry (every zoom slower, a
    // translucent band darker). A masked point is drawn at zero height instead, and a run of
    // valid points rises and falls at its own ends (the same MD twice), so that nothing is drawn
    // where the mask was.
    std::vector<double> bx, blo, bhi;
    bx.reserve(x.size() + 8);
    blo.reserve(x.size() + 8);
    bhi.reserve(x.size() + 8);
    const auto push = [&](double at, double l, double h) {
        bx.push_back(at);
        blo.push_back(l);
        bhi.push_back(h);
    };
    double floor = 0.0;  // where the zero-height stretches lie: the last valid point's lo
    for (std::size_t i = 0; i < x.size(); ++i) {
        const bool on = i < valid.size() && valid[i] != 0;
        if (on) {
            if (i > 0 && !(valid[i - 1] != 0))
                push(x[i], lo[i], lo[i]);  // its run rises here
            push(x[i], lo[i], hi[i]);
            floor = lo[i];
        } else {
            if (i > 0 && valid[i - 1] != 0)
                push(x[i - 1], floor, floor);  // the run before falls here
            push(x[i], floor, floor);
        }
    }
    return addArea(chart, xName, bx, blo, name, bhi, rgba);
}

}  // namespace apsida::views::chart
