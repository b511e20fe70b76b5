#include "RawLogView.h"

#include <vtkAxis.h>
#include <vtkCallbackCommand.h>
#include <vtkChartMatrix.h>
#include <vtkChartXY.h>
#include <vtkContextInteractorStyle.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>

#include "ChartSupport.h"
#include "VtkWidget.h"
#include "core/processing/Processing.h"

namespace apsida::views {

struct RawLogView::Impl {
    vtkNew<vtkContextView> view;
    vtkNew<vtkChartMatrix> matrix;
    vtkNew<vtkContextInteractorStyle> style;
    vtkNew<vtkCallbackCommand> startRender;
    RawLogScene scene;
    std::array<double, 2> shared{0.0, 1.0};  // the time range all charts show
};

RawLogView::RawLogView(QWidget* parent) : RunView(parent), impl_(std::make_unique<Impl>()) {
    Impl& d = *impl_;
    hostChart(d.view, d.matrix, d.style);
    // Zoom and pan change one chart's axes between frames; before the next frame the other
    // charts take its time range and the curves are decimated again for it.
    d.startRender->SetClientData(this);
    d.startRender->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
        static_cast<RawLogView*>(client)->beforeRender();
    });
    d.view->GetRenderer()->AddObserver(vtkCommand::StartEvent, d.startRender);
}

RawLogView::~RawLogView() = default;

void RawLogView::setRun(const core::ProcessedRun& run, const core::RawLog& log) {
    impl_->scene.build(impl_->matrix, log, run.run.point.segmentation);
    impl_->shared = impl_->scene.fullRange();
    vtkWidget()->requestRender();
}

void RawLogView::clear() {
    impl_->scene.clear();
    vtkWidget()->requestRender();
}

void RawLogView::setTimeRange(double t0, double t1) {
    Impl& d = *impl_;
    d.shared = {t0, t1};
    for (std::size_t k = 0; k < d.scene.chartCount(); ++k)
        d.scene.chart(k)->GetAxis(vtkAxis::BOTTOM)->SetRange(t0, t1);
    vtkWidget()->requestRender();
}

std::array<double, 2> RawLogView::timeRange() const {
    return impl_->shared;
}

const RawLogScene& RawLogView::scene() const {
    return impl_->scene;
}

void RawLogView::beforeRender() {
    Impl& d = *impl_;
    const std::size_t n = d.scene.chartCount();
    if (n == 0)
        return;
    // The chart the user moved is the one whose time axis left the shared range.
    for (std::size_t k = 0; k < n; ++k) {
        vtkAxis* axis = d.scene.chart(k)->GetAxis(vtkAxis::BOTTOM);
        const double lo = axis->GetMinimum(), hi = axis->GetMaximum();
        const double tol = 1e-9 * std::max(1.0, std::abs(d.shared[1] - d.shared[0]));
        if (std::abs(lo - d.shared[0]) > tol || std::abs(hi - d.shared[1]) > tol) {
            d.shared = {lo, hi};
            break;
        }
    }
    for (std::size_t k = 0; k < n; ++k)
        d.scene.chart(k)->GetAxis(vtkAxis::BOTTOM)->SetRange(d.shared[0], d.shared[1]);
    // One bucket per pixel of the plot area's width.
    const int* p1 = d.scene.chart(0)->GetPoint1();
    const int* p2 = d.scene.chart(0)->GetPoint2();
    const int width = p2[0] - p1[0];
    d.scene.update(d.shared[0], d.shared[1], width > 50 ? static_cast<std::size_t>(width) : 1000);
    if (vtkChartXY* depth = d.scene.depthChart())
        chart::labelDownward(depth->GetAxis(vtkAxis::LEFT), 5);
}

}  // namespace apsida::views
