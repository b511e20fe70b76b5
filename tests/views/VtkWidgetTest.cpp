// The VTK host widget under Xvfb + Mesa (shared/notes/vtk-in-qt6.md): a scene renders into the
// widget's framebuffer (not black: the trap of the wrong makeCurrent), a click picks the actor
// under it, a drag turns the camera, and the widget tears down cleanly.

#include <gtest/gtest.h>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <QApplication>
#include <QMouseEvent>
#include <QTest>

#include "views/VtkWidget.h"

namespace apsida::views {
namespace {

struct Scene {
    VtkWidget widget;
    vtkNew<vtkRenderer> renderer;
    Scene() {
        vtkNew<vtkSphereSource> sphere;
        vtkNew<vtkPolyDataMapper> mapper;
        mapper->SetInputConnection(sphere->GetOutputPort());
        vtkNew<vtkActor> actor;
        actor->SetMapper(mapper);
        actor->GetProperty()->SetColor(1.0, 0.2, 0.1);
        renderer->AddActor(actor);
        renderer->SetBackground(0.0, 0.0, 0.0);
        widget.renderWindow()->AddRenderer(renderer);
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

}  // namespace
}  // namespace apsida::views
