#include "TrajectoryView.h"

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include <cmath>
#include <limits>
#include <optional>

#include "VtkWidget.h"
#include "core/processing/Processing.h"

namespace apsida::views {

struct TrajectoryView::Impl {
    vtkNew<vtkRenderer> renderer;
    TrajectoryScene scene;
    TrajectorySceneSettings settings;
    // A copy of the run, so that a setting can rebuild the scene without the caller.
    std::optional<core::ProcessedRun> run;
};

namespace {

/// Display position (VTK pixels, y up) of a world point.
std::array<double, 2> toDisplay(vtkRenderer* renderer, const std::array<double, 3>& w) {
    renderer->SetWorldPoint(w[0], w[1], w[2], 1.0);
    renderer->WorldToDisplay();
    const double* p = renderer->GetDisplayPoint();
    return {p[0], p[1]};
}

}  // namespace

TrajectoryView::TrajectoryView(QWidget* parent) : RunView(parent), impl_(std::make_unique<Impl>()) {
    impl_->renderer->SetBackground(0.97, 0.97, 0.98);
    impl_->renderer->SetBackground2(0.82, 0.86, 0.92);
    impl_->renderer->GradientBackgroundOn();
    vtkWidget()->renderWindow()->AddRenderer(impl_->renderer);
    connect(vtkWidget(), &VtkWidget::picked, this,
            [this](vtkRenderer*, std::array<double, 3> world) { onPicked(world); });
}

TrajectoryView::~TrajectoryView() = default;

void TrajectoryView::setRun(const core::ProcessedRun& run, const core::RawLog&) {
    impl_->run = run;
    rebuild();
}

void TrajectoryView::clear() {
    impl_->run.reset();
    impl_->scene.clear();
    vtkWidget()->requestRender();
}

void TrajectoryView::setColourBy(ColourBy colourBy) {
    impl_->settings.colourBy = colourBy;
    rebuild();
}

ColourBy TrajectoryView::colourBy() const {
    return impl_->settings.colourBy;
}

void TrajectoryView::setDoglegPer(int metres) {
    impl_->settings.doglegPer = metres == 30 ? 30 : 10;
    rebuild();
}

void TrajectoryView::setShowEllipses(bool show) {
    if (impl_->settings.ellipses == show)
        return;
    impl_->settings.ellipses = show;
    rebuild();
}

bool TrajectoryView::showEllipses() const {
    return impl_->settings.ellipses;
}

void TrajectoryView::setDepthLabelInterval(double metres) {
    impl_->settings.depthLabelInterval = metres;
    rebuild();
}

const TrajectoryScene& TrajectoryView::scene() const {
    return impl_->scene;
}

void TrajectoryView::rebuild() {
    if (impl_->run)
        impl_->scene.build(impl_->renderer, *impl_->run, impl_->settings);
    vtkWidget()->requestRender();
}

QPointF TrajectoryView::stationOnScreen(int index) const {
    const auto& stations = impl_->scene.stationPositions();
    if (index < 0 || static_cast<std::size_t>(index) >= stations.size())
        return {-1.0, -1.0};
    const auto p = toDisplay(impl_->renderer, stations[static_cast<std::size_t>(index)]);
    const qreal ratio = vtkWidget()->devicePixelRatioF();
    return {p[0] / ratio, vtkWidget()->height() - 1 - p[1] / ratio};
}

void TrajectoryView::onPicked(std::array<double, 3> world) {
    // Nearest station on screen within a few glyph radii of the click (the picker hits the tube
    // or the axes as readily as a sphere, so the world point alone is not enough).
    const auto click = toDisplay(impl_->renderer, world);
    const double reach = 18.0 * vtkWidget()->devicePixelRatioF();
    const auto& stations = impl_->scene.stationPositions();
    int best = -1;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < stations.size(); ++i) {
        const auto p = toDisplay(impl_->renderer, stations[i]);
        const double distance = std::hypot(p[0] - click[0], p[1] - click[1]);
        if (distance < bestDistance) {
            bestDistance = distance;
            best = static_cast<int>(i);
        }
    }
    if (best >= 0 && bestDistance <= reach)
        emit stationPicked(best);
}

}  // namespace apsida::views
