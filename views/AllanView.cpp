#include "AllanView.h"

#include <vtkChartXY.h>
#include <vtkContextInteractorStyle.h>
#include <vtkContextView.h>
#include <vtkNew.h>

#include "VtkWidget.h"
#include "io/StaticRecordAnalysis.h"

namespace apsida::views {

struct AllanView::Impl {
    vtkNew<vtkContextView> view;
    vtkNew<vtkChartXY> chart;
    vtkNew<vtkContextInteractorStyle> style;
    AllanScene scene;
};

AllanView::AllanView(QWidget* parent) : VtkView(parent), impl_(std::make_unique<Impl>()) {
    Impl& d = *impl_;
    hostChart(d.view, d.chart, d.style);
}

AllanView::~AllanView() = default;

void AllanView::setAnalysis(const io::StaticRecordAnalysis& analysis) {
    impl_->scene.build(impl_->chart, analysis);
    vtkWidget()->requestRender();
}

void AllanView::clear() {
    impl_->scene.clear(impl_->chart);
    vtkWidget()->requestRender();
}

const AllanScene::Counts& AllanView::counts() const {
    return impl_->scene.counts();
}

}  // namespace apsida::views
