#include "VtkWidget.h"

#include <vtkCallbackCommand.h>
#include <vtkCellPicker.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>
#include <QHelpEvent>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QSurfaceFormat>
#include <QToolTip>
#include <QWheelEvent>

namespace apsida::views {

struct VtkWidget::Impl {
    vtkNew<vtkGenericOpenGLRenderWindow> window;
    vtkNew<vtkGenericRenderWindowInteractor> interactor;
    vtkNew<vtkCallbackCommand> makeCurrent, isCurrent, frame;
    QSurface* surface = nullptr;
    QOpenGLContext* context = nullptr;
    QPoint pressAt;
    bool dragged = false;
    std::function<QString(QPoint)> toolTip;
    int wheelDelta = 0;
    bool painting = false;  // inside paintGL: the frame VTK finishes is the one being painted
};

namespace {

int modifiersOf(Qt::KeyboardModifiers m, int flag) {
    return (m & static_cast<Qt::KeyboardModifier>(flag)) ? 1 : 0;
}

}  // namespace

VtkWidget::VtkWidget(QWidget* parent) : QOpenGLWidget(parent), impl_(std::make_unique<Impl>()) {
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);
    Impl& d = *impl_;
    d.window->SetReadyForRendering(false);
    d.window->SetMultiSamples(0);
    d.interactor->SetRenderWindow(d.window);
    d.interactor->EnableRenderOff();  // Qt decides when to paint
    vtkNew<vtkInteractorStyleTrackballCamera> style;
    d.interactor->SetInteractorStyle(style);

    // VTK asks for its context: make Qt's current on the surface of initializeGL. Not the widget's
    // makeCurrent(), which rebinds Qt's framebuffer behind VTK's state cache (a black image).
    d.makeCurrent->SetClientData(this);
    d.makeCurrent->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
        auto* self = static_cast<VtkWidget*>(client);
        if (self->impl_->context && self->impl_->surface)
            self->impl_->context->makeCurrent(self->impl_->surface);
    });
    d.window->AddObserver(vtkCommand::WindowMakeCurrentEvent, d.makeCurrent);
    d.isCurrent->SetClientData(this);
    d.isCurrent->SetCallback([](vtkObject*, unsigned long, void* client, void* callData) {
        auto* self = static_cast<VtkWidget*>(client);
        *static_cast<bool*>(callData) =
            self->impl_->context && QOpenGLContext::currentContext() == self->impl_->context;
    });
    d.window->AddObserver(vtkCommand::WindowIsCurrentEvent, d.isCurrent);
    d.frame->SetClientData(this);
    // A frame VTK rendered of its own accord (outside paintGL) is painted by Qt. Not the frame of
    // paintGL itself: that asked for the next one, and the view drew ~40 frames a second, left
    // alone, for ever (a core and the rasteriser busy; the worker's processing took twice as long).
    d.frame->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
        auto* self = static_cast<VtkWidget*>(client);
        if (!self->impl_->painting)
            self->update();
    });
    d.window->AddObserver(vtkCommand::WindowFrameEvent, d.frame);
}

VtkWidget::~VtkWidget() {
    // Release VTK's GL resources while the context still exists.
    if (impl_->context) {
        makeCurrent();
        impl_->window->Finalize();
        doneCurrent();
    }
}

vtkGenericOpenGLRenderWindow* VtkWidget::renderWindow() const {
    return impl_->window;
}

void VtkWidget::setInteractorStyle(vtkInteractorObserver* style) {
    impl_->interactor->SetInteractorStyle(style);
}

void VtkWidget::setToolTipProvider(std::function<QString(QPoint)> provider) {
    impl_->toolTip = std::move(provider);
}

bool VtkWidget::event(QEvent* e) {
    if (e->type() == QEvent::ToolTip) {
        auto* help = static_cast<QHelpEvent*>(e);
        const QString text = impl_->toolTip ? impl_->toolTip(help->pos()) : QString();
        if (text.isEmpty())
            QToolTip::hideText();
        else
            QToolTip::showText(help->globalPos(), text, this);
        return true;
    }
    return QOpenGLWidget::event(e);
}

void VtkWidget::mouseDoubleClickEvent(QMouseEvent* e) {
    if (e->button() == Qt::LeftButton) {
        emit resetRequested();
        e->accept();
        return;
    }
    QOpenGLWidget::mouseDoubleClickEvent(e);
}

void VtkWidget::requestRender() {
    update();
}

QImage VtkWidget::grabScene() {
    return grabFramebuffer();
}

void VtkWidget::setDefaultSurfaceFormat() {
    QSurfaceFormat format;
    format.setRenderableType(QSurfaceFormat::OpenGL);
    format.setVersion(3, 2);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    format.setStencilBufferSize(8);
    format.setSamples(0);
    QSurfaceFormat::setDefaultFormat(format);
}

void VtkWidget::initializeGL() {
    Impl& d = *impl_;
    d.context = context();
    d.surface = d.context->surface();
    d.window->SetOwnContext(false);
    d.window->SetReadyForRendering(true);
    d.window->OpenGLInitContext();
    d.interactor->Initialize();
    const qreal ratio = devicePixelRatioF();
    d.window->SetSize(static_cast<int>(width() * ratio), static_cast<int>(height() * ratio));
    d.interactor->SetSize(d.window->GetSize());
}

void VtkWidget::resizeGL(int w, int h) {
    Impl& d = *impl_;
    const qreal ratio = devicePixelRatioF();
    const int pw = static_cast<int>(w * ratio), ph = static_cast<int>(h * ratio);
    d.window->SetSize(pw, ph);
    d.interactor->SetSize(pw, ph);
    d.interactor->ConfigureEvent();
}

