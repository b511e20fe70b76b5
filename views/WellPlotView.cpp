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

#include <optional>

#include "ChartSupport.h"
#include "VtkWidget.h"
#include "core/processing/Processing.h"

namespace apsida::views {

struct WellPlotView::Impl {
    WellProjection projection = WellProjection::Plan;
    vtkNew<vtkContextView> view;
    vtkNew<vtkChartXY> chart;
    vtkNew<vtkContextInteractorStyle> style;
    vtkNew<vtkCallbackCommand> beforeRender, afterRender;
    WellPlotScene scene;
    std::optional<core::ProcessedRun> run;  // a copy: the section azimuth can rebuild alone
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
}

WellPlotView::~WellPlotView() = default;

void WellPlotView::setRun(const core::ProcessedRun& run, const core::RawLog&) {
    impl_->run = run;
    rebuild();
}

void WellPlotView::clear() {
    impl_->run.reset();
    impl_->chart->ClearPlots();
    vtkWidget()->requestRender();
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
    if (!d.run)
        return;
    d.azimuthUsed = d.useDefaultAzimuth ? WellPlotScene::defaultSectionAzimuth(*d.run) : d.azimuth;
    d.scene.build(d.chart, *d.run, d.projection, d.azimuthUsed, d.ellipses);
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
    if (impl_->run)
        resetZoom();
}

}  // namespace apsida::views
