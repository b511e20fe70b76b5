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
#include "PlannedPath.h"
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

/// The plan's colour (violet: apart from the run's blue path and orange ellipses).
constexpr std::array<double, 3> kPlannedColour{0.55, 0.2, 0.75};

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
    build(chart, &run, nullptr, projection, sectionAzimuth, ellipses);
}

double WellPlotScene::defaultSectionAzimuth(const PlannedPath& plan) {
    if (plan.trajectory.empty() || plan.trajectory.back().displacement() < 1e-6)
        return 0.0;
    return plan.trajectory.back().displacementAzimuth();
}

void WellPlotScene::build(vtkChartXY* chart, const core::ProcessedRun* run, const PlannedPath* plan,
                          WellProjection projection, double sectionAzimuth, bool ellipses) {
    chart->ClearPlots();
    highlight_ = nullptr;
    projection_ = projection;
    azimuth_ = sectionAzimuth;
    stations_.clear();
    points_.clear();
    plannedOutlines_.clear();
    plannedCentres_.clear();
    plannedLabel_.clear();
    bounds_ = {0, 1, 0, 1};
    ellipseCount_ = 0;
    exaggeration_ = 1.0;
    if (run && run->trajectory.empty())
        run = nullptr;
    if (plan && plan->trajectory.empty())
        plan = nullptr;
    if (!run && !plan)
        return;

    bool first = true;
    const auto extend = [&](double x, double y) {
        if (first)
            bounds_ = {std::min(0.0, x), std::max(0.0, x), std::min(0.0, y), std::max(0.0, y)};
        first = false;
        bounds_[0] = std::min(bounds_[0], x);
        bounds_[1] = std::max(bounds_[1], x);
        bounds_[2] = std::min(bounds_[2], y);
        bounds_[3] = std::max(bounds_[3], y);
    };
    const auto pathOf = [&](const std::vector<core::TrajectoryPoint>& t, std::vector<double>& x,
                            std::vector<double>& y) {
        const double span = t.back().station.measuredDepth - t.front().station.measuredDepth;
        for (const auto& p : densePath(t, std::max(1.0, span / 400.0)).points) {
            const Projected q = project(p, projection, sectionAzimuth);
            x.push_back(q.x);
            y.push_back(q.y);
            extend(q.x, q.y);
        }
    };
    // One line plot of segment pairs (PolyLine off) for a set of outlines.
    const auto outlines = [&](const std::vector<std::vector<std::array<double, 2>>>& all,
                              const QString& name, const std::array<double, 3>& rgb, bool dashed) {
        std::vector<double> ex, ey;
        for (const auto& outline : all)
            for (std::size_t j = 0; j < outline.size(); ++j) {
                const auto& a = outline[j];
                const auto& b = outline[(j + 1) % outline.size()];
                ex.insert(ex.end(), {a[0], b[0]});
                ey.insert(ey.end(), {a[1], b[1]});
                extend(a[0], a[1]);
            }
        addSeries(chart, vtkChart::LINE, name, ex, ey, rgb, 1.5f, 0);
        if (vtkPlotLine* line = ex.empty()
                                    ? nullptr
                                    : vtkPlotLine::SafeDownCast(chart->GetPlot(
                                          static_cast<vtkIdType>(chart->GetNumberOfPlots()) - 1))) {
            line->PolyLineOff();
            if (dashed)
                line->GetPen()->SetLineType(vtkPen::DASH_LINE);
        }
    };
    const auto outlineOf = [&](const core::TrajectoryPoint& p, const Eigen::Matrix3d& c, double k) {
        return projection == WellProjection::Plan ? planOutline(p, c, k)
                                                  : sectionOutline(p, c, sectionAzimuth, k);
    };

    std::vector<double> x, y, px, py;
    if (run)
        pathOf(run->trajectory, x, y);
    if (plan)
        pathOf(plan->trajectory, px, py);
    const bool runEllipses =
        ellipses && run && run->positionCovariance.size() == run->trajectory.size();
    const bool planEllipses = ellipses && plan && !plan->points.empty();
    if (runEllipses || planEllipses)
        exaggeration_ = sharedExaggeration(run, planEllipses ? plan : nullptr);
    const double k = core::kEllipseScale95 * exaggeration_;

    // The plan first, under the run: its ellipses, then its path dashed.
    if (planEllipses) {
        for (std::size_t i = 0; i < plan->points.size(); ++i) {
            plannedOutlines_.push_back(outlineOf(plan->points[i], plan->covariance[i], k));
            const Projected c = project(plan->points[i], projection, sectionAzimuth);
            plannedCentres_.push_back({c.x, c.y});
        }
        plannedLabel_ = exaggeration_ > 1.0
                            ? Words::tr("planned, predicted 95 % x%1").arg(exaggeration_, 0, 'f', 0)
                            : Words::tr("planned, predicted 95 %");
        // Solid (a dash pattern restarts on each of an outline's short segments); the colour and
        // the dashed path tell them from the run's.
        outlines(plannedOutlines_, plannedLabel_, kPlannedColour, false);
    }
    if (plan) {
        addSeries(chart, vtkChart::LINE, Words::tr("planned path"), px, py, kPlannedColour, 2.0f,
                  0);
        if (vtkPlot* line = chart->GetPlot(static_cast<vtkIdType>(chart->GetNumberOfPlots()) - 1))
            line->GetPen()->SetLineType(vtkPen::DASH_LINE);
    }
    if (!run) {
        addSeries(chart, vtkChart::POINTS, Words::tr("wellhead"), {0.0}, {0.0}, {0.1, 0.1, 0.1},
                  3.0f, vtkPlotPoints::PLUS);
    } else {
        const auto& t = run->trajectory;
        // The run's ellipses under its path.
        if (runEllipses) {
            std::vector<std::vector<std::array<double, 2>>> all;
            for (std::size_t i : ellipsePoints(run->run.survey)) {
                all.push_back(outlineOf(t[i], run->positionCovariance[i], k));
                ++ellipseCount_;
            }
            outlines(all,
                     exaggeration_ > 1.0
                         ? Words::tr("95 % ellipse x%1").arg(exaggeration_, 0, 'f', 0)
                         : Words::tr("95 % ellipse"),
                     {0.93, 0.5, 0.1}, false);
        }
        addSeries(chart, vtkChart::LINE, Words::tr("path"), x, y, {0.15, 0.3, 0.7}, 3.0f, 0);
        for (const auto& p : t) {
            const Projected q = project(p, projection, sectionAzimuth);
            points_.push_back({q.x, q.y});
        }
        for (const auto& station : run->run.point.stations) {
            const Projected q =
                project(trajectoryAt(t, station.segment.depth), projection, sectionAzimuth);
            stations_.push_back({q.x, q.y});
        }

        // Stations by QC state, one series each so that the legend explains the colours.
        const StationQc states[] = {StationQc::Ok, StationQc::Flagged, StationQc::Rejected};
        const QString names[] = {Words::tr("station"), Words::tr("flagged"), Words::tr("rejected")};
        for (int q = 0; q < 3; ++q) {
            std::vector<double> sx, sy;
            for (std::size_t i = 0; i < stations_.size(); ++i) {
                if (TrajectoryScene::qcOf(run->run.point.stations[i]) != states[q])
                    continue;
                sx.push_back(stations_[i][0]);
                sy.push_back(stations_[i][1]);
            }
            addSeries(chart, vtkChart::POINTS, names[q], sx, sy,
                      TrajectoryScene::colourOf(states[q]), 2.0f, vtkPlotPoints::CIRCLE);
        }
        addSeries(chart, vtkChart::POINTS, Words::tr("wellhead"), {0.0}, {0.0}, {0.1, 0.1, 0.1},
                  3.0f, vtkPlotPoints::PLUS);
    }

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
