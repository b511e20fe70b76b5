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
#include <QCoreApplication>
#include <QCursor>
#include <QHBoxLayout>
#include <QHelpEvent>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QPainter>
#include <QSurfaceFormat>
#include <QTimer>
#include <QToolTip>
#include <QWheelEvent>
#include <QWindow>
#include <algorithm>

namespace apsida::views {

/// The native window VTK draws into, with its own GL context: painting, and the input it gets,
/// go to the VtkWidget that owns it.
class VtkSurface final : public QWindow {
  public:
    explicit VtkSurface(VtkWidget* owner) : owner_(owner) {
        setSurfaceType(QSurface::OpenGLSurface);
    }

    /// The context, made current on this window (created on first use; the owner initialises
    /// VTK on it then). False when no context can be made.
    bool makeCurrent();
    void doneCurrent() {
        if (context_)
            context_->doneCurrent();
    }
    [[nodiscard]] QOpenGLContext* context() const { return context_; }
    /// A frame at the next update request (coalesced, as QWidget::update).
    void scheduleFrame() {
        if (pending_)
            return;
        pending_ = true;
        // Posted, not requestUpdate(): the platform's update timer held each frame back.
        QCoreApplication::postEvent(this, new QEvent(QEvent::UpdateRequest), Qt::LowEventPriority);
    }

  protected:
    bool event(QEvent* e) override;
    void exposeEvent(QExposeEvent*) override {
        if (isExposed())
            renderNow();
    }
    void mousePressEvent(QMouseEvent* e) override {
        hideTip();
        owner_->mousePressEvent(e);
    }
    void mouseMoveEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override { owner_->mouseReleaseEvent(e); }
    void mouseDoubleClickEvent(QMouseEvent* e) override { owner_->mouseDoubleClickEvent(e); }
    void wheelEvent(QWheelEvent* e) override {
        hideTip();
        owner_->wheelEvent(e);
    }
    void keyPressEvent(QKeyEvent* e) override { owner_->keyPressEvent(e); }
    void keyReleaseEvent(QKeyEvent* e) override { owner_->keyReleaseEvent(e); }

  private:
    void renderNow();
    void hideTip();
    VtkWidget* owner_;
    QOpenGLContext* context_ = nullptr;  // a child of the window
    // The hover before a tooltip (Qt makes ToolTip events for widgets only).
    QTimer* tip_ = nullptr;
    QPoint hoverAt_;
    bool pending_ = false;  // an UpdateRequest posted and not yet delivered
};

struct VtkWidget::Impl {
    vtkNew<vtkGenericOpenGLRenderWindow> window;
    vtkNew<vtkGenericRenderWindowInteractor> interactor;
    vtkNew<vtkCallbackCommand> makeCurrent, isCurrent, frame;
    VtkSurface* native = nullptr;  // owned by its window container, a child of the widget
    QSurface* surface = nullptr;
    QOpenGLContext* context = nullptr;
    QPoint pressAt;
    bool dragged = false;
    std::function<QString(QPoint)> toolTip;
    int wheelDelta = 0;
    bool painting = false;  // inside renderScene: the frame VTK finishes is the one being drawn
};

namespace {

int modifiersOf(Qt::KeyboardModifiers m, int flag) {
    return (m & static_cast<Qt::KeyboardModifier>(flag)) ? 1 : 0;
}

}  // namespace

VtkWidget::VtkWidget(QWidget* parent) : QWidget(parent), impl_(std::make_unique<Impl>()) {
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);
    Impl& d = *impl_;
    d.native = new VtkSurface(this);
    QWidget* container = QWidget::createWindowContainer(d.native, this);
    container->setFocusPolicy(Qt::StrongFocus);
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(container);
    d.window->SetReadyForRendering(false);
    d.window->SetMultiSamples(0);
    d.interactor->SetRenderWindow(d.window);
    d.interactor->EnableRenderOff();  // Qt decides when to paint
    vtkNew<vtkInteractorStyleTrackballCamera> style;
    d.interactor->SetInteractorStyle(style);

