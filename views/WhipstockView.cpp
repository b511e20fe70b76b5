#include "WhipstockView.h"

#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include <cmath>

#include "VtkWidget.h"
#include "core/base/Units.h"
#include "core/processing/Processing.h"

namespace apsida::views {

struct WhipstockView::Impl {
    vtkNew<vtkContextView> view;
    WhipstockScene scene;
    RoseMode mode = RoseMode::Auto;
    std::optional<core::ProcessedRun> run;  // a copy: a mode change rebuilds alone
};

WhipstockView::WhipstockView(QWidget* parent) : RunView(parent), impl_(std::make_unique<Impl>()) {
    Impl& d = *impl_;
    d.view->SetRenderWindow(vtkWidget()->renderWindow());
    d.view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
    d.scene.attach(d.view->GetScene());
    recordText(d.view);
    // A click on or near a station's marker selects it.
    connect(vtkWidget(), &VtkWidget::clicked, this, [this](QPoint at) {
        int best = -1;
        double bestDistance = 16.0;
        for (const auto& m : impl_->scene.markers()) {
            const QPointF p = markerPosition(m.station);
            const double distance = std::hypot(p.x() - at.x(), p.y() - at.y());
            if (distance < bestDistance) {
                bestDistance = distance;
                best = m.station;
            }
        }
        if (best >= 0)
            emit stationPicked(best);
    });
}

WhipstockView::~WhipstockView() = default;

void WhipstockView::setRun(const core::ProcessedRun& run, const core::RawLog&) {
    impl_->run = run;
    impl_->scene.build(run, impl_->mode);
    vtkWidget()->requestRender();
}

void WhipstockView::clear() {
    impl_->run.reset();
    impl_->scene.clear();
    vtkWidget()->requestRender();
}

void WhipstockView::setMode(RoseMode mode) {
    impl_->mode = mode;
    if (impl_->run)
        impl_->scene.build(*impl_->run, mode);
    vtkWidget()->requestRender();
}

void WhipstockView::setHighlight(const Highlight& h) {
    RunView::setHighlight(h);
    impl_->scene.setSelected(h.station);
    vtkWidget()->requestRender();
}

QString WhipstockView::toolTipAt(QPoint at) const {
    const Impl& d = *impl_;
    if (!d.run)
        return {};
    const RoseMarker* best = nullptr;
    double bestDistance = 16.0;
    for (const auto& m : d.scene.markers()) {
        const QPointF p = markerPosition(m.station);
        const double distance = std::hypot(p.x() - at.x(), p.y() - at.y());
        if (distance < bestDistance) {
            bestDistance = distance;
            best = &m;
        }
    }
    const auto& stations = d.run->run.point.stations;
    if (!best || best->station < 0 || static_cast<std::size_t>(best->station) >= stations.size())
        return {};
    const auto& station = stations[static_cast<std::size_t>(best->station)];
    const auto deg = [](double rad, int decimals) {
        return QString::number(core::units::radToDeg(rad), 'f', decimals);
    };
    const QString inclination =
        station.result ? deg(station.result->inclination.value, 2) : QStringLiteral("—");
    const double angle = std::fmod(core::units::radToDeg(best->angle) + 360.0, 360.0);
    return (d.scene.resolvedMode() == RoseMode::Toolface
                ? tr("Station %1\nMD %2 m, inclination %3°\ntoolface %4° ± %5°")
                : tr("Station %1\nMD %2 m, inclination %3°\nheading %4° ± %5°"))
        .arg(best->station + 1)
        .arg(QString::number(station.segment.depth, 'f', 2), inclination,
             QString::number(angle, 'f', 1), deg(best->sigma, 1));
}

RoseMode WhipstockView::mode() const {
    return impl_->mode;
}

RoseMode WhipstockView::resolvedMode() const {
    return impl_->scene.resolvedMode();
}

void WhipstockView::setTargetFace(double degrees) {
    impl_->scene.setTargetFace(core::units::degToRad(degrees));
    vtkWidget()->requestRender();
}

void WhipstockView::clearTargetFace() {
    impl_->scene.setTargetFace(std::nullopt);
    vtkWidget()->requestRender();
}

const WhipstockScene& WhipstockView::scene() const {
    return impl_->scene;
}

QPointF WhipstockView::markerPosition(int index) const {
    const qreal ratio = vtkWidget()->devicePixelRatioF();
    const double w = vtkWidget()->width() * ratio, h = vtkWidget()->height() * ratio;
    const rose::Layout layout = rose::layoutFor(w, h);
    for (const auto& m : impl_->scene.markers()) {
        if (m.station != index)
            continue;
        const rose::Point p = rose::at(layout, m.angle, m.ring);
        return {p.x / ratio, (h - 1 - p.y) / ratio};  // the scene's y is up
    }
    return {-1.0, -1.0};
}

}  // namespace apsida::views
