#include "SceneLabels.h"

#include <vtkCoordinate.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkStdString.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTextRenderer.h>

#include <algorithm>
#include <numeric>

#include "TextStyle.h"

namespace apsida::views {

namespace {

struct Box {
    double x0, x1, y0, y1;  // display pixels, y up
    [[nodiscard]] bool overlaps(const Box& o, double gap) const {
        return x0 < o.x1 + gap && o.x0 < x1 + gap && y0 < o.y1 + gap && o.y0 < y1 + gap;
    }
};

}  // namespace

struct SceneLabels::Impl {
    struct Label {
        vtkSmartPointer<vtkTextActor> actor;
        vtkSmartPointer<vtkCoordinate> anchor;
        Priority priority;
        QString text;
        bool shown = true;
    };
    struct Obstacle {
        std::array<double, 4> normalized;
        QString name;
    };
    std::vector<Label> labels;
    std::vector<Obstacle> obstacles;

    /// The text's box where it is drawn this frame: its anchor (the world point through the
    /// camera, plus the offset) and the rendered string's extent around it with the property's
    /// justification (vtkTextRenderer: the same measure the actor renders with).
    static Box boxOf(vtkTextActor* actor, vtkRenderer* renderer) {
        const int* at = actor->GetPositionCoordinate()->GetComputedViewportValue(renderer);
        int b[4] = {0, 0, 0, 0};
        const int dpi = renderer->GetRenderWindow() ? renderer->GetRenderWindow()->GetDPI() : 72;
        vtkTextRenderer* text = vtkTextRenderer::GetInstance();
        if (!text || !text->GetBoundingBox(actor->GetTextProperty(),
                                           vtkStdString(actor->GetInput()), b, dpi))
            return {0, 0, 0, 0};
        return {static_cast<double>(at[0] + b[0]), static_cast<double>(at[0] + b[1] + 1),
                static_cast<double>(at[1] + b[2]), static_cast<double>(at[1] + b[3] + 1)};
    }
    static Box boxOf(const std::array<double, 4>& n, vtkRenderer* renderer) {
        const int* size = renderer->GetSize();
        return {n[0] * size[0], n[2] * size[0], n[1] * size[1], n[3] * size[1]};
    }
};

SceneLabels::SceneLabels() : impl_(std::make_unique<Impl>()) {}
SceneLabels::~SceneLabels() = default;

vtkProp* SceneLabels::add(const std::array<double, 3>& world, const QString& text, int fontSize,
                          Priority priority, std::array<int, 2> offset, std::array<double, 3> rgb) {
    Impl::Label l;
    l.anchor = vtkSmartPointer<vtkCoordinate>::New();
    l.anchor->SetCoordinateSystemToWorld();
    l.anchor->SetValue(world[0], world[1], world[2]);
    l.actor = vtkSmartPointer<vtkTextActor>::New();
    l.actor->SetInput(text.toUtf8().constData());
    l.actor->GetPositionCoordinate()->SetCoordinateSystemToDisplay();
    l.actor->GetPositionCoordinate()->SetReferenceCoordinate(l.anchor);
    l.actor->GetPositionCoordinate()->SetValue(offset[0], offset[1]);
    vtkTextProperty* p = l.actor->GetTextProperty();
    p->SetFontSize(fontSize);
    p->SetColor(rgb[0], rgb[1], rgb[2]);
    p->SetVerticalJustificationToCentered();
    if (offset[0] > 0)
        p->SetJustificationToLeft();
    else if (offset[0] < 0)
        p->SetJustificationToRight();
    else
        p->SetJustificationToCentered();
    p->SetBold(priority == Title);
    text::useFont(p);
    l.priority = priority;
    l.text = text;
    impl_->labels.push_back(l);
    return impl_->labels.back().actor;
}

vtkProp* SceneLabels::addFixed(const std::array<double, 2>& normalized, const QString& text,
                               int fontSize, std::array<double, 3> rgb) {
    Impl::Label l;
    l.actor = vtkSmartPointer<vtkTextActor>::New();
    l.actor->SetInput(text.toUtf8().constData());
    l.actor->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    l.actor->GetPositionCoordinate()->SetValue(normalized[0], normalized[1]);
    vtkTextProperty* p = l.actor->GetTextProperty();
    p->SetFontSize(fontSize);
    p->SetColor(rgb[0], rgb[1], rgb[2]);
    text::useFont(p);
    l.priority = Fixed;
    l.text = text;
    impl_->labels.push_back(l);
    return impl_->labels.back().actor;
}

void SceneLabels::addObstacle(const std::array<double, 4>& normalized, const QString& name) {
    impl_->obstacles.push_back({normalized, name});
}

void SceneLabels::clear() {
    impl_->labels.clear();
    impl_->obstacles.clear();
}

void SceneLabels::declutter(vtkRenderer* renderer) {
    auto& labels = impl_->labels;
    std::vector<std::size_t> order(labels.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return labels[a].priority > labels[b].priority;
    });
    std::vector<Box> kept;
    for (const auto& o : impl_->obstacles)
        kept.push_back(Impl::boxOf(o.normalized, renderer));
    const int* size = renderer->GetSize();
    constexpr double kGap = 2.0;  // pixels kept between two labels
    for (std::size_t i : order) {
        Impl::Label& l = labels[i];
        const Box b = Impl::boxOf(l.actor, renderer);
        const bool inside =
            l.priority == Fixed || (b.x1 > 0 && b.y1 > 0 && b.x0 < size[0] && b.y0 < size[1]);
        const bool free = std::none_of(kept.begin(), kept.end(),
                                       [&](const Box& k) { return k.overlaps(b, kGap); });
        l.shown = l.priority == Fixed || (inside && free);
        l.actor->SetVisibility(l.shown ? 1 : 0);
        if (l.shown)
            kept.push_back(b);
    }
}

std::vector<TextBox> SceneLabels::boxes(vtkRenderer* renderer, double pixelRatio) const {
    std::vector<TextBox> out;
    const int* size = renderer->GetSize();
    const auto toWidget = [&](const Box& b, const QString& text) {
        return TextBox{QRectF(b.x0 / pixelRatio, (size[1] - b.y1) / pixelRatio,
                              (b.x1 - b.x0) / pixelRatio, (b.y1 - b.y0) / pixelRatio),
                       text};
    };
    for (const auto& l : impl_->labels)
        if (l.shown)
            out.push_back(toWidget(Impl::boxOf(l.actor, renderer), l.text));
    for (const auto& o : impl_->obstacles)
        out.push_back(toWidget(Impl::boxOf(o.normalized, renderer), o.name));
    return out;
}

std::size_t SceneLabels::shownCount() const {
    return static_cast<std::size_t>(std::count_if(impl_->labels.begin(), impl_->labels.end(),
                                                  [](const auto& l) { return l.shown; }));
}

std::size_t SceneLabels::count() const {
    return impl_->labels.size();
}

}  // namespace apsida::views
