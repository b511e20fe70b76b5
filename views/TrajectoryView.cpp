#include "TrajectoryView.h"

#include <vtkCallbackCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include <cmath>
#include <limits>
#include <optional>

#include "VtkWidget.h"
#include "WellPath.h"
#include "core/base/Units.h"
#include "core/processing/Processing.h"
#include "text/Numbers.h"

namespace apsida::views {

struct TrajectoryView::Impl {
    vtkNew<vtkRenderer> renderer;
    vtkNew<vtkCallbackCommand> beforeRender;
    TrajectoryScene scene;
    TrajectorySceneSettings settings;
    // A copy of the run, so that a setting can rebuild the scene without the caller.
    std::optional<core::ProcessedRun> run;
    std::shared_ptr<const PlannedPath> plan;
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
    // Before each frame the labels that would collide give way (SceneLabels).
    impl_->beforeRender->SetClientData(this);
    impl_->beforeRender->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
        auto* self = static_cast<TrajectoryView*>(client);
        self->impl_->scene.declutter(self->impl_->renderer);
    });
    impl_->renderer->AddObserver(vtkCommand::StartEvent, impl_->beforeRender);
}

TrajectoryView::~TrajectoryView() = default;

void TrajectoryView::setRun(const core::ProcessedRun& run, const core::RawLog&) {
    impl_->run = run;
    rebuild();
}

void TrajectoryView::clear() {
    impl_->run.reset();
    impl_->scene.clear();
    if (impl_->plan)
        rebuild();
    vtkWidget()->requestRender();
}

void TrajectoryView::setPlan(std::shared_ptr<const PlannedPath> plan) {
    impl_->plan = std::move(plan);
    if (!impl_->run && !impl_->plan)
        impl_->scene.clear();
    rebuild();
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
    if (impl_->run || impl_->plan)
        impl_->scene.build(impl_->renderer, impl_->run ? &*impl_->run : nullptr, impl_->plan.get(),
                           impl_->settings);
    setHighlight(highlight_);
    vtkWidget()->requestRender();
}

void TrajectoryView::setHighlight(const Highlight& h) {
    RunView::setHighlight(h);
    std::optional<std::array<double, 3>> at;
    const auto& stations = impl_->scene.stationPositions();
    if (h.station >= 0 && static_cast<std::size_t>(h.station) < stations.size())
        at = stations[static_cast<std::size_t>(h.station)];
    else if (h.measuredDepth && impl_->run && !impl_->run->trajectory.empty()) {
        const auto p = trajectoryAt(impl_->run->trajectory, *h.measuredDepth);
        at = std::array<double, 3>{p.east, p.north, -p.verticalDepth};
    }
    impl_->scene.setHighlight(at);
    vtkWidget()->requestRender();
}

void TrajectoryView::resetView() {
    impl_->scene.resetCamera();
    vtkWidget()->requestRender();
}

QString TrajectoryView::toolTipAt(QPoint at) const {
    if (!impl_->run)
        return {};
    const auto& points = impl_->scene.pointPositions();
    const qreal ratio = vtkWidget()->devicePixelRatioF();
    const double cx = at.x() * ratio, cy = (vtkWidget()->height() - 1 - at.y()) * ratio;
    int best = -1;
    double bestDistance = 12.0 * ratio;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const auto p = toDisplay(impl_->renderer, points[i]);
        const double distance = std::hypot(p[0] - cx, p[1] - cy);
        if (distance < bestDistance) {
            bestDistance = distance;
            best = static_cast<int>(i);
        }
    }
    if (best < 0)
        return {};
    const core::ProcessedRun& run = *impl_->run;
    const core::TrajectoryPoint& p = run.trajectory[static_cast<std::size_t>(best)];
    const auto deg = [](double rad) { return text::degrees(rad, 2); };
    QString text =
        tr("MD %1 m\ninclination %2°, azimuth %3°\nTVD %4 m, N %5 m, E %6 m")
            .arg(QString::number(p.station.measuredDepth, 'f', 2), deg(p.station.inclination),
                 deg(p.station.azimuth), QString::number(p.verticalDepth, 'f', 2),
                 QString::number(p.north, 'f', 2), QString::number(p.east, 'f', 2));
    const auto& stations = run.run.point.stations;
    for (std::size_t i = 0; i < stations.size(); ++i)
        if (std::abs(stations[i].segment.depth - p.station.measuredDepth) < 0.01)
            text.prepend(tr("Station %1\n").arg(i + 1));
    return text;
}

std::vector<TextBox> TrajectoryView::textBoxes() const {
    return impl_->scene.textBoxes(impl_->renderer, vtkWidget()->devicePixelRatioF());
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
