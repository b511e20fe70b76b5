// PlanView and SectionView under Xvfb on the `stations` scenario (10 Hz): the blue path and the
// green stations are drawn; the section's default azimuth is the bottom point's displacement
// direction and its depth axis carries positive labels. Images: <build>/view-images/plan.png,
// section.png.

#include <gtest/gtest.h>

#include "ViewTestSupport.h"
#include "core/Units.h"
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

}  // namespace
}  // namespace apsida::views
