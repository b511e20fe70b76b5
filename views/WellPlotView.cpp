#include "WellPlotView.h"

#include <vtkAxis.h>
#include <vtkCallbackCommand.h>
#include <vtkChartXY.h>
#include <vtkContextInteractorStyle.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkRenderer.h>
#include <QTimer>

#include <cmath>
#include <limits>
#include <optional>

#include "ChartSupport.h"
#include "PlannedPath.h"
#include "VtkWidget.h"
#include "core/base/Units.h"
#include "core/processing/Processing.h"
#include "text/Numbers.h"

namespace apsida::views {

struct WellPlotView::Impl {
    WellProjection projection = WellProjection::Plan;
    vtkNew<vtkContextView> view;
    vtkNew<vtkChartXY> chart;
    vtkNew<vtkContextInteractorStyle> style;
    vtkNew<vtkCallbackCommand> beforeRender, afterRender;
    WellPlotScene scene;
    std::optional<core::ProcessedRun> run;  // a copy: the section azimuth can rebuild alone
    std::shared_ptr<const PlannedPath> plan;
    double azimuth = 0.0;
    bool useDefaultAzimuth = true;
    double azimuthUsed = 0.0;
    bool needsScale = false;  // true scale needs the plot area of a laid-out frame
    bool ellipses = true;
};

WellPlotView::WellPlotView(WellProjection projection, QWidget* parent)
    : RunView(parent), impl_(std::make_unique<Impl>()) {
    Impl& d = *impl_;
    d.projection = projection;
    hostChart(d.view, d.chart, d.style);

    // Before each frame: depth labels for the range the user zoomed to.
    d.beforeRender->SetClientData(this);
    d.beforeRender->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
        Impl& s = *static_cast<WellPlotView*>(client)->impl_;
        if (s.projection == WellProjection::Section)
            chart::labelDownward(s.chart->GetAxis(vtkAxis::LEFT));
    });
    d.view->GetRenderer()->AddObserver(vtkCommand::StartEvent, d.beforeRender);
    // After a frame: the plot area is known, so true scale can be set and drawn again.
    d.afterRender->SetClientData(this);
    d.afterRender->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
        auto* self = static_cast<WellPlotView*>(client);
        Impl& s = *self->impl_;
        const int* p1 = s.chart->GetPoint1();
        const int* p2 = s.chart->GetPoint2();
        if (!s.needsScale || p2[0] - p1[0] < 10 || p2[1] - p1[1] < 10)
            return;
        s.needsScale = false;
        const auto& b = s.scene.bounds();
        chart::equalScale(s.chart, b[0], b[1], b[2], b[3]);
        QTimer::singleShot(0, self->vtkWidget(), [self] { self->vtkWidget()->requestRender(); });
    });
    d.view->GetRenderer()->AddObserver(vtkCommand::EndEvent, d.afterRender);
    // A click near a station selects it.
    connect(vtkWidget(), &VtkWidget::clicked, this, [this](QPoint at) {
        const auto& stations = impl_->scene.stationPoints();
        int best = -1;
        double bestDistance = 14.0;
        for (std::size_t i = 0; i < stations.size(); ++i) {
            const QPointF p = widgetPointOf(stations[i]);
            const double distance = std::hypot(p.x() - at.x(), p.y() - at.y());
            if (distance < bestDistance) {
                bestDistance = distance;
                best = static_cast<int>(i);
            }
        }
        if (best >= 0)
            emit stationPicked(best);
    });
}

std::array<double, 2> WellPlotView::plotPointAt(QPoint at) const {
    const Impl& d = *impl_;
    const int* p1 = d.chart->GetPoint1();
    const int* p2 = d.chart->GetPoint2();
    vtkAxis* x = d.chart->GetAxis(vtkAxis::BOTTOM);
    vtkAxis* y = d.chart->GetAxis(vtkAxis::LEFT);
    const qreal ratio = vtkWidget()->devicePixelRatioF();
    const double sx = at.x() * ratio, sy = (vtkWidget()->height() - 1 - at.y()) * ratio;
    const double w = std::max(1, p2[0] - p1[0]), h = std::max(1, p2[1] - p1[1]);
    return {x->GetMinimum() + (sx - p1[0]) / w * (x->GetMaximum() - x->GetMinimum()),
            y->GetMinimum() + (sy - p1[1]) / h * (y->GetMaximum() - y->GetMinimum())};
}

QPointF WellPlotView::widgetPointOf(const std::array<double, 2>& plot) const {
    const Impl& d = *impl_;
    const int* p1 = d.chart->GetPoint1();
    const int* p2 = d.chart->GetPoint2();
    vtkAxis* x = d.chart->GetAxis(vtkAxis::BOTTOM);
    vtkAxis* y = d.chart->GetAxis(vtkAxis::LEFT);
    const double spanX = x->GetMaximum() - x->GetMinimum(),
                 spanY = y->GetMaximum() - y->GetMinimum();
    if (!(spanX > 0) || !(spanY > 0))
        return {-1.0, -1.0};
    const double sx = p1[0] + (plot[0] - x->GetMinimum()) / spanX * (p2[0] - p1[0]);
    const double sy = p1[1] + (plot[1] - y->GetMinimum()) / spanY * (p2[1] - p1[1]);
    const qreal ratio = vtkWidget()->devicePixelRatioF();
    return {sx / ratio, vtkWidget()->height() - 1 - sy / ratio};
}

