// The VTK host widget under Xvfb + Mesa (shared/notes/vtk-in-qt6.md): a scene renders into the
// widget's framebuffer (not black: the trap of the wrong makeCurrent), a click picks the actor
// under it, a drag turns the camera, and the widget tears down cleanly. VTK draws into a native
// child window: the mouse the platform sends that window reaches VTK, a resting pointer gets the
// tooltip, each frame is swapped on the window, a window's grab has the scene in it, and a widget
// never shown still renders to an image.

#include <gtest/gtest.h>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <QApplication>
#include <QElapsedTimer>
#include <QLabel>
#include <QMouseEvent>
#include <QTest>
#include <QToolTip>
#include <QVBoxLayout>
#include <QWheelEvent>

#include "views/VtkWidget.h"

namespace apsida::views {
namespace {

/// A red unit sphere on black, in a new renderer of `window`.
vtkSmartPointer<vtkRenderer> addSphere(vtkGenericOpenGLRenderWindow* window) {
    vtkNew<vtkSphereSource> sphere;
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(1.0, 0.2, 0.1);
    auto renderer = vtkSmartPointer<vtkRenderer>::New();
    renderer->AddActor(actor);
    renderer->SetBackground(0.0, 0.0, 0.0);
    window->AddRenderer(renderer);
    return renderer;
}

struct Scene {
    VtkWidget widget;
    vtkSmartPointer<vtkRenderer> renderer;
    Scene() : renderer(addSphere(widget.renderWindow())) {
        widget.resize(320, 240);
        widget.show();
        EXPECT_TRUE(QTest::qWaitForWindowExposed(&widget));
    }
};

/// Share of pixels that are not the black background.
double litShare(const QImage& image) {
    int lit = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            lit += qRed(image.pixel(x, y)) > 40 ? 1 : 0;
    return static_cast<double>(lit) / (image.width() * image.height());
}

TEST(VtkWidget, RendersTheSceneIntoTheWidget) {
    Scene s;
    const QImage image = s.widget.grabScene();
    ASSERT_FALSE(image.isNull());
    EXPECT_EQ(image.width(), 320);
    const double share = litShare(image);
    EXPECT_GT(share, 0.05) << "the sphere is not drawn (a black frame?)";
    EXPECT_LT(share, 0.9);
    // The centre pixel is the sphere's colour.
    const QRgb centre = image.pixel(160, 120);
    EXPECT_GT(qRed(centre), 100);
    EXPECT_LT(qBlue(centre), qRed(centre));
}

TEST(VtkWidget, ClickPicksAndDragTurnsTheCamera) {
    Scene s;
    std::array<double, 3> hit{};
    int picks = 0;
    QObject::connect(&s.widget, &VtkWidget::picked, [&](vtkRenderer*, std::array<double, 3> w) {
        hit = w;
        ++picks;
    });
    const QPointF centre(160, 120);
    QMouseEvent press(QEvent::MouseButtonPress, centre, s.widget.mapToGlobal(centre),
                      Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&s.widget, &press);
    QMouseEvent release(QEvent::MouseButtonRelease, centre, s.widget.mapToGlobal(centre),
                        Qt::LeftButton, Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(&s.widget, &release);
    ASSERT_EQ(picks, 1);
    EXPECT_NEAR(std::hypot(hit[0], hit[1], hit[2]), 0.5, 0.05);  // on the unit sphere's surface

    double before[3];
    s.renderer->GetActiveCamera()->GetPosition(before);
    QMouseEvent p2(QEvent::MouseButtonPress, centre, s.widget.mapToGlobal(centre), Qt::LeftButton,
                   Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&s.widget, &p2);
    for (int k = 1; k <= 10; ++k) {
        const QPointF at(160 + 8 * k, 120);
        QMouseEvent move(QEvent::MouseMove, at, s.widget.mapToGlobal(at), Qt::NoButton,
                         Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(&s.widget, &move);
    }
    const QPointF end(240, 120);
    QMouseEvent r2(QEvent::MouseButtonRelease, end, s.widget.mapToGlobal(end), Qt::LeftButton,
                   Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(&s.widget, &r2);
    double after[3];
    s.renderer->GetActiveCamera()->GetPosition(after);
    EXPECT_GT(std::hypot(after[0] - before[0], after[1] - before[1], after[2] - before[2]), 0.1);
    EXPECT_EQ(picks, 1) << "a drag is not a pick";
}

TEST(VtkWidget, ManyWidgetsComeAndGo) {
    for (int i = 0; i < 5; ++i) {
        Scene s;
        EXPECT_GT(litShare(s.widget.grabScene()), 0.05);
    }
}

TEST(VtkWidget, TheNativeWindowsMouseReachesVtk) {
    Scene s;
    QWindow* native = s.widget.nativeWindow();
    ASSERT_NE(native, nullptr);
    ASSERT_TRUE(QTest::qWaitForWindowExposed(native));
    int picks = 0;
    QPoint clickedAt;
    QObject::connect(&s.widget, &VtkWidget::picked,
                     [&](vtkRenderer*, std::array<double, 3>) { ++picks; });
    QObject::connect(&s.widget, &VtkWidget::clicked, [&](QPoint at) { clickedAt = at; });
    // Through the platform's path (QWindowSystemInterface), as X delivers a click to the window.
    QTest::mouseClick(native, Qt::LeftButton, Qt::NoModifier, QPoint(160, 120));
    QCoreApplication::processEvents();
    EXPECT_EQ(picks, 1);
    EXPECT_EQ(clickedAt, QPoint(160, 120));
    // A wheel on the window zooms the camera.
    const double before = s.renderer->GetActiveCamera()->GetDistance();
    QWheelEvent wheel(QPointF(160, 120), native->mapToGlobal(QPointF(160, 120)), QPoint(),
                      QPoint(0, 240), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QCoreApplication::sendEvent(native, &wheel);
    EXPECT_NE(s.renderer->GetActiveCamera()->GetDistance(), before);
    // Home on the focused window: back to the whole view.
    int resets = 0;
    QObject::connect(&s.widget, &VtkWidget::resetRequested, [&resets] { ++resets; });
    QTest::keyClick(native, Qt::Key_Home);
    EXPECT_EQ(resets, 1);
}

TEST(VtkWidget, ARestingPointerOnTheNativeWindowGetsTheTooltip) {
    Scene s;
    QWindow* native = s.widget.nativeWindow();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(native));
    QPoint asked;
    s.widget.setToolTipProvider([&asked](QPoint at) {
        asked = at;
        return QStringLiteral("the sphere");
    });
    QTest::mouseMove(native, QPoint(150, 110));
    QTest::mouseMove(native, QPoint(160, 120));
    QElapsedTimer wait;
    wait.start();
    while (wait.elapsed() < 3000 && !QToolTip::isVisible())
        QTest::qWait(50);
    EXPECT_TRUE(QToolTip::isVisible());
    EXPECT_EQ(QToolTip::text(), QStringLiteral("the sphere"));
    EXPECT_EQ(asked, QPoint(160, 120));
    QToolTip::hideText();
}

TEST(VtkWidget, EachFrameIsSwappedOnTheWindow) {
    Scene s;
    int frames = 0;
    QObject::connect(&s.widget, &VtkWidget::frameSwapped, [&frames] { ++frames; });
    // The frames of showing the window (its exposes, late under load) first.
    for (int quiet = 0, last = -1; quiet < 6; ++quiet) {
        QTest::qWait(50);
        if (frames != last)
            quiet = 0;
        last = frames;
    }
    for (int k = 0; k < 3; ++k) {
        const int was = frames;
        s.widget.requestRender();
        s.widget.requestRender();  // coalesced with the one before
        QElapsedTimer wait;
        wait.start();
        while (wait.elapsed() < 2000 && frames == was)
            QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
        EXPECT_EQ(frames, was + 1);
    }
    // Left alone, nothing is drawn.
    const int idle = frames;
    QTest::qWait(300);
    EXPECT_EQ(frames, idle);
}

TEST(VtkWidget, AWindowsGrabHasTheSceneInIt) {
    QWidget top;
    auto* layout = new QVBoxLayout(&top);
    auto* label = new QLabel(QStringLiteral("a label above"), &top);
    layout->addWidget(label);
    auto* widget = new VtkWidget(&top);
    layout->addWidget(widget);
    addSphere(widget->renderWindow());
    top.resize(320, 300);
    top.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&top));
    QTest::qWait(100);
    const QImage shot = VtkWidget::grabWithScenes(&top);
    const QImage scene = widget->grabScene();
    const QPoint at = widget->mapTo(&top, QPoint(0, 0));
    ASSERT_GT(at.y(), 0);
    // The scene's centre in the window's image is the sphere's colour, as in the scene's own.
    const QPoint centre(widget->width() / 2, widget->height() / 2);
    EXPECT_EQ(shot.pixel(at + centre), scene.pixel(centre));
    EXPECT_GT(qRed(shot.pixel(at + centre)), 100);
}

TEST(VtkWidget, AWidgetNeverShownRendersToAnImage) {
    VtkWidget widget;
    addSphere(widget.renderWindow());
    widget.resize(200, 150);
    const QImage image = widget.grabScene();
    ASSERT_FALSE(image.isNull());
    EXPECT_EQ(image.size(), QSize(200, 150));
    EXPECT_GT(litShare(image), 0.05);
}

}  // namespace
}  // namespace apsida::views
