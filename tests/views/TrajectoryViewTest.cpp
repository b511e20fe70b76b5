// TrajectoryView under Xvfb: the `stations` scenario (14 stations to 89°, simulated at 10 Hz and
// processed) draws a tube in the colour table's hues and green station spheres on the light
// background; a click at a station's projected position emits its index; the σ colouring draws
// too. Images: <build>/view-images/trajectory-*.png.

#include <gtest/gtest.h>

#include <QApplication>
#include <QMouseEvent>
#include <QTest>

#include "ViewTestSupport.h"
#include "tests/support/MouseClick.h"
#include "views/TrajectoryView.h"
#include "views/VtkWidget.h"

namespace apsida::views {
namespace {

bool greenish(QRgb c) {
    return qGreen(c) > qRed(c) + 50 && qGreen(c) > qBlue(c) + 50;
}
bool saturatedBlueOrRed(QRgb c) {
    const int hi = std::max({qRed(c), qGreen(c), qBlue(c)});
    const int lo = std::min({qRed(c), qGreen(c), qBlue(c)});
    return hi - lo > 120 && !greenish(c);
}

using apsida::test::click;

TEST(TrajectoryView, RendersTubeAndStations) {
    const auto& sample = test::sampleRun("stations", 10.0);
    TrajectoryView view;
    view.setRun(sample.processed, sample.simulation.log);
    const QImage image = view.renderImage(QSize(800, 600));
    test::savePng(image, "trajectory-dls");
    ASSERT_EQ(image.width(), 800);
    EXPECT_GT(test::countPixels(image, saturatedBlueOrRed), 500) << "no coloured tube";
    EXPECT_GT(test::countPixels(image, greenish), 100) << "no green stations";
    EXPECT_EQ(view.scene().stationPositions().size(), sample.processed.run.point.stations.size());

    view.setColourBy(ColourBy::AzimuthSigma);
    const QImage sigma = view.renderImage(QSize(800, 600));
    test::savePng(sigma, "trajectory-sigma");
    EXPECT_GT(test::countPixels(sigma, saturatedBlueOrRed), 500);
}

TEST(TrajectoryView, DoglegPer30MetresTriplesTheScale) {
    const auto& sample = test::sampleRun("stations", 10.0);
    TrajectoryView view;
    view.setRun(sample.processed, sample.simulation.log);
    const auto per10 = view.scene().colourRange();
    view.setDoglegPer(30);
    const auto per30 = view.scene().colourRange();
    EXPECT_NEAR(per30[1], 3.0 * per10[1], 1e-9);
    EXPECT_NEAR(per30[0], 3.0 * per10[0], 1e-9);
}

// The 95 % uncertainty envelope and its rings (one per station of this survey); off, they go.
TEST(TrajectoryView, UncertaintyEnvelopeOnAndOff) {
    const auto& sample = test::sampleRun("stations", 10.0);
    TrajectoryView view;
    view.setRun(sample.processed, sample.simulation.log);
    EXPECT_TRUE(view.showEllipses());
    EXPECT_EQ(view.scene().ellipseCount(), sample.processed.trajectory.size());
    EXPECT_GE(view.scene().ellipseExaggeration(), 1.0);
    const auto envelopeTint = [](QRgb c) {
        return qRed(c) > qBlue(c) + 40 && qRed(c) > qGreen(c) + 15 && qRed(c) > 150;
    };
    const QImage with = view.renderImage(QSize(800, 600));
    test::savePng(with, "trajectory-envelope");
    view.setShowEllipses(false);
    EXPECT_EQ(view.scene().ellipseCount(), 0U);
    const QImage without = view.renderImage(QSize(800, 600));
    EXPECT_GT(test::countPixels(with, envelopeTint), test::countPixels(without, envelopeTint) + 50);
}

TEST(TrajectoryView, ClickOnAStationEmitsItsIndex) {
    const auto& sample = test::sampleRun("stations", 10.0);
    TrajectoryView view;
    view.setRun(sample.processed, sample.simulation.log);
    view.resize(800, 600);
    view.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
    view.renderImage();
    std::vector<int> picked;
    QObject::connect(&view, &TrajectoryView::stationPicked, [&](int i) { picked.push_back(i); });
    const int n = static_cast<int>(view.scene().stationPositions().size());
    ASSERT_GT(n, 8);
    for (int index : {n / 2, n - 1}) {
        const QPointF at = view.stationOnScreen(index);
        ASSERT_GT(at.x(), 0.0);
        click(view.vtkWidget(), at);
        ASSERT_FALSE(picked.empty()) << "station " << index << " at " << at.x() << ", " << at.y();
        EXPECT_EQ(picked.back(), index);
    }
    // A click on empty background picks nothing.
    const std::size_t before = picked.size();
    click(view.vtkWidget(), QPointF(5, 5));
    EXPECT_EQ(picked.size(), before);
}

}  // namespace
}  // namespace apsida::views
