#include "WhipstockScene.h"

#include <vtkBrush.h>
#include <vtkContext2D.h>
#include <vtkContextItem.h>
#include <vtkContextScene.h>
#include <vtkObjectFactory.h>
#include <vtkPen.h>
#include <vtkTextProperty.h>

#include <QCoreApplication>
#include <QString>

#include <algorithm>

#include "TextStyle.h"
#include "core/base/Units.h"
#include "core/processing/Processing.h"

namespace apsida::views {

namespace {

using core::units::kDegree;

/// The scene's words, through Qt's translator (apsida_ru.ts, context
/// apsida::views::WhipstockScene).
struct Words {
    Q_DECLARE_TR_FUNCTIONS(apsida::views::WhipstockScene)
};

/// The rose: drawn from the markers each frame, at the scene's current size.
class RoseItem : public vtkContextItem {
  public:
    static RoseItem* New();
    vtkTypeMacro(RoseItem, vtkContextItem)

        bool Paint(vtkContext2D* painter) override;

    std::vector<RoseMarker> markers;
    RoseMode mode = RoseMode::Heading;
    std::optional<double> target;
    int selected = -1;  ///< the station shown as the selection (a ring round its marker)

  protected:
    RoseItem() = default;
};

vtkStandardNewMacro(RoseItem);

void setColour(vtkContext2D* painter, StationQc qc, unsigned char alpha) {
    const auto rgb = TrajectoryScene::colourOf(qc);
    const auto c = [](double v) { return static_cast<unsigned char>(255.0 * v); };
    painter->GetBrush()->SetColor(c(rgb[0]), c(rgb[1]), c(rgb[2]), alpha);
}

void drawText(vtkContext2D* painter, double x, double y, const QString& s, int size, bool bold) {
    vtkTextProperty* p = painter->GetTextProp();
    p->SetFontSize(size);
    p->SetBold(bold);
    text::useFont(p);
    p->SetColor(0.12, 0.12, 0.18);
    p->SetJustificationToCentered();
    p->SetVerticalJustificationToCentered();
    painter->DrawString(static_cast<float>(x), static_cast<float>(y), s.toUtf8().constData());
}

bool RoseItem::Paint(vtkContext2D* painter) {
    const rose::Layout l =
        rose::layoutFor(GetScene()->GetSceneWidth(), GetScene()->GetSceneHeight());
    const auto f = [](double v) { return static_cast<float>(v); };
    const float cx = f(l.centreX), cy = f(l.centreY), r = f(l.radius);

    // Disc, inner rings, degree ticks every 10°, labels every 30°.
    painter->GetPen()->SetColor(60, 60, 70, 255);
    painter->GetPen()->SetWidth(2.0f);
    painter->GetBrush()->SetColor(247, 247, 242, 255);
    painter->DrawEllipse(cx, cy, r, r);
    painter->GetBrush()->SetOpacity(0);
    painter->GetPen()->SetColor(190, 190, 200, 255);
    painter->GetPen()->SetWidth(1.0f);
    for (double ring : {1.0 / 3.0, 2.0 / 3.0})
        painter->DrawEllipse(cx, cy, f(ring * l.radius), f(ring * l.radius));
    painter->GetPen()->SetColor(60, 60, 70, 255);
    for (int deg = 0; deg < 360; deg += 10) {
        const double a = deg * kDegree;
        const auto p0 = rose::at(l, a, deg % 30 == 0 ? 0.9 : 0.95), p1 = rose::at(l, a, 1.0);
        painter->GetPen()->SetWidth(deg % 30 == 0 ? 2.0f : 1.0f);
        painter->DrawLine(f(p0.x), f(p0.y), f(p1.x), f(p1.y));
        if (deg % 30 == 0 && deg % 90 != 0) {
            const auto q = rose::at(l, a, 1.09);
            drawText(painter, q.x, q.y, QString::number(deg), 14, false);
        }
    }
    // N/E/S/W for headings; the high side and its right/low/left for toolfaces.
    const QString heading[] = {Words::tr("N"), Words::tr("E"), Words::tr("S"), Words::tr("W")};
    const QString toolface[] = {Words::tr("HS"), Words::tr("90 R"), Words::tr("LS"),
                                Words::tr("270 L")};
    for (int k = 0; k < 4; ++k) {
        const auto q = rose::at(l, k * 90.0 * kDegree, 1.14);
        drawText(painter, q.x, q.y, mode == RoseMode::Toolface ? toolface[k] : heading[k], 22,
                 true);
    }

    // Each station: its ±σ wedge on its own ring, a spoke, the marker and its number.
    const float half = 0.055f * r;
    for (const auto& m : markers) {
        const double s = std::clamp(m.sigma, 0.5 * kDegree, 179.0 * kDegree);
        const float ring = f(m.ring) * r;
        painter->GetPen()->SetOpacity(0);
        setColour(painter, m.qc, 90);
        painter->DrawWedge(cx, cy, ring + half, std::max(0.0f, ring - half),
                           f(rose::vtkDegrees(m.angle + s)), f(rose::vtkDegrees(m.angle - s)));
        const auto p = rose::at(l, m.angle, m.ring);
        painter->GetPen()->SetColor(60, 60, 70, 160);
        painter->GetPen()->SetWidth(1.0f);
        painter->DrawLine(cx, cy, f(p.x), f(p.y));
        painter->GetPen()->SetColor(30, 30, 30, 255);
        painter->GetPen()->SetWidth(1.5f);
        setColour(painter, m.qc, 255);
        painter->DrawEllipse(f(p.x), f(p.y), 9.0f, 9.0f);
        if (m.station == selected) {  // the window's selection: a ring round the marker
            painter->GetBrush()->SetColor(0, 0, 0, 0);
            painter->GetPen()->SetColor(255, 190, 0, 255);
            painter->GetPen()->SetWidth(4.0f);
            painter->DrawEllipse(f(p.x), f(p.y), 16.0f, 16.0f);
        }
        const auto q = rose::at(l, m.angle + 9.0 * kDegree / m.ring, m.ring);
        drawText(painter, q.x, q.y, QString::number(m.station + 1), 16, true);
    }

    // The target face as a line from the centre through the rim.
    if (target) {
        const auto q = rose::at(l, *target, 1.0);
        painter->GetPen()->SetColor(170, 0, 150, 255);
        painter->GetPen()->SetWidth(4.0f);
        painter->DrawLine(cx, cy, f(q.x), f(q.y));
        const auto t = rose::at(l, *target, 0.5);
        drawText(painter, t.x, t.y + 14.0,
                 Words::tr("target %1").arg(core::units::radToDeg(*target), 0, 'f', 0), 16, true);
    }

    const QString title =
        mode == RoseMode::Toolface
            ? Words::tr("Gravity toolface: high side up, clockwise looking down-hole")
            : Words::tr("Housing-mark heading: north up, clockwise");
    drawText(painter, l.centreX, GetScene()->GetSceneHeight() - 16.0, title, 16, true);
    return true;
}

}  // namespace

struct WhipstockScene::Impl {
    vtkNew<RoseItem> item;
    RoseMode resolved = RoseMode::Heading;
};

WhipstockScene::WhipstockScene() : impl_(std::make_unique<Impl>()) {}
WhipstockScene::~WhipstockScene() = default;

void WhipstockScene::attach(vtkContextScene* scene) {
    scene->AddItem(impl_->item);
}

RoseMode WhipstockScene::resolve(const core::ProcessedRun& run, RoseMode mode) {
    if (mode != RoseMode::Auto)
        return mode;
    std::vector<double> inclinations;
    for (const auto& station : run.run.point.stations)
        if (station.ok && station.result)
            inclinations.push_back(station.result->inclination.value);
    if (inclinations.empty())
        return RoseMode::Heading;
    std::nth_element(inclinations.begin(), inclinations.begin() + inclinations.size() / 2,
                     inclinations.end());
    return inclinations[inclinations.size() / 2] > 5.0 * kDegree ? RoseMode::Toolface
                                                                 : RoseMode::Heading;
}

void WhipstockScene::build(const core::ProcessedRun& run, RoseMode mode) {
    Impl& d = *impl_;
    d.resolved = resolve(run, mode);
    d.item->mode = d.resolved;
    d.item->markers.clear();
    const auto& stations = run.run.point.stations;
    const int n = static_cast<int>(stations.size());
    for (int i = 0; i < n; ++i) {
        const auto& station = stations[static_cast<std::size_t>(i)];
        if (!station.ok || !station.result)
            continue;
        const auto& r = *station.result;
        if (d.resolved == RoseMode::Toolface && !r.toolfaceDefined)
            continue;  // a vertical station has no high side
        const auto& angle = d.resolved == RoseMode::Toolface ? r.housingToolface : r.housingHeading;
        d.item->markers.push_back(
            {i, angle.value, angle.sigma, rose::ringOf(i, n), TrajectoryScene::qcOf(station)});
    }
    d.item->Modified();
}

void WhipstockScene::clear() {
    impl_->item->markers.clear();
    impl_->item->Modified();
}

void WhipstockScene::setSelected(int station) {
    impl_->item->selected = station;
    impl_->item->Modified();
}

int WhipstockScene::selected() const {
    return impl_->item->selected;
}

void WhipstockScene::setTargetFace(std::optional<double> angle) {
    impl_->item->target = angle;
    impl_->item->Modified();
}

RoseMode WhipstockScene::resolvedMode() const {
    return impl_->resolved;
}

const std::vector<RoseMarker>& WhipstockScene::markers() const {
    return impl_->item->markers;
}

}  // namespace apsida::views
