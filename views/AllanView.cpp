#include "AllanView.h"

#include <vtkChartXY.h>
#include <vtkContextInteractorStyle.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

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
    d.view->SetRenderWindow(vtkWidget()->renderWindow());
    d.view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
    d.view->GetScene()->AddItem(d.chart);
    d.style->SetScene(d.view->GetScene());
    vtkWidget()->setInteractorStyle(d.style);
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
