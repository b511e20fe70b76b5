#include "WellPlotScene.h"

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotLine.h>
#include <vtkPlotPoints.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <QCoreApplication>
#include <QString>

#include <algorithm>
#include <cmath>
#include <vector>

#include "ChartSupport.h"
#include "TextStyle.h"
#include "TrajectoryScene.h"
#include "UncertaintyGeometry.h"
#include "WellPath.h"
#include "core/base/Units.h"
#include "core/processing/Processing.h"
#include "core/uncertainty/ErrorEllipse.h"

namespace apsida::views {

namespace {

/// The scene's words, through Qt's translator (apsida_ru.ts, context apsida::views::WellPlotScene).
struct Words {
    Q_DECLARE_TR_FUNCTIONS(apsida::views::WellPlotScene)
};

struct Projected {
    double x, y;
};

Projected project(const core::TrajectoryPoint& p, WellProjection projection, double azimuth) {
    if (projection == WellProjection::Plan)
        return {p.east, p.north};
    // The horizontal displacement's component along the section azimuth.
    return {p.north * std::cos(azimuth) + p.east * std::sin(azimuth), -p.verticalDepth};
}

void addSeries(vtkChartXY* chart, int type, const QString& label, const std::vector<double>& x,
               const std::vector<double>& y, const std::array<double, 3>& rgb, float width,
               int marker) {
    if (x.empty())
        return;
    vtkNew<vtkTable> table;
    chart::addColumn(table, "x", x);
    chart::addColumn(table, "y", y);
    vtkPlot* plot = chart->AddPlot(type);
    plot->SetInputData(table, 0, 1);
    plot->SetLabel(label.toStdString());  // the legend's text (UTF-8)
    plot->SetColor(static_cast<unsigned char>(255 * rgb[0]),
                   static_cast<unsigned char>(255 * rgb[1]),
                   static_cast<unsigned char>(255 * rgb[2]), 255);
    plot->SetWidth(width);
    if (auto* points = vtkPlotPoints::SafeDownCast(plot)) {
        points->SetMarkerStyle(marker);
        points->SetMarkerSize(10.0f);
    }
}

}  // namespace

std::array<double, 2> WellPlotScene::at(const core::ProcessedRun& run, double md) const {
    if (run.trajectory.empty())
        return {0.0, 0.0};
    const Projected q = project(trajectoryAt(run.trajectory, md), projection_, azimuth_);
    return {q.x, q.y};
}

void WellPlotScene::setHighlight(vtkChartXY* chart,
                                 const std::optional<std::array<double, 2>>& at) {
    if (highlight_) {
        chart->RemovePlotInstance(highlight_);
        highlight_ = nullptr;
    }
    if (!at)
        return;
    addSeries(chart, vtkChart::POINTS, Words::tr("selected"), {(*at)[0]}, {(*at)[1]},
              {1.0, 0.75, 0.0}, 3.0f, vtkPlotPoints::DIAMOND);
    highlight_ = chart->GetPlot(chart->GetNumberOfPlots() - 1);
    if (auto* points = vtkPlotPoints::SafeDownCast(highlight_))
        points->SetMarkerSize(18.0f);
}

double WellPlotScene::defaultSectionAzimuth(const core::ProcessedRun& run) {
    if (run.trajectory.empty() || run.trajectory.back().displacement() < 1e-6)
        return 0.0;
    return run.trajectory.back().displacementAzimuth();
}

void WellPlotScene::build(vtkChartXY* chart, const core::ProcessedRun& run,
                          WellProjection projection, double sectionAzimuth, bool ellipses) {
    chart->ClearPlots();
    highlight_ = nullptr;
    projection_ = projection;
    azimuth_ = sectionAzimuth;
    stations_.clear();
    points_.clear();
    const auto& t = run.trajectory;
    bounds_ = {0, 1, 0, 1};
    ellipseCount_ = 0;
    exaggeration_ = 1.0;
    if (t.empty())
        return;

    std::vector<double> x, y;
    const double span = t.back().station.measuredDepth - t.front().station.measuredDepth;
    for (const auto& p : densePath(t, std::max(1.0, span / 400.0)).points) {
        const Projected q = project(p, projection, sectionAzimuth);
        x.push_back(q.x);
        y.push_back(q.y);
    }
    bounds_ = {std::min(0.0, *std::min_element(x.begin(), x.end())),
               std::max(0.0, *std::max_element(x.begin(), x.end())),
               std::min(0.0, *std::min_element(y.begin(), y.end())),
               std::max(0.0, *std::max_element(y.begin(), y.end()))};
    // The ellipses first, under the path: one line plot of segment pairs (PolyLine off).
    if (ellipses && run.positionCovariance.size() == t.size()) {
        std::vector<double> ex, ey;
        exaggeration_ = runExaggeration(run);
        const double k = core::kEllipseScale95 * exaggeration_;
        for (std::size_t i : ellipsePoints(run.run.survey)) {
            const auto outline =
                projection == WellProjection::Plan
                    ? planOutline(t[i], run.positionCovariance[i], k)
                    : sectionOutline(t[i], run.positionCovariance[i], sectionAzimuth, k);
            for (std::size_t j = 0; j < outline.size(); ++j) {
                const auto& a = outline[j];
                const auto& b = outline[(j + 1) % outline.size()];
                ex.insert(ex.end(), {a[0], b[0]});
                ey.insert(ey.end(), {a[1], b[1]});
                bounds_[0] = std::min(bounds_[0], a[0]);
                bounds_[1] = std::max(bounds_[1], a[0]);
                bounds_[2] = std::min(bounds_[2], a[1]);
                bounds_[3] = std::max(bounds_[3], a[1]);
            }
            ++ellipseCount_;
        }
        const QString name = exaggeration_ > 1.0
                                 ? Words::tr("95 % ellipse x%1").arg(exaggeration_, 0, 'f', 0)
                                 : Words::tr("95 % ellipse");
        addSeries(chart, vtkChart::LINE, name, ex, ey, {0.93, 0.5, 0.1}, 1.5f, 0);
        if (vtkPlotLine* line = ex.empty()
                                    ? nullptr
                                    : vtkPlotLine::SafeDownCast(chart->GetPlot(
                                          static_cast<vtkIdType>(chart->GetNumberOfPlots()) - 1)))
            line->PolyLineOff();
    }
    addSeries(chart, vtkChart::LINE, Words::tr("path"), x, y, {0.15, 0.3, 0.7}, 3.0f, 0);
    for (const auto& p : t) {
        const Projected q = project(p, projection, sectionAzimuth);
        points_.push_back({q.x, q.y});
    }
    for (const auto& station : run.run.point.stations) {
        const Projected q =
            project(trajectoryAt(t, station.segment.depth), projection, sectionAzimuth);
        stations_.push_back({q.x, q.y});
    }

    // Stations by QC state, one series each so that the legend explains the colours.
    const StationQc states[] = {StationQc::Ok, StationQc::Flagged, StationQc::Rejected};
    const QString names[] = {Words::tr("station"), Words::tr("flagged"), Words::tr("rejected")};
    for (int k = 0; k < 3; ++k) {
        std::vector<double> sx, sy;
        for (const auto& station : run.run.point.stations) {
            if (TrajectoryScene::qcOf(station) != states[k])
                continue;
            const Projected q =
                project(trajectoryAt(t, station.segment.depth), projection, sectionAzimuth);
            sx.push_back(q.x);
            sy.push_back(q.y);
        }
        addSeries(chart, vtkChart::POINTS, names[k], sx, sy, TrajectoryScene::colourOf(states[k]),
                  2.0f, vtkPlotPoints::CIRCLE);
    }
    addSeries(chart, vtkChart::POINTS, Words::tr("wellhead"), {0.0}, {0.0}, {0.1, 0.1, 0.1}, 3.0f,
              vtkPlotPoints::PLUS);

    vtkAxis* bottom = chart->GetAxis(vtkAxis::BOTTOM);
    vtkAxis* left = chart->GetAxis(vtkAxis::LEFT);
    if (projection == WellProjection::Plan) {
        bottom->SetTitle(Words::tr("East, m").toStdString());
        left->SetTitle(Words::tr("North, m").toStdString());
        left->SetCustomTickPositions(nullptr);
    } else {
        bottom->SetTitle(Words::tr("Displacement along %1 deg, m")
                             .arg(core::units::radToDeg(sectionAzimuth), 0, 'f', 1)
                             .toStdString());
        left->SetTitle(Words::tr("TVD, m").toStdString());
    }
    for (vtkAxis* axis : {bottom, left}) {
        axis->GetTitleProperties()->SetFontSize(14);
        axis->GetLabelProperties()->SetFontSize(12);
    }
    chart->SetShowLegend(true);
    chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
    chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
    text::useFont(chart);
}

}  // namespace apsida::views
