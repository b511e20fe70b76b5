#include "AzimuthErrorScene.h"

#include <vtkAxis.h>
#include <vtkBrush.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlotArea.h>
#include <vtkPlotLine.h>
#include <vtkPlotPoints.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <QCoreApplication>
#include <QString>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include "ChartSupport.h"
#include "TextStyle.h"
#include "core/base/Units.h"
#include "core/processing/Processing.h"
#include "io/TruthTable.h"

namespace apsida::views {

namespace {

using core::units::radToDeg;

/// The scene's words, through Qt's translator (apsida_ru.ts, context
/// apsida::views::AzimuthErrorScene).
struct Words {
    Q_DECLARE_TR_FUNCTIONS(apsida::views::AzimuthErrorScene)
};

struct Rgb {
    unsigned char r, g, b;
};

void addPoints(vtkChartXY* chart, const QString& label, const std::vector<double>& x,
               const std::vector<double>& y, Rgb colour, int marker) {
    if (x.empty())
        return;
    vtkNew<vtkTable> table;
    chart::addColumn(table, "md", x);
    chart::addColumn(table, "sigma", y);
    auto* plot = vtkPlotPoints::SafeDownCast(chart->AddPlot(vtkChart::POINTS));
    plot->SetInputData(table, 0, 1);
    plot->SetLabel(label.toStdString());  // the legend's text (UTF-8)
    plot->SetColor(colour.r, colour.g, colour.b, 255);
    plot->SetMarkerStyle(marker);
    plot->SetMarkerSize(11.0f);
    plot->SetWidth(2.5f);
}

/// A dashed line along x (the acceptance's edges); `inLegend` false: drawn without a legend entry
/// (the second edge of the same band).
void addLine(vtkChartXY* chart, const QString& label, const std::vector<double>& x,
             const std::vector<double>& y, Rgb colour, bool inLegend) {
    if (x.empty())
        return;
    vtkNew<vtkTable> table;
    chart::addColumn(table, "md", x);
    chart::addColumn(table, "edge", y);
    auto* line = vtkPlotLine::SafeDownCast(chart->AddPlot(vtkChart::LINE));
    line->SetInputData(table, 0, 1);
    line->SetLabel(label.toStdString());
    line->SetColor(colour.r, colour.g, colour.b, 255);
    line->SetWidth(2.0f);
    line->GetPen()->SetLineType(vtkPen::DASH_LINE);
    line->SetLegendVisibility(inLegend);
}

/// A band lo…hi along x; `valid` 0 breaks it (between continuous spans).
void addBand(vtkChartXY* chart, const QString& label, std::vector<double> x, std::vector<double> lo,
             std::vector<double> hi, std::vector<char> valid, Rgb colour, unsigned char alpha) {
    if (x.empty())
        return;
    // vtkPlotArea leaves out its last point (seen in 9.1): a masked one closes the band.
    x.push_back(x.back());
    lo.push_back(0.0);
    hi.push_back(0.0);
    valid.push_back(0);
    const unsigned char rgba[4] = {colour.r, colour.g, colour.b, alpha};
    vtkPlotArea* area = chart::addMaskedArea(chart, "md", x, lo, "hi", hi, valid, rgba);
    area->SetLabel(label.toStdString());  // not the arrays' names
}

void style(vtkChartXY* chart, const QString& yTitle) {
    chart->GetAxis(vtkAxis::BOTTOM)->SetTitle(Words::tr("MD, m").toStdString());
    chart->GetAxis(vtkAxis::LEFT)->SetTitle(yTitle.toStdString());
    for (int a : {vtkAxis::BOTTOM, vtkAxis::LEFT}) {
        chart->GetAxis(a)->GetTitleProperties()->SetFontSize(14);
        chart->GetAxis(a)->GetLabelProperties()->SetFontSize(12);
    }
    chart->SetShowLegend(true);
    chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::LEFT);
    chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
    text::useFont(chart);
}

}  // namespace

namespace {

/// The truth's azimuth at `md`, linearly between its rows (the shorter way round); none outside
/// them (beyond 0.5 m) or where the truth has no azimuth to speak of (inclination below 0.5°).
std::optional<double> truthAzimuthAt(std::span<const io::TruthPoint> truth, double md) {
    if (truth.empty() || md < truth.front().measuredDepth - 0.5 ||
        md > truth.back().measuredDepth + 0.5)
        return std::nullopt;
    std::size_t k = 0;
    while (k + 1 < truth.size() && truth[k + 1].measuredDepth < md)
        ++k;
    const io::TruthPoint& a = truth[k];
    const io::TruthPoint& b = k + 1 < truth.size() ? truth[k + 1] : a;
    const double span = b.measuredDepth - a.measuredDepth;
    const double t = span > 1e-9 ? std::clamp((md - a.measuredDepth) / span, 0.0, 1.0) : 0.0;
    if (std::min(a.inclination, b.inclination) < 0.5 * core::units::kDegree)
        return std::nullopt;
    return a.azimuth + t * core::units::wrapPi(b.azimuth - a.azimuth);
}

}  // namespace

