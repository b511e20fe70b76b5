#include "AzimuthErrorView.h"

#include <vtkAxis.h>
#include <vtkChartMatrix.h>
#include <vtkChartXY.h>
#include <vtkContextInteractorStyle.h>
#include <vtkContextView.h>
#include <vtkNew.h>
#include <vtkVector.h>

#include <QCoreApplication>

#include <cmath>
#include <limits>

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
    bool comparisonShown = false;
    std::vector<io::TruthPoint> truth;
};

AzimuthErrorView::AzimuthErrorView(QWidget* parent)
    : RunView(parent), impl_(std::make_unique<Impl>()) {
    Impl& d = *impl_;
    hostChart(d.view, d.matrix, d.style);
    d.matrix->SetGutter(vtkVector2f(30.0f, 40.0f));
    layOut(false);
    // A click on or near a station's σ marker selects it.
    connect(vtkWidget(), &VtkWidget::clicked, this, [this](QPoint at) {
        int best = -1;
        double bestDistance = 14.0;
        for (const auto& p : impl_->scene.stationPoints()) {
            const QPointF q = widgetPointOf(impl_->sigma, p.measuredDepth, p.sigma);
            const double distance = std::hypot(q.x() - at.x(), q.y() - at.y());
            if (distance < bestDistance) {
                bestDistance = distance;
                best = p.station;
            }
        }
        if (best >= 0)
            emit stationPicked(best);
    });
}

void AzimuthErrorView::layOut(bool withComparison) {
    // Row 0 is the bottom of a chart matrix: the differences under σ. Without a second pass the
    // σ chart takes the whole height (an empty vtkChartXY draws nothing, not even its axes).
    Impl& d = *impl_;
    d.matrix->SetSize(vtkVector2i(1, withComparison ? 2 : 1));
    d.sigma = vtkChartXY::SafeDownCast(d.matrix->GetChart(vtkVector2i(0, withComparison ? 1 : 0)));
    d.difference = withComparison ? vtkChartXY::SafeDownCast(d.matrix->GetChart(vtkVector2i(0, 0)))
                                  : d.spare.Get();
    d.comparisonShown = withComparison;
    if (withComparison)
        d.matrix->LinkAll(vtkVector2i(0, 0), vtkAxis::BOTTOM);
}

AzimuthErrorView::~AzimuthErrorView() = default;

void AzimuthErrorView::setRun(const core::ProcessedRun& run, const core::RawLog&) {
    layOut(!run.comparison.empty() || !impl_->truth.empty());
    impl_->scene.build(impl_->sigma, impl_->difference, run, impl_->truth);
    setHighlight(highlight_);  // the build cleared the charts
    vtkWidget()->requestRender();
}

void AzimuthErrorView::clear() {
    impl_->scene.setHighlight(impl_->sigma, impl_->difference, std::nullopt, std::nullopt);
    impl_->sigma->ClearPlots();
    impl_->difference->ClearPlots();
    vtkWidget()->requestRender();
}

void AzimuthErrorView::setHighlight(const Highlight& h) {
    RunView::setHighlight(h);
    Impl& d = *impl_;
    const AzimuthErrorScene& s = d.scene;
    std::optional<std::array<double, 2>> sigmaAt, differenceAt;
    std::optional<double> md;
    if (h.station >= 0) {
        for (const auto& p : s.stationPoints())
            if (p.station == h.station) {
                sigmaAt = {p.measuredDepth, p.sigma};
                md = p.measuredDepth;
            }
    } else if (h.measuredDepth) {
        md = *h.measuredDepth;
        for (const auto& p : s.continuousPoints())
            if (std::abs(p.measuredDepth - *md) < 0.05)
                sigmaAt = {p.measuredDepth, p.value};
    }
    // The in/out difference at the same depth (the nearest row within half a metre).
    if (md) {
        double nearest = 0.5;
        for (const auto& p : s.comparisonPoints())
            if (std::abs(p.measuredDepth - *md) <= nearest) {
                nearest = std::abs(p.measuredDepth - *md);
                differenceAt = {p.measuredDepth, p.value};
            }
    }
    d.scene.setHighlight(d.sigma, d.difference, sigmaAt, differenceAt);
    vtkWidget()->requestRender();
}

