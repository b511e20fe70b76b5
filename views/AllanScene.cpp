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

#include <QCoreApplication>
#include <QString>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "ChartSupport.h"
#include "TextStyle.h"
#include "core/sensor/AllanDeviation.h"
#include "io/StaticRecordAnalysis.h"

namespace apsida::views {

namespace {

/// The scene's words, through Qt's translator (apsida_ru.ts, context apsida::views::AllanScene).
/// σ and τ need the views' TrueType font (TextStyle.h); VTK's own has no Greek.
struct Words {
    Q_DECLARE_TR_FUNCTIONS(apsida::views::AllanScene)
};

struct Rgb {
    unsigned char r, g, b;
};

vtkPlotPoints* addSeries(vtkChartXY* chart, int type, const QString& label,
                         const std::vector<double>& x, const std::vector<double>& y, Rgb colour) {
    vtkNew<vtkTable> table;
    chart::addColumn(table, "tau", x);
    chart::addColumn(table, "sigma", y);
    auto* plot = vtkPlotPoints::SafeDownCast(chart->AddPlot(type));
    plot->SetInputData(table, 0, 1);
    plot->SetLabel(label.toStdString());  // the legend's text (UTF-8)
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

QString format(const char* pattern, double v) {
    char text[64];
    std::snprintf(text, sizeof text, pattern, v);
    return QString::fromLatin1(text);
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
    const QString unit = a.gyro() ? Words::tr("°/h") : Words::tr("mg");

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

    auto* curve =
        addSeries(chart, vtkChart::LINE, Words::tr("Allan deviation"), tau, sigma, {30, 100, 230});
    curve->SetMarkerStyle(vtkPlotPoints::CIRCLE);
    curve->SetMarkerSize(7.0f);
    curve->SetWidth(2.0f);
    counts_.curvePoints = static_cast<int>(tau.size());

    if (!wx.empty()) {
        auto* white =
            addSeries(chart, vtkChart::LINE, Words::tr("white noise N/√τ"), wx, wy, {20, 150, 70});
        white->SetWidth(3.0f);
        white->GetPen()->SetLineType(vtkPen::DASH_LINE);
        counts_.whiteLinePoints = static_cast<int>(wx.size());
    }
    if (floor > 0.0) {
        auto* line = addSeries(chart, vtkChart::LINE, Words::tr("bias instability floor 0.664 B"),
                               {xLo, xHi}, {floor, floor}, {150, 50, 200});
        line->SetWidth(2.0f);
        line->GetPen()->SetLineType(vtkPen::DASH_LINE);
        counts_.floor = true;
    }
    if (a.advice.dwell > 0.0 && a.advice.positionSigma > 0.0) {
        auto* mark = addSeries(chart, vtkChart::LINE, Words::tr("advised dwell"),
                               {a.advice.dwell, a.advice.dwell}, {yLo, yHi}, {220, 60, 30});
        mark->SetWidth(2.0f);
        auto* at = addSeries(chart, vtkChart::POINTS, Words::tr("σ of a position mean"),
                             {a.advice.dwell}, {a.advice.positionSigma}, {220, 60, 30});
        at->SetMarkerStyle(vtkPlotPoints::DIAMOND);
        at->SetMarkerSize(14.0f);
        counts_.dwell = true;
    }

    vtkAxis* x = chart->GetAxis(vtkAxis::BOTTOM);
    vtkAxis* y = chart->GetAxis(vtkAxis::LEFT);
    x->SetTitle(Words::tr("Averaging time τ, s").toStdString());
    y->SetTitle(Words::tr("Allan deviation, %1").arg(unit).toStdString());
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
    const QString walk = a.gyro() ? Words::tr("ARW %1 °/√h").arg(format("%.4g", a.randomWalk()))
                                  : Words::tr("VRW %1 mg·√h").arg(format("%.4g", a.randomWalk()));
    chart->SetTitle(Words::tr("%1: %2, B %3 %4, dwell %5 s")
                        .arg(QString::fromStdString(std::string(io::toString(a.curve))), walk,
                             format("%.4g", c.biasInstability), unit,
                             format("%.1f", a.advice.dwell))
                        .toStdString());
    text::useFont(chart);
}

}  // namespace apsida::views