void AzimuthErrorScene::build(vtkChartXY* sigmaChart, vtkChartXY* differenceChart,
                              const core::ProcessedRun& run,
                              std::span<const io::TruthPoint> truth) {
    counts_ = {};
    stations_.clear();
    continuous_.clear();
    comparison_.clear();
    truth_.clear();
    highlight_ = {};
    sigmaChart->ClearPlots();
    differenceChart->ClearPlots();

    // The continuous spans' σ envelope first, so that the station markers draw over it.
    std::vector<double> cx, clo, chi;
    std::vector<char> cvalid;
    for (const auto& span : run.run.continuous) {
        if (!span.result || span.result->points.empty())
            continue;
        if (!cx.empty()) {  // a masked point between two spans breaks the band
            cx.push_back(cx.back());
            clo.push_back(0.0);
            chi.push_back(0.0);
            cvalid.push_back(0);
        }
        for (const auto& p : span.result->points) {
            cx.push_back(p.measuredDepth);
            clo.push_back(0.0);
            chi.push_back(radToDeg(p.azimuthSigma));
            cvalid.push_back(1);
            continuous_.push_back(
                {p.measuredDepth, radToDeg(p.azimuthSigma), radToDeg(p.azimuthSigma)});
            ++counts_.continuousPoints;
        }
    }
    addBand(sigmaChart, Words::tr("continuous σ"), cx, clo, chi, cvalid, {255, 150, 40}, 110);

    std::array<std::vector<double>, 4> sx, sy;  // by AzimuthFormula
    for (std::size_t i = 0; i < run.run.point.stations.size(); ++i) {
        const auto& station = run.run.point.stations[i];
        if (!station.ok || !station.result)
            continue;
        const auto& r = *station.result;
        const auto f = static_cast<std::size_t>(r.formula);
        const double sigma = r.azimuthDefined ? r.azimuth.sigma : r.housingHeading.sigma;
        if (!std::isfinite(sigma))
            continue;
        sx[f].push_back(station.segment.depth);
        sy[f].push_back(radToDeg(sigma));
        stations_.push_back(
            {static_cast<int>(i), station.segment.depth, radToDeg(sigma), r.formula});
    }
    using F = core::AzimuthFormula;
    addPoints(sigmaChart, Words::tr("sin"), sx[static_cast<std::size_t>(F::Sin)],
              sy[static_cast<std::size_t>(F::Sin)], {30, 100, 230}, vtkPlotPoints::CIRCLE);
    addPoints(sigmaChart, Words::tr("tg"), sx[static_cast<std::size_t>(F::Tg)],
              sy[static_cast<std::size_t>(F::Tg)], {150, 50, 200}, vtkPlotPoints::SQUARE);
    addPoints(sigmaChart, Words::tr("ml"), sx[static_cast<std::size_t>(F::Ml)],
              sy[static_cast<std::size_t>(F::Ml)], {20, 150, 70}, vtkPlotPoints::DIAMOND);
    addPoints(sigmaChart, Words::tr("vertical (heading σ)"),
              sx[static_cast<std::size_t>(F::Vertical)], sy[static_cast<std::size_t>(F::Vertical)],
              {90, 90, 90}, vtkPlotPoints::CROSS);
    counts_.sin = static_cast<int>(sx[static_cast<std::size_t>(F::Sin)].size());
    counts_.tg = static_cast<int>(sx[static_cast<std::size_t>(F::Tg)].size());
    counts_.ml = static_cast<int>(sx[static_cast<std::size_t>(F::Ml)].size());
    counts_.vertical = static_cast<int>(sx[static_cast<std::size_t>(F::Vertical)].size());
    style(sigmaChart, Words::tr("Azimuth σ, deg"));

    // In-run / out-run: the band the run's budget expects of each difference (±2σ of out − in,
    // the two passes' σ with the sources they share counted once: core::expectComparison), the
    // trade's acceptance as two dashed edges (±1° above 10° of inclination, ±5° below), and the
    // differences inside the expected band or not (inside the acceptance or not where the budget
    // states no band).
    std::vector<double> bx, blo, bhi, lx, lhi, llo, ax, ay, rx, ry;
    std::vector<char> bvalid;
    bool anyExpected = false;
    for (const auto& row : run.comparison) {
        const double tol = radToDeg(row.azimuthTolerance);
        lx.push_back(row.measuredDepth);
        lhi.push_back(tol);
        llo.push_back(-tol);
        if (row.expectedStated) {
            const double band = core::kExpectedBand * radToDeg(row.azimuthDifferenceSigma);
            bx.push_back(row.measuredDepth);
            blo.push_back(-band);
            bhi.push_back(band);
            bvalid.push_back(1);
            anyExpected = true;
            ++counts_.expectedRows;
        }
        const bool inside = row.expectedStated
                                ? std::abs(row.azimuthDifference) <=
                                      core::kExpectedBand * row.azimuthDifferenceSigma
                                : row.accepted;
        counts_.insideExpected += row.expectedStated && inside ? 1 : 0;
        (inside ? ax : rx).push_back(row.measuredDepth);
        (inside ? ay : ry).push_back(radToDeg(row.azimuthDifference));
        comparison_.push_back(
            {row.measuredDepth, radToDeg(row.azimuthDifference),
             row.expectedStated ? radToDeg(core::kExpectedBand * row.azimuthDifferenceSigma) : tol,
             row.expectedStated});
        ++counts_.comparisonRows;
    }
    addBand(differenceChart, Words::tr("expected ±2σ (both runs, shared tool constants once)"), bx,
            blo, bhi, bvalid, {60, 180, 90}, 80);
    addLine(differenceChart, Words::tr("acceptance of the trade (±1°, ±5° below 10°)"), lx, lhi,
            {120, 120, 120}, true);
    addLine(differenceChart, QString(), lx, llo, {120, 120, 120}, false);
    // Against the truth: every survey point's actual error in its ±σ band.
    std::vector<double> tx, tlo, thi, ex, ey;
    std::vector<char> tvalid;
    for (const core::SurveyPoint& p : run.run.survey) {
        if (!p.azimuthDefined || !std::isfinite(p.azimuthSigma))
            continue;
        const auto t = truthAzimuthAt(truth, p.station.measuredDepth);
        if (!t)
            continue;
        const double sigma = radToDeg(p.azimuthSigma);
        tx.push_back(p.station.measuredDepth);
        tlo.push_back(-sigma);
        thi.push_back(sigma);
        tvalid.push_back(1);
        ex.push_back(p.station.measuredDepth);
        ey.push_back(radToDeg(core::units::wrapPi(p.station.azimuth - *t)));
        truth_.push_back({ex.back(), ey.back(), sigma});
        ++counts_.truthRows;
    }
    addBand(differenceChart, Words::tr("±σ predicted"), tx, tlo, thi, tvalid, {80, 140, 220}, 70);
    addPoints(differenceChart, Words::tr("error against the truth file"), ex, ey, {30, 60, 160},
              vtkPlotPoints::DIAMOND);
    addPoints(differenceChart,
              anyExpected ? Words::tr("out − in, inside ±2σ") : Words::tr("out − in, accepted"), ax,
              ay, {20, 140, 60}, vtkPlotPoints::CIRCLE);
    addPoints(differenceChart,
              anyExpected ? Words::tr("out − in, outside ±2σ") : Words::tr("out − in, outside"), rx,
              ry, {220, 30, 30}, vtkPlotPoints::CIRCLE);
    style(differenceChart, counts_.truthRows == 0   ? Words::tr("Azimuth out − in, deg")
                           : run.comparison.empty() ? Words::tr("Azimuth error, deg")
                                                    : Words::tr("Azimuth error, out − in, deg"));
    differenceChart->SetTitle(run.comparison.empty() && counts_.truthRows == 0
                                  ? Words::tr("No second pass to compare").toStdString()
                                  : "");
}