void WellPlotView::setHighlight(const Highlight& h) {
    RunView::setHighlight(h);
    Impl& d = *impl_;
    std::optional<std::array<double, 2>> at;
    const auto& stations = d.scene.stationPoints();
    if (h.station >= 0 && static_cast<std::size_t>(h.station) < stations.size())
        at = stations[static_cast<std::size_t>(h.station)];
    else if (h.measuredDepth && d.run)
        at = d.scene.at(*d.run, *h.measuredDepth);
    d.scene.setHighlight(d.chart, at);
    vtkWidget()->requestRender();
}

QString WellPlotView::toolTipAt(QPoint at) const {
    const Impl& d = *impl_;
    if (!d.run)
        return {};
    const auto& points = d.scene.trajectoryPoints();
    int best = -1;
    double bestDistance = 12.0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const QPointF p = widgetPointOf(points[i]);
        const double distance = std::hypot(p.x() - at.x(), p.y() - at.y());
        if (distance < bestDistance) {
            bestDistance = distance;
            best = static_cast<int>(i);
        }
    }
    if (best < 0)
        return {};
    const core::TrajectoryPoint& p = d.run->trajectory[static_cast<std::size_t>(best)];
    const auto deg = [](double rad) { return text::degrees(rad, 2); };
    QString text =
        tr("MD %1 m\ninclination %2°, azimuth %3°\nTVD %4 m, N %5 m, E %6 m")
            .arg(QString::number(p.station.measuredDepth, 'f', 2), deg(p.station.inclination),
                 deg(p.station.azimuth), QString::number(p.verticalDepth, 'f', 2),
                 QString::number(p.north, 'f', 2), QString::number(p.east, 'f', 2));
    const auto& stations = d.run->run.point.stations;
    for (std::size_t i = 0; i < stations.size(); ++i)
        if (std::abs(stations[i].segment.depth - p.station.measuredDepth) < 0.01)
            text.prepend(tr("Station %1\n").arg(i + 1));
    return text;
}

WellPlotView::~WellPlotView() = default;

void WellPlotView::setRun(const core::ProcessedRun& run, const core::RawLog&) {
    impl_->run = run;
    rebuild();
}

void WellPlotView::clear() {
    impl_->run.reset();
    impl_->scene.setHighlight(impl_->chart, std::nullopt);
    if (impl_->plan)
        rebuild();
    else
        impl_->scene.build(impl_->chart, nullptr, nullptr, impl_->projection, 0.0, false);
    vtkWidget()->requestRender();
}

void WellPlotView::setPlan(std::shared_ptr<const PlannedPath> plan) {
    impl_->plan = std::move(plan);
    if (impl_->run || impl_->plan) {
        rebuild();
    } else {
        // Nothing to draw: the scene forgets what it drew (build with neither clears the chart).
        impl_->scene.build(impl_->chart, nullptr, nullptr, impl_->projection, 0.0, false);
        vtkWidget()->requestRender();
    }
}

void WellPlotView::resetZoom() {
    impl_->needsScale = true;
    const auto& b = impl_->scene.bounds();
    chart::equalScale(impl_->chart, b[0], b[1], b[2], b[3]);
    vtkWidget()->requestRender();
}

void WellPlotView::setShowEllipses(bool show) {
    if (impl_->ellipses == show)
        return;
    impl_->ellipses = show;
    rebuild();
}

bool WellPlotView::showEllipses() const {
    return impl_->ellipses;
}

const WellPlotScene& WellPlotView::scene() const {
    return impl_->scene;
}

void WellPlotView::setAzimuthForBuild(double azimuth, bool useDefault) {
    impl_->azimuth = azimuth;
    impl_->useDefaultAzimuth = useDefault;
}

double WellPlotView::azimuthUsed() const {
    return impl_->azimuthUsed;
}

void WellPlotView::rebuild() {
    Impl& d = *impl_;
    if (!d.run && !d.plan)
        return;
    d.azimuthUsed = !d.useDefaultAzimuth ? d.azimuth
                    : d.run              ? WellPlotScene::defaultSectionAzimuth(*d.run)
                                         : WellPlotScene::defaultSectionAzimuth(*d.plan);
    d.scene.build(d.chart, d.run ? &*d.run : nullptr, d.plan.get(), d.projection, d.azimuthUsed,
                  d.ellipses);
    setHighlight(highlight_);
    resetZoom();
}

void WellPlotView::beforeGrab() {
    // renderImage's first frame laid the chart out; set true scale for that layout now.
    const auto& b = impl_->scene.bounds();
    chart::equalScale(impl_->chart, b[0], b[1], b[2], b[3]);
    impl_->needsScale = false;
}

void WellPlotView::resizeEvent(QResizeEvent* event) {
    RunView::resizeEvent(event);
    if (impl_->run || impl_->plan)
        resetZoom();
}

}  // namespace apsida::views
