// WhipstockView under Xvfb on the `whipstock` scenario (10 Hz: 4 stations at 1.1…2.3°, so Auto
// leads with the heading): the rose draws the stations' markers in their QC colours; a heading of
// 90° set by hand on one station is drawn right of the centre, 180° below it; the toolface mode
// and a target face draw too. Images: <build>/view-images/whipstock-*.png.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "ViewTestSupport.h"
#include "views/VtkWidget.h"
#include "views/WhipstockView.h"

namespace apsida::views {
namespace {

bool markerGreen(QRgb c) {
    return qGreen(c) > 140 && qRed(c) < 80 && qBlue(c) < 100;
}
bool targetMagenta(QRgb c) {
    return qRed(c) > 140 && qBlue(c) > 110 && qGreen(c) < 60;
}

/// The run with every solved station's heading set to `degrees`.
core::ProcessedRun withHeading(double degrees) {
    core::ProcessedRun run = test::sampleRun("whipstock", 10.0).processed;
    for (auto& s : run.run.point.stations)
        if (s.result)
            s.result->housingHeading.value = degrees * std::numbers::pi / 180.0;
    return run;
}

TEST(WhipstockView, AutoLeadsWithHeadingNearVerticalAndDrawsTheMarkers) {
    const auto& sample = test::sampleRun("whipstock", 10.0);
    WhipstockView view;
    view.setRun(sample.processed, sample.simulation.log);
    EXPECT_EQ(view.resolvedMode(), RoseMode::Heading);
    EXPECT_EQ(view.scene().markers().size(), 4U);
    view.setTargetFace(45.0);
    const QImage image = view.renderImage(QSize(700, 700));
    test::savePng(image, "whipstock-heading");
    EXPECT_GT(test::countPixels(image, markerGreen), 4 * 100) << "markers missing";
    EXPECT_GT(test::countPixels(image, targetMagenta), 100) << "target line missing";

    view.setMode(RoseMode::Toolface);
    EXPECT_EQ(view.resolvedMode(), RoseMode::Toolface);
    const QImage toolface = view.renderImage(QSize(700, 700));
    test::savePng(toolface, "whipstock-toolface");
    EXPECT_GT(test::countPixels(toolface, markerGreen), 100);
}

TEST(WhipstockView, AHeadingOf90DegreesIsRightOfCentre) {
    WhipstockView view;
    view.setMode(RoseMode::Heading);
    view.setRun(withHeading(90.0), test::sampleRun("whipstock", 10.0).simulation.log);
    const QImage image = view.renderImage(QSize(600, 600));
    test::savePng(image, "whipstock-90");
    const int station = view.scene().markers().front().station;
    const QPointF at = view.markerPosition(station);
    const QPointF centre(0.5 * 600.0, (1.0 - 0.47) * 600.0);  // rose::layoutFor, y down
    EXPECT_GT(at.x(), centre.x() + 50.0);
    EXPECT_NEAR(at.y(), centre.y(), 2.0);
    // The marker's colour is drawn there, and nothing of it left of the centre.
    const QImage rgb = image.convertToFormat(QImage::Format_RGB32);
    EXPECT_TRUE(markerGreen(rgb.pixel(static_cast<int>(at.x()), static_cast<int>(at.y()))));
    int left = 0;
    for (int y = 0; y < rgb.height(); ++y)
        for (int x = 0; x < static_cast<int>(centre.x()) - 20; ++x)
            left += markerGreen(rgb.pixel(x, y)) ? 1 : 0;
    EXPECT_EQ(left, 0);

    view.setRun(withHeading(180.0), test::sampleRun("whipstock", 10.0).simulation.log);
    const QPointF south = view.markerPosition(station);
    EXPECT_NEAR(south.x(), centre.x(), 2.0);
    EXPECT_GT(south.y(), centre.y() + 50.0);  // below the centre on screen
}

// The tooltip on a marker names the station with its MD, inclination and the rose's angle ± σ;
// off the markers there is none.
TEST(WhipstockView, TheTooltipGivesTheStationsValues) {
    const auto& sample = test::sampleRun("whipstock", 10.0);
    WhipstockView view;
    view.setMode(RoseMode::Heading);
    view.setRun(withHeading(90.0), sample.simulation.log);
    view.renderImage(QSize(600, 600));
    ASSERT_FALSE(view.scene().markers().empty());
    const RoseMarker m = view.scene().markers().front();
    const auto& station = sample.processed.run.point.stations[static_cast<std::size_t>(m.station)];
    const QString tip = view.toolTipAt(view.markerPosition(m.station).toPoint());
    EXPECT_TRUE(tip.startsWith(QStringLiteral("Station %1\n").arg(m.station + 1)))
        << tip.toStdString();
    EXPECT_TRUE(tip.contains(QStringLiteral("MD %1 m").arg(station.segment.depth, 0, 'f', 2)))
        << tip.toStdString();
    EXPECT_TRUE(tip.contains(QStringLiteral("heading 90.0° ± "))) << tip.toStdString();
    EXPECT_TRUE(view.toolTipAt(QPoint(3, 3)).isEmpty());
    view.setMode(RoseMode::Toolface);
    view.renderImage(QSize(600, 600));
    const RoseMarker t = view.scene().markers().front();
    EXPECT_TRUE(view.toolTipAt(view.markerPosition(t.station).toPoint())
                    .contains(QStringLiteral("toolface ")));
}

}  // namespace
}  // namespace apsida::views
