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

#include <QString>
#include <QTimer>

#include "ChartSupport.h"
#include "VtkWidget.h"
#include "core/processing/Processing.h"

namespace apsida::views {

struct RawLogView::Impl {
    vtkNew<vtkContextView> view;
    vtkNew<vtkChartMatrix> matrix;
    vtkNew<vtkContextInteractorStyle> style;
    vtkNew<vtkCallbackCommand> startRender, endRender;
    std::vector<int> layout;  // every chart's plot corners when the curves were last decimated
    RawLogScene scene;
    std::array<double, 2> shared{0.0, 1.0};       // the time range all charts show
    std::vector<std::array<double, 2>> stations;  // each station's time span [s]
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
    // The decimation (a bucket per pixel) and the value ticks (one per 32 px) are made from the
    // layout of the frame before: when this frame laid the charts out anew, one more frame.
    d.endRender->SetClientData(this);
    d.endRender->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
        auto* self = static_cast<RawLogView*>(client);
        if (self->layout() != self->impl_->layout)
            QTimer::singleShot(0, self->vtkWidget(),
                               [self] { self->vtkWidget()->requestRender(); });
    });
    d.view->GetRenderer()->AddObserver(vtkCommand::EndEvent, d.endRender);
    // A click inside a station's span selects it.
    connect(vtkWidget(), &VtkWidget::clicked, this, [this](QPoint at) {
        const auto t = timeAt(at);
        if (!t)
            return;
        for (std::size_t i = 0; i < impl_->stations.size(); ++i)
            if (*t >= impl_->stations[i][0] && *t <= impl_->stations[i][1]) {
                emit stationPicked(static_cast<int>(i));
                return;
            }
    });
}

RawLogView::~RawLogView() = default;

void RawLogView::setRun(const core::ProcessedRun& run, const core::RawLog& log) {
    impl_->scene.build(impl_->matrix, log, run.run.point.segmentation);
    impl_->shared = impl_->scene.fullRange();
    impl_->stations.clear();
    for (const auto& s : run.run.point.stations)
        impl_->stations.push_back({s.segment.startTime, s.segment.endTime});
    vtkWidget()->requestRender();
}

void RawLogView::showLog(std::shared_ptr<const core::RawLog> log) {
    impl_->scene.setLog(impl_->matrix, std::move(log));
    impl_->shared = impl_->scene.fullRange();
    impl_->stations.clear();
    vtkWidget()->requestRender();
}

void RawLogView::showRun(const core::ProcessedRun& run) {
    impl_->scene.setSegmentation(run.run.point.segmentation);
    impl_->stations.clear();
    for (const auto& s : run.run.point.stations)
        impl_->stations.push_back({s.segment.startTime, s.segment.endTime});
    vtkWidget()->requestRender();
}

void RawLogView::clear() {
    impl_->scene.clear();
    impl_->stations.clear();
    vtkWidget()->requestRender();
}

void RawLogView::setTimeRange(double t0, double t1) {
    Impl& d = *impl_;
    d.shared = {t0, t1};
    for (std::size_t k = 0; k < d.scene.chartCount(); ++k)
        d.scene.chart(k)->GetAxis(vtkAxis::BOTTOM)->SetRange(t0, t1);
    vtkWidget()->requestRender();
}

void RawLogView::setHighlight(const Highlight& h) {
    RunView::setHighlight(h);
    Impl& d = *impl_;
    if (h.station >= 0 && static_cast<std::size_t>(h.station) < d.stations.size()) {
        const auto [t0, t1] = d.stations[static_cast<std::size_t>(h.station)];
        const double margin = std::max(5.0, 0.15 * (t1 - t0));
        setTimeRange(t0 - margin, t1 + margin);
    } else if (h.time) {
        const double half = 0.5 * (d.shared[1] - d.shared[0]);
        setTimeRange(*h.time - half, *h.time + half);
    }
}

void RawLogView::resetView() {
    const auto full = impl_->scene.fullRange();
    setTimeRange(full[0], full[1]);
}

std::optional<double> RawLogView::timeAt(QPoint at) const {
    const Impl& d = *impl_;
    const qreal ratio = vtkWidget()->devicePixelRatioF();
    const double sx = at.x() * ratio, sy = (vtkWidget()->height() - 1 - at.y()) * ratio;
    for (std::size_t k = 0; k < d.scene.chartCount(); ++k) {
        vtkChartXY* chart = d.scene.chart(k);
        const int* p1 = chart->GetPoint1();
        const int* p2 = chart->GetPoint2();
        if (sx < p1[0] || sx > p2[0] || sy < p1[1] || sy > p2[1] || p2[0] <= p1[0])
            continue;
        return d.shared[0] + (sx - p1[0]) / (p2[0] - p1[0]) * (d.shared[1] - d.shared[0]);
    }
    return std::nullopt;
}

QString RawLogView::toolTipAt(QPoint at) const {
    const auto t = timeAt(at);
    if (!t)
        return {};
    const auto i = impl_->scene.sampleAt(*t);
    if (!i)
        return {};
    const RawLogScene& s = impl_->scene;
    const auto v = [&](RawCurve c, int decimals) {
        const double x = s.value(c, *i);
        return std::isfinite(x) ? QString::number(x, 'f', decimals) : QStringLiteral("—");
    };
    QString text = tr("t %1 s, MD %2 m\ngyro %3 °/h, frame %4°\naccel %5, %6, %7 g")
                       .arg(QString::number(s.time(*i), 'f', 2),
                            QString::number(-s.value(RawCurve::Depth, *i), 'f', 2),
                            v(RawCurve::Gyro, 2), v(RawCurve::FrameAngle, 2),
                            v(RawCurve::AccelX, 5), v(RawCurve::AccelY, 5), v(RawCurve::AccelZ, 5));
    if (std::isfinite(s.value(RawCurve::Temperature, *i)))
        text += tr("\ntemperature %1 °C").arg(v(RawCurve::Temperature, 2));
    for (std::size_t k = 0; k < impl_->stations.size(); ++k)
        if (s.time(*i) >= impl_->stations[k][0] && s.time(*i) <= impl_->stations[k][1])
            text += tr("\nstation %1").arg(k + 1);
    return text;
}

std::array<double, 2> RawLogView::timeRange() const {
    return impl_->shared;
}

const RawLogScene& RawLogView::scene() const {
    return impl_->scene;
}

QRectF RawLogView::trackRect(std::size_t k) const {
    if (k >= impl_->scene.chartCount())
        return {};
    const int* p1 = impl_->scene.chart(k)->GetPoint1();
    const int* p2 = impl_->scene.chart(k)->GetPoint2();
    const qreal ratio = vtkWidget()->devicePixelRatioF();
    const double h = vtkWidget()->height();
    return QRectF(QPointF(p1[0] / ratio, h - p2[1] / ratio),
                  QPointF(p2[0] / ratio, h - p1[1] / ratio));
}

const std::vector<std::array<double, 2>>& RawLogView::stationSpans() const {
    return impl_->stations;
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
    d.scene.labelValueAxes();
    d.layout = layout();
}

std::vector<int> RawLogView::layout() const {
    std::vector<int> corners;
    for (std::size_t k = 0; k < impl_->scene.chartCount(); ++k) {
        const int* p1 = impl_->scene.chart(k)->GetPoint1();
        const int* p2 = impl_->scene.chart(k)->GetPoint2();
        corners.insert(corners.end(), {p1[0], p1[1], p2[0], p2[1]});
    }
    return corners;
}

}  // namespace apsida::views
