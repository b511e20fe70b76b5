// AzimuthErrorView under Xvfb. `bystrinskoye` at 25 Hz (a continuous run between two stations)
// draws the orange σ envelope and the station markers; `stations` at 10 Hz with two comparison
// rows added by hand (one inside its band, one outside) draws the green band and a red point.
// Images: <build>/view-images/azimuth-error-*.png.

#include <gtest/gtest.h>

#include "ViewTestSupport.h"
#include "core/base/Units.h"
#include "views/AzimuthErrorView.h"

namespace apsida::views {
namespace {

bool orange(QRgb c) {
    return qRed(c) > 200 && qGreen(c) > 150 && qGreen(c) < 225 && qBlue(c) < 180 &&
           qRed(c) > qBlue(c) + 50;
}
bool markerBlueOrPurpleOrGreen(QRgb c) {
    const int hi = std::max({qRed(c), qGreen(c), qBlue(c)});
    const int lo = std::min({qRed(c), qGreen(c), qBlue(c)});
    return hi - lo > 90 && qRed(c) < 170;
}
bool red(QRgb c) {
    return qRed(c) > 180 && qGreen(c) < 80 && qBlue(c) < 80;
}

TEST(AzimuthErrorView, ContinuousEnvelopeAndStations) {
    const auto& sample = test::sampleRun("bystrinskoye", 25.0);
    AzimuthErrorView view;
    view.setRun(sample.processed, sample.simulation.log);
    EXPECT_GT(view.counts().continuousPoints, 10);
    EXPECT_GE(view.counts().sin + view.counts().tg + view.counts().ml + view.counts().vertical, 2);
    const QImage image = view.renderImage(QSize(900, 650));
    test::savePng(image, "azimuth-error-continuous");
    EXPECT_GT(test::countPixels(image, orange), 500) << "no sigma envelope";
    EXPECT_GT(test::countPixels(image, markerBlueOrPurpleOrGreen), 30) << "no station markers";
}

TEST(AzimuthErrorView, DifferencesWithTheirAcceptanceBand) {
    core::ProcessedRun run = test::sampleRun("stations", 10.0).processed;
    core::ComparisonRow inside, outside;
    inside.measuredDepth = 800.0;
    inside.azimuthTolerance = core::units::degToRad(1.0);
    inside.azimuthDifference = core::units::degToRad(0.4);
    inside.accepted = true;
    outside = inside;
    outside.measuredDepth = 1600.0;
    outside.azimuthDifference = core::units::degToRad(-1.6);
    outside.accepted = false;
    run.comparison = {inside, outside};
    AzimuthErrorView view;
    view.setRun(run, test::sampleRun("stations", 10.0).simulation.log);
    EXPECT_EQ(view.counts().comparisonRows, 2);
    const QImage image = view.renderImage(QSize(900, 650));
    test::savePng(image, "azimuth-error-comparison");
    EXPECT_GT(test::countPixels(image, red), 20) << "no out-of-band point";
    const auto bandGreen = [](QRgb c) {
        return qGreen(c) > 200 && qRed(c) > 170 && qRed(c) < 215 && qBlue(c) < qGreen(c) - 15;
    };
    EXPECT_GT(test::countPixels(image, bandGreen), 5000) << "no acceptance band";
    EXPECT_GT(test::countPixels(image, markerBlueOrPurpleOrGreen), 30);
}

}  // namespace
}  // namespace apsida::views
