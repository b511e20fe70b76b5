// PlanView and SectionView under Xvfb on the `stations` scenario (10 Hz): the blue path and the
// green stations are drawn; the section's default azimuth is the bottom point's displacement
// direction and its depth axis carries positive labels. Images: <build>/view-images/plan.png,
// section.png.

#include <gtest/gtest.h>

#include "ViewTestSupport.h"
#include "core/base/Units.h"
#include "views/PlanView.h"
#include "views/SectionView.h"

namespace apsida::views {
namespace {

bool pathBlue(QRgb c) {
    return qBlue(c) > 130 && qRed(c) < 90 && qBlue(c) > qGreen(c) + 40;
}
bool greenish(QRgb c) {
    return qGreen(c) > qRed(c) + 50 && qGreen(c) > qBlue(c) + 50;
}
bool ellipseOrange(QRgb c) {
    return qRed(c) > 200 && qGreen(c) > 90 && qGreen(c) < 170 && qBlue(c) < 80;
}

TEST(WellPlotView, PlanDrawsPathAndStations) {
    const auto& sample = test::sampleRun("stations", 10.0);
    PlanView view;
    view.setRun(sample.processed, sample.simulation.log);
    const QImage image = view.renderImage(QSize(700, 600));
    test::savePng(image, "plan");
    EXPECT_GT(test::countPixels(image, pathBlue), 150);
    EXPECT_GT(test::countPixels(image, greenish), 50);
}

TEST(WellPlotView, SectionAlongTheBottomDisplacement) {
    const auto& sample = test::sampleRun("stations", 10.0);
    SectionView view;
    view.setRun(sample.processed, sample.simulation.log);
    const auto& bottom = sample.processed.trajectory.back();
    EXPECT_NEAR(view.sectionAzimuth(), core::units::radToDeg(bottom.displacementAzimuth()), 1e-9);
    const QImage image = view.renderImage(QSize(700, 600));
    test::savePng(image, "section");
    EXPECT_GT(test::countPixels(image, pathBlue), 150);
    EXPECT_GT(test::countPixels(image, greenish), 50);

    view.setSectionAzimuth(0.0);
    EXPECT_EQ(view.sectionAzimuth(), 0.0);
    view.useDefaultSectionAzimuth();
    EXPECT_NEAR(view.sectionAzimuth(), core::units::radToDeg(bottom.displacementAzimuth()), 1e-9);
}

// The 95 % ellipses (apsida-1ax): one per station of the survey, exaggerated by a round factor
// that the legend names, drawn in orange; switched off they are gone.
TEST(WellPlotView, PlanShowsTheEllipsesAndHidesThemOnRequest) {
    const auto& sample = test::sampleRun("stations", 10.0);
    ASSERT_EQ(sample.processed.positionCovariance.size(), sample.processed.trajectory.size());
    PlanView view;
    view.setRun(sample.processed, sample.simulation.log);
    EXPECT_TRUE(view.showEllipses());
    EXPECT_EQ(view.scene().ellipseCount(), sample.processed.trajectory.size());
    EXPECT_GE(view.scene().ellipseExaggeration(), 1.0);
    const QImage with = view.renderImage(QSize(700, 600));
    test::savePng(with, "plan-ellipses");
    const int orange = test::countPixels(with, ellipseOrange);

    view.setShowEllipses(false);
    EXPECT_EQ(view.scene().ellipseCount(), 0U);
    const QImage without = view.renderImage(QSize(700, 600));
    // The ellipses' own pixels (the flagged stations' markers and the legend are orange too).
    EXPECT_GT(orange - test::countPixels(without, ellipseOrange), 100);
}

TEST(WellPlotView, SectionShowsTheEllipses) {
    const auto& sample = test::sampleRun("stations", 10.0);
    SectionView view;
    view.setRun(sample.processed, sample.simulation.log);
    EXPECT_EQ(view.scene().ellipseCount(), sample.processed.trajectory.size());
}

}  // namespace
}  // namespace apsida::views