void AzimuthErrorScene::setHighlight(vtkChartXY* sigmaChart, vtkChartXY* differenceChart,
                                     const std::optional<std::array<double, 2>>& sigmaAt,
                                     const std::optional<std::array<double, 2>>& differenceAt) {
    vtkChartXY* charts[2] = {sigmaChart, differenceChart};
    const std::optional<std::array<double, 2>>* at[2] = {&sigmaAt, &differenceAt};
    for (int k = 0; k < 2; ++k) {
        if (highlight_[k]) {
            charts[k]->RemovePlotInstance(highlight_[k]);
            highlight_[k] = nullptr;
        }
        if (!*at[k])
            continue;
        vtkNew<vtkTable> table;
        chart::addColumn(table, "md", {(**at[k])[0]});
        chart::addColumn(table, "selected", {(**at[k])[1]});
        auto* plot = vtkPlotPoints::SafeDownCast(charts[k]->AddPlot(vtkChart::POINTS));
        plot->SetInputData(table, 0, 1);
        plot->SetColor(255, 191, 0, 255);
        plot->SetMarkerStyle(vtkPlotPoints::DIAMOND);
        plot->SetMarkerSize(18.0f);
        plot->SetWidth(3.0f);
        plot->SetLegendVisibility(false);
        highlight_[k] = plot;
    }
}

}  // namespace apsida::views
