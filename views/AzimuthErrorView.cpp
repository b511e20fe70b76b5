#include "AzimuthErrorView.h"

#include <vtkAxis.h>
#include <vtkChartMatrix.h>
#include <vtkChartXY.h>
#include <vtkContextInteractorStyle.h>
#include <vtkContextView.h>
#include <vtkNew.h>
#include <vtkVector.h>

#include "VtkWidget.h"
#include "core/processing/Processing.h"

namespace apsida::views {

struct AzimuthErrorView::Impl {
    vtkNew<vtkContextView> view;
    vtkNew<vtkChartMatrix> matrix;
    vtkNew<vtkContextInteractorStyle> style;
    AzimuthErrorScene scene;
    vtkChartXY* sigma = nullptr;       // owned by the matrix
    vtkChartXY* difference = nullptr;  // owned by the matrix, or the spare
    vtkNew<vtkChartXY> spare;          // takes the differences while they are not shown
    std::vector<io::TruthPoint> truth;
};

AzimuthErrorView::AzimuthErrorView(QWidget* parent)
    : RunView(parent), impl_(std::make_unique<Impl>()) {
    Impl& d = *impl_;
    hostChart(d.view, d.matrix, d.style);
    d.matrix->SetGutter(vtkVector2f(30.0f, 40.0f));
    layOut(false);
}

void AzimuthErrorView::layOut(bool withComparison) {
    // Row 0 is the bottom of a chart matrix: the differences under σ. Without a second pass the
    // σ chart takes the whole height (an empty vtkChartXY draws nothing, not even its axes).
    Impl& d = *impl_;
    d.matrix->SetSize(vtkVector2i(1, withComparison ? 2 : 1));
    d.sigma = vtkChartXY::SafeDownCast(d.matrix->GetChart(vtkVector2i(0, withComparison ? 1 : 0)));
    d.difference = withComparison ? vtkChartXY::SafeDownCast(d.matrix->GetChart(vtkVector2i(0, 0)))
                                  : d.spare.Get();
    if (withComparison)
        d.matrix->LinkAll(vtkVector2i(0, 0), vtkAxis::BOTTOM);
}

AzimuthErrorView::~AzimuthErrorView() = default;

void AzimuthErrorView::setRun(const core::ProcessedRun& run, const core::RawLog&) {
    layOut(!run.comparison.empty() || !impl_->truth.empty());
    impl_->scene.build(impl_->sigma, impl_->difference, run, impl_->truth);
    vtkWidget()->requestRender();
}

void AzimuthErrorView::clear() {
    impl_->sigma->ClearPlots();
    impl_->difference->ClearPlots();
    vtkWidget()->requestRender();
}

void AzimuthErrorView::setTruth(std::vector<io::TruthPoint> truth) {
    impl_->truth = std::move(truth);
}

const AzimuthErrorScene::Counts& AzimuthErrorView::counts() const {
    return impl_->scene.counts();
}

void AzimuthErrorView::setMdRange(double from, double to) {
    for (vtkChartXY* chart : {impl_->sigma, impl_->difference}) {
        vtkAxis* md = chart->GetAxis(vtkAxis::BOTTOM);
        md->SetBehavior(vtkAxis::FIXED);
        md->SetRange(from, to);
    }
    vtkWidget()->requestRender();
}

}  // namespace apsida::views