void VtkWidget::paintGL() {
    Impl& d = *impl_;
    vtkOpenGLState* state = d.window->GetState();
    state->Reset();
    state->Push();
    state->vtkglDepthFunc(GL_LEQUAL);
    d.painting = true;
    d.window->Render();
    d.painting = false;
    // Blit VTK's frame into the widget's framebuffer.
    QOpenGLExtraFunctions* gl = d.context->extraFunctions();
    const int* size = d.window->GetSize();
    d.window->GetState()->PushFramebufferBindings();
    d.window->GetDisplayFramebuffer()->Bind(GL_READ_FRAMEBUFFER);
    gl->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
    gl->glBlitFramebuffer(0, 0, size[0], size[1], 0, 0, size[0], size[1], GL_COLOR_BUFFER_BIT,
                          GL_NEAREST);
    d.window->GetState()->PopFramebufferBindings();
    state->Pop();
}

namespace {

/// Qt's position in device pixels with VTK's y up.
void setEvent(vtkGenericRenderWindowInteractor* i, QWidget* w, const QPointF& pos,
              Qt::KeyboardModifiers mods, bool repeat = false) {
    const qreal ratio = w->devicePixelRatioF();
    const int x = static_cast<int>(pos.x() * ratio);
    const int y = static_cast<int>((w->height() - pos.y() - 1) * ratio);
    i->SetEventInformation(x, y, modifiersOf(mods, Qt::ControlModifier),
                           modifiersOf(mods, Qt::ShiftModifier), 0, repeat ? 1 : 0);
    i->SetAltKey(modifiersOf(mods, Qt::AltModifier));
}

}  // namespace

void VtkWidget::mousePressEvent(QMouseEvent* e) {
    Impl& d = *impl_;
    d.pressAt = e->position().toPoint();
    d.dragged = false;
    setEvent(d.interactor, this, e->position(), e->modifiers(),
             e->type() == QEvent::MouseButtonDblClick);
    switch (e->button()) {
        case Qt::LeftButton:
            d.interactor->LeftButtonPressEvent();
            break;
        case Qt::RightButton:
            d.interactor->RightButtonPressEvent();
            break;
        case Qt::MiddleButton:
            d.interactor->MiddleButtonPressEvent();
            break;
        default:
            break;
    }
    update();
}

void VtkWidget::mouseMoveEvent(QMouseEvent* e) {
    Impl& d = *impl_;
    if ((e->position().toPoint() - d.pressAt).manhattanLength() > 3)
        d.dragged = true;
    setEvent(d.interactor, this, e->position(), e->modifiers());
    d.interactor->MouseMoveEvent();
    update();
}

void VtkWidget::mouseReleaseEvent(QMouseEvent* e) {
    Impl& d = *impl_;
    setEvent(d.interactor, this, e->position(), e->modifiers());
    switch (e->button()) {
        case Qt::LeftButton:
            d.interactor->LeftButtonReleaseEvent();
            break;
        case Qt::RightButton:
            d.interactor->RightButtonReleaseEvent();
            break;
        case Qt::MiddleButton:
            d.interactor->MiddleButtonReleaseEvent();
            break;
        default:
            break;
    }
    if (e->button() == Qt::RightButton && !d.dragged)
        emit contextMenuAt(e->position().toPoint());
    if (e->button() == Qt::LeftButton && !d.dragged) {
        emit clicked(e->position().toPoint());
        const int* pos = d.interactor->GetEventPosition();
        vtkRenderer* renderer = d.interactor->FindPokedRenderer(pos[0], pos[1]);
        if (renderer) {
            vtkNew<vtkCellPicker> picker;
            picker->SetTolerance(0.005);
            if (picker->Pick(pos[0], pos[1], 0.0, renderer)) {
                std::array<double, 3> world{};
                picker->GetPickPosition(world.data());
                emit picked(renderer, world);
            }
        }
    }
    update();
}

void VtkWidget::wheelEvent(QWheelEvent* e) {
    Impl& d = *impl_;
    setEvent(d.interactor, this, e->position(), e->modifiers());
    d.wheelDelta += e->angleDelta().y();
    while (d.wheelDelta >= 120) {
        d.interactor->MouseWheelForwardEvent();
        d.wheelDelta -= 120;
    }
    while (d.wheelDelta <= -120) {
        d.interactor->MouseWheelBackwardEvent();
        d.wheelDelta += 120;
    }
    e->accept();
    update();
}

void VtkWidget::keyPressEvent(QKeyEvent* e) {
    Impl& d = *impl_;
    if (e->key() == Qt::Key_Home) {
        emit resetRequested();
        e->accept();
        return;
    }
    const QPoint pos = mapFromGlobal(QCursor::pos());
    setEvent(d.interactor, this, pos, e->modifiers(), e->isAutoRepeat());
    const QByteArray text = e->text().toLatin1();
    d.interactor->SetKeyCode(text.isEmpty() ? 0 : text[0]);
    d.interactor->SetKeySym(text.isEmpty() ? nullptr : text.constData());
    d.interactor->KeyPressEvent();
    d.interactor->CharEvent();
    update();
}

void VtkWidget::keyReleaseEvent(QKeyEvent* e) {
    Impl& d = *impl_;
    const QByteArray text = e->text().toLatin1();
    d.interactor->SetKeyCode(text.isEmpty() ? 0 : text[0]);
    d.interactor->KeyReleaseEvent();
}

void VtkWidget::enterEvent(QEnterEvent*) {
    impl_->interactor->EnterEvent();
}

void VtkWidget::leaveEvent(QEvent*) {
    impl_->interactor->LeaveEvent();
}

}  // namespace apsida::views
