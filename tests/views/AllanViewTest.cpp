// AllanView under Xvfb on the static record of tests/support/StaticRecord.h: one marker per τ of
// the curve io::analyseStaticRecord computed, the white-noise line, the 0.664·B floor and the
// advised dwell drawn; an accelerometer curve plots in mg. Images: <build>/view-images/allan-*.png.

#include <gtest/gtest.h>

#include "ViewTestSupport.h"
#include "io/StaticRecordAnalysis.h"
#include "tests/support/StaticRecord.h"
#include "views/AllanView.h"

namespace apsida::views {
namespace {

bool curveBlue(QRgb c) {
    return qBlue(c) > 180 && qRed(c) < 110 && qGreen(c) < 150;
}
bool whiteGreen(QRgb c) {
    return qGreen(c) > 110 && qRed(c) < 90 && qBlue(c) < 120;
}
bool floorPurple(QRgb c) {
    return qRed(c) > 110 && qBlue(c) > 160 && qGreen(c) < 110;
}
bool dwellRed(QRgb c) {
    return qRed(c) > 180 && qGreen(c) < 110 && qBlue(c) < 90;
}

TEST(AllanView, GyroCurveWithItsLinesAndTheDwell) {
    const io::StaticRecordAnalysis a =
        io::analyseStaticRecord(apsida::test::writeStaticRecord("apsida-view-allan.las"));
    AllanView view;
    view.setAnalysis(a);
    EXPECT_EQ(view.counts().curvePoints, static_cast<int>(a.allan.points.size()));
    EXPECT_GT(view.counts().curvePoints, 30);
    EXPECT_EQ(view.counts().whiteLinePoints, 3);
    EXPECT_TRUE(view.counts().floor);
    EXPECT_TRUE(view.counts().dwell);
    const QImage image = view.renderImage(QSize(900, 650));
    test::savePng(image, "allan-gyro");
    ASSERT_EQ(image.size(), QSize(900, 650));
    const int white = test::countPixels(
        image, [](QRgb c) { return qRed(c) > 250 && qGreen(c) > 250 && qBlue(c) > 250; });
    EXPECT_LT(white, 900 * 650 * 97 / 100) << "a blank image";
    EXPECT_GT(test::countPixels(image, curveBlue), 300) << "no Allan curve";
    EXPECT_GT(test::countPixels(image, whiteGreen), 60) << "no white-noise line";
    EXPECT_GT(test::countPixels(image, floorPurple), 60) << "no bias-instability floor";
    EXPECT_GT(test::countPixels(image, dwellRed), 100) << "no dwell marker";

    view.clear();
    const QImage empty = view.renderImage(QSize(900, 650));
    EXPECT_LT(test::countPixels(empty, curveBlue), 20);
}

TEST(AllanView, AccelerometerCurve) {
    io::StaticRecordOptions options;
    options.curve = io::StaticCurve::AccX;
    const io::StaticRecordAnalysis a = io::analyseStaticRecord(
        apsida::test::writeStaticRecord("apsida-view-allan-accx.las", {1000.0}), options);
    AllanView view;
    view.setAnalysis(a);
    EXPECT_EQ(view.counts().curvePoints, static_cast<int>(a.allan.points.size()));
    const QImage image = view.renderImage(QSize(700, 500));
    test::savePng(image, "allan-accx");
    EXPECT_GT(test::countPixels(image, curveBlue), 200);
}

}  // namespace
}  // namespace apsida::views
