#include "AllanScene.h"

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlotLine.h>
#include <vtkPlotPoints.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "ChartSupport.h"
#include "core/AllanDeviation.h"
#include "io/StaticRecordAnalysis.h"

namespace apsida::views {

namespace {

struct Rgb {
    unsigned char r, g, b;
};

vtkPlotPoints* addSeries(vtkChartXY* chart, int type, const char* name,
                         const std::vector<double>& x, const std::vector<double>& y, Rgb colour) {
    vtkNew<vtkTable> table;
    chart::addColumn(table, "tau", x);
    chart::addColumn(table, name, y);
    auto* plot = vtkPlotPoints::SafeDownCast(chart->AddPlot(type));
    plot->SetInputData(table, 0, 1);
    plot->SetColor(colour.r, colour.g, colour.b, 255);
    return plot;
}

double decadeBelow(double v) {
    return std::pow(10.0, std::floor(std::log10(v) + 1e-9));
}
double decadeAbove(double v) {
    return std::pow(10.0, std::ceil(std::log10(v) - 1e-9));
}
/// The largest 1, 2 or 5 × 10ⁿ at or below v, and the smallest at or above it.
double stepBelow(double v) {
    const double d = decadeBelow(v);
    for (double m : {5.0, 2.0})
        if (m * d <= v)
            return m * d;
    return d;
}
double stepAbove(double v) {
    const double d = decadeBelow(v);
    for (double m : {1.0, 2.0, 5.0})
        if (m * d >= v * (1.0 - 1e-9))
            return m * d;
    return 10.0 * d;
}

std::string format(const char* pattern, double v) {
    char text[64];
    std::snprintf(text, sizeof text, pattern, v);
    return text;
}

}  // namespace

void AllanScene::clear(vtkChartXY* chart) {
    counts_ = {};
    chart->ClearPlots();
    chart->SetTitle("");
}

void AllanScene::build(vtkChartXY* chart, const io::StaticRecordAnalysis& a) {
    clear(chart);
    const auto& points = a.allan.points;
    std::vector<double> tau, sigma;
    for (const core::AllanPoint& p : points) {
        if (p.tau > 0.0 && p.deviation > 0.0) {  // a log axis holds no zero
            tau.push_back(p.tau);
            sigma.push_back(p.deviation);
        }
    }
    if (tau.empty())
        return;
    const core::NoiseCoefficients& c = a.coefficients;
    const std::string unit = a.gyro() ? "°/h" : "mg";

    // The white-noise line over its region (at least one octave, so that it shows).
    std::vector<double> wx, wy;
    if (c.whiteNoise > 0.0) {
        const double first = c.whiteTauFirst;
        const double last = std::max(c.whiteTauLast, 2.0 * first);
        for (double t : {first, std::sqrt(first * last), last}) {
            wx.push_back(t);
            wy.push_back(c.whiteNoise / std::sqrt(t));
        }
    }
    const double floor = core::kFlickerFloorFactor * c.biasInstability;

    // Both axes fixed at whole decades around everything drawn.
    double yMin = *std::min_element(sigma.begin(), sigma.end());
    double yMax = *std::max_element(sigma.begin(), sigma.end());
    for (double v : wy) {
        yMin = std::min(yMin, v);
        yMax = std::max(yMax, v);
    }
    const double xLo = decadeBelow(tau.front()), xHi = decadeAbove(tau.back());
    const double yLo = stepBelow(yMin / 1.1), yHi = stepAbove(yMax * 1.1);

    auto* curve = addSeries(chart, vtkChart::LINE, "Allan deviation", tau, sigma, {30, 100, 230});
    curve->SetMarkerStyle(vtkPlotPoints::CIRCLE);
    curve->SetMarkerSize(7.0f);
    curve->SetWidth(2.0f);
    counts_.curvePoints = static_cast<int>(tau.size());

    if (!wx.empty()) {
        auto* white = addSeries(chart, vtkChart::LINE, "white noise N/√tau", wx, wy, {20, 150, 70});
        white->SetWidth(3.0f);
        white->GetPen()->SetLineType(vtkPen::DASH_LINE);
        counts_.whiteLinePoints = static_cast<int>(wx.size());
    }
    if (floor > 0.0) {
        auto* line = addSeries(chart, vtkChart::LINE, "bias instability floor 0.664 B", {xLo, xHi},
                               {floor, floor}, {150, 50, 200});
        line->SetWidth(2.0f);
        line->GetPen()->SetLineType(vtkPen::DASH_LINE);
        counts_.floor = true;
    }
    if (a.advice.dwell > 0.0 && a.advice.positionSigma > 0.0) {
        auto* mark = addSeries(chart, vtkChart::LINE, "advised dwell",
                               {a.advice.dwell, a.advice.dwell}, {yLo, yHi}, {220, 60, 30});
        mark->SetWidth(2.0f);
        auto* at = addSeries(chart, vtkChart::POINTS, "sigma of a position mean", {a.advice.dwell},
                             {a.advice.positionSigma}, {220, 60, 30});
        at->SetMarkerStyle(vtkPlotPoints::DIAMOND);
        at->SetMarkerSize(14.0f);
        counts_.dwell = true;
    }

    vtkAxis* x = chart->GetAxis(vtkAxis::BOTTOM);
    vtkAxis* y = chart->GetAxis(vtkAxis::LEFT);
    x->SetTitle("Averaging time tau, s");
    y->SetTitle("Allan deviation, " + unit);
    for (vtkAxis* axis : {x, y}) {
        axis->SetLogScale(true);
        axis->SetBehavior(vtkAxis::FIXED);
        axis->GetTitleProperties()->SetFontSize(14);
        axis->GetLabelProperties()->SetFontSize(12);
    }
    x->SetUnscaledRange(xLo, xHi);
    y->SetUnscaledRange(yLo, yHi);
    chart->SetShowLegend(true);
    chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::LEFT);
    chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::BOTTOM);
    chart->SetTitle(std::string(io::toString(a.curve)) + ": " +
                    (a.gyro() ? "ARW " + format("%.4g", a.randomWalk()) + " °/√h"
                              : "VRW " + format("%.4g", a.randomWalk()) + " mg·√h") +
                    ", B " + format("%.4g", c.biasInstability) + " " + unit + ", dwell " +
                    format("%.1f", a.advice.dwell) + " s");
}

}  // namespace apsida::views