    // VTK asks for its context: make the native window's context current on that window. (With
    // the QOpenGLWidget of before, its own makeCurrent() rebound Qt's framebuffer behind VTK's
    // state cache: a black image.)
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
    // A frame VTK rendered of its own accord (outside paintSurface) is put on screen. Not the
    // frame of paintSurface itself: that asked for the next one, and the view drew ~40 frames a
    // second, left alone, for ever (a core and the rasteriser busy; the processing took twice as
    // long).
    d.frame->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
        auto* self = static_cast<VtkWidget*>(client);
        if (!self->impl_->painting)
            self->scheduleRender();
    });
    d.window->AddObserver(vtkCommand::WindowFrameEvent, d.frame);
}

VtkWidget::~VtkWidget() {
    // Release VTK's GL resources while the context still exists (the native window, a child,
    // is not destroyed yet).
    if (impl_->context) {
        if (impl_->native->makeCurrent())
            impl_->window->Finalize();
        impl_->native->doneCurrent();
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
    return QWidget::event(e);
}

void VtkWidget::mouseDoubleClickEvent(QMouseEvent* e) {
    if (e->button() == Qt::LeftButton) {
        emit resetRequested();
        e->accept();
        return;
    }
    QWidget::mouseDoubleClickEvent(e);
}

void VtkWidget::requestRender() {
    scheduleRender();
}

void VtkWidget::scheduleRender() {
    impl_->native->scheduleFrame();
}

QImage VtkWidget::grabScene() {
    Impl& d = *impl_;
    // The native window's context, made even where the window was never on screen (a view
    // rendered to an image): GLX binds an unmapped window, and VTK draws into its own
    // framebuffer, which is what is read back.
    if (!d.native->makeCurrent())  // the first time: the context is made, initializeSurface runs
        return {};
    const qreal ratio = devicePixelRatioF();
    const int pw = std::max(1, static_cast<int>(width() * ratio));
    const int ph = std::max(1, static_cast<int>(height() * ratio));
    const int* size = d.window->GetSize();
    if (size[0] != pw || size[1] != ph)
        resizeSurface(width(), height());
    renderScene();
    QImage image(pw, ph, QImage::Format_RGBA8888);
    QOpenGLExtraFunctions* gl = d.context->extraFunctions();
    d.window->GetState()->PushFramebufferBindings();
    d.window->GetDisplayFramebuffer()->Bind(GL_READ_FRAMEBUFFER);
    gl->glPixelStorei(GL_PACK_ALIGNMENT, 4);
    gl->glReadPixels(0, 0, pw, ph, GL_RGBA, GL_UNSIGNED_BYTE, image.bits());
    d.window->GetState()->PopFramebufferBindings();
    d.window->GetState()->Pop();
    d.native->doneCurrent();
    // GL's rows run bottom up.
    image = image.mirrored(false, true).convertToFormat(QImage::Format_RGB32);
    image.setDevicePixelRatio(ratio);
    return image;
}

QWindow* VtkWidget::nativeWindow() const {
    return impl_->native;
}

QImage VtkWidget::grabWithScenes(QWidget* top) {
    QImage out = top->grab().toImage();
    QPainter painter(&out);
    for (VtkWidget* w : top->findChildren<VtkWidget*>()) {
        if (!w->isVisible() || w->window() != top->window())
            continue;
        const QImage scene = w->grabScene();
        if (!scene.isNull())
            painter.drawImage(QRectF(w->mapTo(top, QPoint(0, 0)), QSizeF(w->size())), scene);
    }
    return out;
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

void VtkWidget::initializeSurface() {
    Impl& d = *impl_;
    d.context = d.native->context();
    d.surface = d.native;
    d.window->SetOwnContext(false);
    d.window->SetReadyForRendering(true);
    d.window->OpenGLInitContext();
    d.interactor->Initialize();
    const qreal ratio = devicePixelRatioF();
    d.window->SetSize(static_cast<int>(width() * ratio), static_cast<int>(height() * ratio));
    d.interactor->SetSize(d.window->GetSize());
}

void VtkWidget::resizeEvent(QResizeEvent* e) {
    QWidget::resizeEvent(e);
    // VTK's size follows the widget even before the native window is exposed (a view rendered to
    // an image, the layout of a tab not shown yet).
    if (impl_->context)
        resizeSurface(width(), height());
}

void VtkWidget::resizeSurface(int w, int h) {
    Impl& d = *impl_;
    const qreal ratio = devicePixelRatioF();
    const int pw = static_cast<int>(w * ratio), ph = static_cast<int>(h * ratio);
    d.window->SetSize(pw, ph);
    d.interactor->SetSize(pw, ph);
    d.interactor->ConfigureEvent();
}

void VtkWidget::renderScene() {
    Impl& d = *impl_;
    vtkOpenGLState* state = d.window->GetState();
    state->Reset();
    state->Push();
    state->vtkglDepthFunc(GL_LEQUAL);
    d.painting = true;
    d.window->Render();
    d.painting = false;
}

void VtkWidget::paintSurface() {
    Impl& d = *impl_;
    renderScene();
    // Blit VTK's frame into the native window's back buffer.
    QOpenGLExtraFunctions* gl = d.context->extraFunctions();
    const int* size = d.window->GetSize();
    d.window->GetState()->PushFramebufferBindings();
    d.window->GetDisplayFramebuffer()->Bind(GL_READ_FRAMEBUFFER);
    gl->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, d.context->defaultFramebufferObject());
    gl->glBlitFramebuffer(0, 0, size[0], size[1], 0, 0, size[0], size[1], GL_COLOR_BUFFER_BIT,
                          GL_NEAREST);
    d.window->GetState()->PopFramebufferBindings();
    d.window->GetState()->Pop();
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
    scheduleRender();
}

void VtkWidget::mouseMoveEvent(QMouseEvent* e) {
    Impl& d = *impl_;
    if ((e->position().toPoint() - d.pressAt).manhattanLength() > 3)
        d.dragged = true;
    setEvent(d.interactor, this, e->position(), e->modifiers());
    d.interactor->MouseMoveEvent();
    scheduleRender();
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
    scheduleRender();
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
    scheduleRender();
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
    scheduleRender();
}

void VtkWidget::keyReleaseEvent(QKeyEvent* e) {
    Impl& d = *impl_;
    const QByteArray text = e->text().toLatin1();
    d.interactor->SetKeyCode(text.isEmpty() ? 0 : text[0]);
    d.interactor->KeyReleaseEvent();
}

void VtkWidget::enterEvent(QEnterEvent*) {
    interactorEnter();
}

void VtkWidget::interactorEnter() {
    impl_->interactor->EnterEvent();
}

void VtkWidget::leaveEvent(QEvent*) {
    impl_->interactor->LeaveEvent();
}

void VtkSurface::mouseMoveEvent(QMouseEvent* e) {
    owner_->mouseMoveEvent(e);
    if (e->buttons() != Qt::NoButton) {
        hideTip();
        return;
    }
    // A tooltip after the pointer rests, as Qt does for widgets: the native window gets no
    // ToolTip events, so the owner is sent one.
    hoverAt_ = e->position().toPoint();
    if (!tip_) {
        tip_ = new QTimer(this);
        tip_->setSingleShot(true);
        QObject::connect(tip_, &QTimer::timeout, this, [this] {
            QHelpEvent help(QEvent::ToolTip, hoverAt_, owner_->mapToGlobal(hoverAt_));
            owner_->event(&help);
        });
    }
    tip_->start(700);
}

void VtkSurface::hideTip() {
    if (tip_)
        tip_->stop();
}

bool VtkSurface::makeCurrent() {
    if (!handle())
        create();
    if (!context_) {
        context_ = new QOpenGLContext(this);
        context_->setFormat(requestedFormat());
        if (!context_->create()) {
            delete context_;
            context_ = nullptr;
            return false;
        }
        if (!context_->makeCurrent(this))
            return false;
        owner_->initializeSurface();
        return true;
    }
    return context_->makeCurrent(this);
}

void VtkSurface::renderNow() {
    if (!isExposed() || !makeCurrent())
        return;
    owner_->paintSurface();
    context_->swapBuffers(this);
    emit owner_->frameSwapped();
}

bool VtkSurface::event(QEvent* e) {
    switch (e->type()) {
        case QEvent::UpdateRequest:
            pending_ = false;
            renderNow();
            return true;
        case QEvent::Enter:
            owner_->interactorEnter();
            break;
        case QEvent::Leave:
            hideTip();
            QToolTip::hideText();
            owner_->leaveEvent(e);
            break;
        default:
            break;
    }
    return QWindow::event(e);
}

}  // namespace apsida::views
