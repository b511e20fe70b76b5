#include "VtkView.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QVBoxLayout>
#include <array>
#include <cstdio>
#include <string>
#include <unordered_map>

#include <vtkAbstractContextItem.h>
#include <vtkContextActor.h>
#include <vtkContextInteractorStyle.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLContextDevice2D.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkPropCollection.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkStdString.h>
#include <vtkTextProperty.h>

#include "VtkWidget.h"

namespace apsida::views {

namespace {

/// The OpenGL context device with a note of every string it draws and where (display pixels,
/// y up, with the justification and the simple rotations of the text property): what the
/// overlap tests and the screenshot checks read.
class RecordingDevice : public vtkOpenGLContextDevice2D {
  public:
    static RecordingDevice* New();
    vtkTypeMacro(RecordingDevice, vtkOpenGLContextDevice2D)

        struct Drawn {
        double x, y, w, h;
        QString text;
    };
    std::vector<Drawn> frame, last;

    void Begin(vtkViewport* viewport) override {
        frame.clear();
        vtkOpenGLContextDevice2D::Begin(viewport);
    }
    void End() override {
        last = frame;
        vtkOpenGLContextDevice2D::End();
    }
    using vtkOpenGLContextDevice2D::DrawString;
    void DrawString(float* point, const vtkStdString& string) override {
        note(point, string);
        vtkOpenGLContextDevice2D::DrawString(point, string);
    }

  private:
    using Bounds = std::array<float, 4>;
    /// The string's justified bounds under the text property now in force, measured once per
    /// string and property (the axes' labels are the same frame after frame: measuring them
    /// again was a quarter of a pan frame's time, issue 17).
    const Bounds& boundsOf(const std::string& text) {
        vtkTextProperty* t = GetTextProp();
        std::string key = text;
        if (t != nullptr) {
            char style[160];
            std::snprintf(style, sizeof style, "\x1f%d|%d|%d|%d|%d|%d|%.6g|%.6g|%s",
                          t->GetFontSize(), t->GetJustification(), t->GetVerticalJustification(),
                          t->GetBold(), t->GetItalic(), t->GetFontFamily(), t->GetOrientation(),
                          t->GetLineSpacing(), t->GetFontFile() ? t->GetFontFile() : "");
            key += style;
        }
        if (vtkOpenGLRenderWindow* w = GetRenderWindow())
            key.append(1, '|').append(std::to_string(w->GetDPI()));
        auto it = measured_.find(key);
        if (it != measured_.end())
            return it->second;
        if (measured_.size() > 4096)
            measured_.clear();
        Bounds b{0.0f, 0.0f, 0.0f, 0.0f};
        ComputeJustifiedStringBounds(text.c_str(), b.data());
        return measured_.emplace(std::move(key), b).first->second;
    }
    std::unordered_map<std::string, Bounds> measured_;

    void note(const float* point, const std::string& text) {
        if (text.empty())
            return;
        const Bounds& b = boundsOf(text);
        const float* bounds = b.data();
        if (bounds[2] <= 0.0f || bounds[3] <= 0.0f)
            return;
        vtkNew<vtkMatrix3x3> m;
        GetMatrix(m);
        const double px = static_cast<double>(point[0]), py = static_cast<double>(point[1]);
        const double x = m->GetElement(0, 0) * px + m->GetElement(0, 1) * py + m->GetElement(0, 2);
        const double y = m->GetElement(1, 0) * px + m->GetElement(1, 1) * py + m->GetElement(1, 2);
        frame.push_back({x + static_cast<double>(bounds[0]), y + static_cast<double>(bounds[1]),
                         static_cast<double>(bounds[2]), static_cast<double>(bounds[3]),
                         QString::fromStdString(text)});
    }
};
vtkStandardNewMacro(RecordingDevice)

}  // namespace

struct VtkView::Impl {
    std::vector<vtkSmartPointer<RecordingDevice>> devices;
};

VtkView::VtkView(QWidget* parent)
    : QWidget(parent), vtk_(new VtkWidget(this)), impl_(std::make_unique<Impl>()) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(vtk_);
    connect(vtk_, &VtkWidget::resetRequested, this, [this] {
        resetView();
        vtk_->requestRender();
    });
    connect(vtk_, &VtkWidget::contextMenuAt, this,
            [this](QPoint at) { emit contextMenuRequested(at); });
    vtk_->setToolTipProvider([this](QPoint at) { return toolTipAt(at); });
}

VtkView::~VtkView() = default;

QString VtkView::toolTipAt(QPoint) const {
    return {};
}

void VtkView::recordText(vtkContextView* view) {
    view->GetRenderer()->GetViewProps()->InitTraversal();
    for (vtkProp* p = view->GetRenderer()->GetViewProps()->GetNextProp(); p;
         p = view->GetRenderer()->GetViewProps()->GetNextProp()) {
        if (auto* actor = vtkContextActor::SafeDownCast(p)) {
            auto device = vtkSmartPointer<RecordingDevice>::New();
            actor->SetForceDevice(device);
            impl_->devices.push_back(device);
        }
    }
}

std::vector<TextBox> VtkView::textBoxes() const {
    std::vector<TextBox> out;
    const qreal ratio = vtk_->devicePixelRatioF();
    const double height = vtk_->height();
    for (const auto& device : impl_->devices)
        for (const RecordingDevice::Drawn& d : device->last)
            out.push_back(
                {QRectF(d.x / ratio, height - (d.y + d.h) / ratio, d.w / ratio, d.h / ratio),
                 d.text});
    return out;
}

void VtkView::hostChart(vtkContextView* view, vtkAbstractContextItem* item,
                        vtkContextInteractorStyle* style) {
    view->SetRenderWindow(vtk_->renderWindow());
    view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
    view->GetScene()->AddItem(item);
    style->SetScene(view->GetScene());
    vtk_->setInteractorStyle(style);
    recordText(view);
}

QImage VtkView::renderImage(QSize size) {
    if (isWindow()) {
        if (size.isValid())
            resize(size);
        if (!isVisible()) {
            // A screenshot of a view that is not on screen: shown off screen, so that its layout
            // and its native window exist.
            setAttribute(Qt::WA_DontShowOnScreen, true);
            show();
        }
    }
    // Let the resize and the layout settle (under load the first events can lag behind).
    QElapsedTimer settle;
    settle.start();
    QSize last;
    int stable = 0;
    while (settle.elapsed() < 2000 && stable < 3) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
        stable = vtk_->size() == last ? stable + 1 : 0;
        last = vtk_->size();
    }
    vtk_->grabScene();  // lays the scene out at this size
    beforeGrab();
    return vtk_->grabScene();
}

}  // namespace apsida::views