bool AzimuthErrorView::highlightShown() const {
    return impl_->scene.highlightShown();
}

const AzimuthErrorScene& AzimuthErrorView::scene() const {
    return impl_->scene;
}

QPointF AzimuthErrorView::widgetPointOf(const vtkChartXY* chart, double md, double value) const {
    auto* c = const_cast<vtkChartXY*>(chart);  // VTK's getters are not const
    const int* p1 = c->GetPoint1();
    const int* p2 = c->GetPoint2();
    vtkAxis* x = c->GetAxis(vtkAxis::BOTTOM);
    vtkAxis* y = c->GetAxis(vtkAxis::LEFT);
    const double spanX = x->GetMaximum() - x->GetMinimum(),
                 spanY = y->GetMaximum() - y->GetMinimum();
    if (!(spanX > 0) || !(spanY > 0) || p2[0] <= p1[0] || p2[1] <= p1[1])
        return {-1.0, -1.0};
    const double sx = p1[0] + (md - x->GetMinimum()) / spanX * (p2[0] - p1[0]);
    const double sy = p1[1] + (value - y->GetMinimum()) / spanY * (p2[1] - p1[1]);
    const qreal ratio = vtkWidget()->devicePixelRatioF();
    return {sx / ratio, vtkWidget()->height() - 1 - sy / ratio};
}

QPointF AzimuthErrorView::stationPosition(int index) const {
    for (const auto& p : impl_->scene.stationPoints())
        if (p.station == index)
            return widgetPointOf(impl_->sigma, p.measuredDepth, p.sigma);
    return {-1.0, -1.0};
}

QString AzimuthErrorView::toolTipAt(QPoint at) const {
    const Impl& d = *impl_;
    const AzimuthErrorScene& s = d.scene;
    const auto number = [](double v, int decimals) { return QString::number(v, 'f', decimals); };
    double bestDistance = 12.0;
    QString text;
    const auto consider = [&](const vtkChartXY* chart, double md, double value, auto words) {
        const QPointF q = widgetPointOf(chart, md, value);
        const double distance = std::hypot(q.x() - at.x(), q.y() - at.y());
        if (q.x() >= 0.0 && distance < bestDistance) {
            bestDistance = distance;
            text = words();
        }
    };
    // The legend's words for the formulas (the scene's, already translated).
    const auto formula = [](core::AzimuthFormula f) {
        const char* source = f == core::AzimuthFormula::Sin  ? "sin"
                             : f == core::AzimuthFormula::Tg ? "tg"
                                                             : "ml";
        return QCoreApplication::translate("apsida::views::AzimuthErrorScene", source);
    };
    for (const auto& p : s.continuousPoints())
        consider(d.sigma, p.measuredDepth, p.value, [&] {
            return tr("Continuous point\nMD %1 m\nazimuth σ %2°")
                .arg(number(p.measuredDepth, 2), number(p.value, 3));
        });
    for (const auto& p : s.stationPoints())
        consider(d.sigma, p.measuredDepth, p.sigma, [&] {
            return p.formula == core::AzimuthFormula::Vertical
                       ? tr("Station %1\nMD %2 m\nvertical: heading σ %3°")
                             .arg(p.station + 1)
                             .arg(number(p.measuredDepth, 2), number(p.sigma, 3))
                       : tr("Station %1\nMD %2 m\nazimuth σ %3°, formula %4")
                             .arg(p.station + 1)
                             .arg(number(p.measuredDepth, 2), number(p.sigma, 3),
                                  formula(p.formula));
        });
    if (d.comparisonShown) {
        for (const auto& p : s.comparisonPoints())
            consider(d.difference, p.measuredDepth, p.value, [&] {
                return (p.expected ? tr("MD %1 m\nazimuth out − in %2°, expected ±%3°")
                                   : tr("MD %1 m\nazimuth out − in %2°, tolerance ±%3°"))
                    .arg(number(p.measuredDepth, 2), number(p.value, 3), number(p.band, 3));
            });
        for (const auto& p : s.truthPoints())
            consider(d.difference, p.measuredDepth, p.value, [&] {
                return tr("MD %1 m\nazimuth error against the truth %2°, σ %3°")
                    .arg(number(p.measuredDepth, 2), number(p.value, 3), number(p.band, 3));
            });
    }
    return text;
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
