#pragma once
// A widget that hosts a VTK render window (shared/notes/vtk-in-qt6.md: Debian's VTK Qt module is
// built for Qt5, so this is our own small host). VTK draws into a native child window of its own
// (a QWindow with its own GL context, in a window container), so that a frame swaps only the view's
// pixels: a QOpenGLWidget's frame made Qt compose the whole top-level window again, ~40 % of a
// raw-log pan frame (docs/PERFORMANCE.md, issue 17). Qt drives painting; mouse, wheel and keys —
// those of the native window and those sent to this widget — go to VTK's interactor with the device
// pixel ratio and VTK's flipped y; a click that does not drag emits `picked` with the world point
// under it. Every VTK view of the app sits in one. VTK types are only forward-declared here; the
// state lives in the private implementation.

#include <QImage>
#include <QString>
#include <QWidget>
#include <QWindow>
#include <array>
#include <functional>
#include <memory>

class vtkGenericOpenGLRenderWindow;
class vtkRenderer;
class vtkInteractorObserver;

namespace apsida::views {

class VtkSurface;

class VtkWidget : public QWidget {
    Q_OBJECT
  public:
    explicit VtkWidget(QWidget* parent = nullptr);
    ~VtkWidget() override;

    /// The render window (valid for the widget's lifetime; renderers are added to it).
    [[nodiscard]] vtkGenericOpenGLRenderWindow* renderWindow() const;
    /// The interactor style for 3D scenes (trackball camera by default); views may replace it.
    void setInteractorStyle(vtkInteractorObserver* style);
    /// Redraws at the next paint.
    void requestRender();
    /// Renders now and returns the frame (for --screenshot and tests); works on a widget that is
    /// not on screen.
    QImage grabScene();
    /// `top`'s own image (QWidget::grab) with every visible VtkWidget inside it drawn in: a native
    /// window's pixels are not part of QWidget::grab.
    static QImage grabWithScenes(QWidget* top);
    /// The native window VTK draws into (what the platform sends the mouse and keys to).
    [[nodiscard]] QWindow* nativeWindow() const;

    /// What the tooltip says at a point of the widget (empty: no tooltip); asked on Qt's ToolTip
    /// event, so it follows the mouse.
    void setToolTipProvider(std::function<QString(QPoint)> provider);

    /// Sets the surface format VTK needs (OpenGL 3.2 core, depth 24, stencil 8); call once before
    /// the QApplication is made.
    static void setDefaultSurfaceFormat();

  signals:
    /// A click without a drag: the renderer under it and the world point picked (x, y, z).
    void picked(vtkRenderer* renderer, std::array<double, 3> world);
    /// A click without a drag, at the widget's point (y down): 2D views find what is there.
    void clicked(QPoint at);
    /// Home or a double-click: back to the whole view.
    void resetRequested();
    /// A right click without a drag (a right drag zooms the camera): the view's context menu.
    void contextMenuAt(QPoint at);
    /// A frame is on screen (the native window swapped its buffers).
    void frameSwapped();

  protected:
    void resizeEvent(QResizeEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    bool event(QEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void keyReleaseEvent(QKeyEvent* event) override;
    void enterEvent(QEnterEvent* event) override;
    void leaveEvent(QEvent* event) override;

  private:
    friend class VtkSurface;
    void initializeSurface();
    void resizeSurface(int w, int h);
    void paintSurface();
    /// Renders VTK's scene into its own framebuffer (the context current).
    void renderScene();
    void scheduleRender();
    void interactorEnter();

    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace apsida::views
