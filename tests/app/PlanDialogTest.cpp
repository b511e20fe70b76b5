// Tools ▸ Plan a survey under Xvfb: on a bundled plan the dialog shows the programme that
// core::planSurvey (the CLI's code) recommends, row by row, with its verdict; a plan that no
// programme meets says so; a bad plan gives the CLI's FILE:LINE text and no programme; the menu
// opens the dialog.

#include <gtest/gtest.h>

#include <QAction>
#include <QFile>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <string>

#include "MainWindow.h"
#include "PlanDialog.h"
#include "core/base/Units.h"
#include "io/TrajectoryTable.h"
#include "text/Wording.h"

namespace apsida::app {
namespace {

const QString kPlans = QStringLiteral(APSIDA_RESOURCES_DIR "/plans/");

TEST(PlanDialog, ShowsTheProgrammeTheCliComputes) {
    PlanDialog dialog;
    dialog.setProperty("quiet", true);
    dialog.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&dialog));
    const QString path = kPlans + QStringLiteral("bystrinskoye-690.csv");
    dialog.setInputs(path, 61.1, 1.1, 0.0, core::SurveyMode::Point);
    ASSERT_TRUE(dialog.compute()) << dialog.errorText().toStdString();

    core::PlanSettings s;
    s.latitude = core::units::degToRad(61.1);
    s.toleranceHorizontal = 1.1;
    const auto expected = core::planSurvey(io::readSurveyTable(path.toStdString()).stations(),
                                           core::defaultToolModel(), s);
    ASSERT_TRUE(expected);
    const auto& stops = expected->programme.stops;
    QTableWidget& t = dialog.table();
    ASSERT_EQ(t.rowCount(), static_cast<int>(stops.size()));
    for (int r = 0; r < t.rowCount(); ++r) {
        const auto& s0 = stops[static_cast<std::size_t>(r)];
        EXPECT_EQ(t.item(r, 1)->text(), QString::number(s0.measuredDepth, 'f', 1));
        EXPECT_EQ(t.item(r, 3)->text(), QString::number(s0.programme.dwell, 'f', 0));
    }
    EXPECT_TRUE(dialog.plan()->meets);
    EXPECT_TRUE(dialog.verdictText().contains(QStringLiteral("meets")))
        << dialog.verdictText().toStdString();
    // The chance within the tolerance, as the CLI prints it (99.3 % for this plan at 1.1 m).
    const QString chance =
        QStringLiteral("Chance within the horizontal tolerance: %1 %.")
            .arg(QString::number(100.0 * core::chanceWithinHorizontal(expected->programme, 1.1),
                                 'f', 1));
    EXPECT_TRUE(dialog.verdictText().contains(chance)) << dialog.verdictText().toStdString();
    EXPECT_FALSE(dialog.verdictText().contains(QStringLiteral("TVD tolerance:")));
}

TEST(PlanDialog, NoProgrammeMeetsAndABadPlan) {
    PlanDialog dialog;
    dialog.setProperty("quiet", true);
    dialog.setInputs(kPlans + QStringLiteral("deviated-2700.csv"), 61.0, 0.05, 0.0,
                     core::SurveyMode::Point);
    ASSERT_TRUE(dialog.compute());
    EXPECT_FALSE(dialog.plan()->meets);
    EXPECT_TRUE(dialog.verdictText().contains(QStringLiteral("No programme")));

    const std::string bad = APSIDA_TEST_DATA_DIR "/survey/md-decreasing.csv";
    dialog.setInputs(QString::fromStdString(bad), 61.0, 1.0, 0.0, core::SurveyMode::Point);
    EXPECT_FALSE(dialog.compute());
    EXPECT_FALSE(dialog.plan());
    EXPECT_TRUE(dialog.errorText().startsWith(QString::fromStdString(bad + ":5:")))
        << dialog.errorText().toStdString();
    EXPECT_EQ(dialog.table().rowCount(), 0);
}

// A plan that core refuses (one row) is said in the user's language, from core's kind and not its
// English (PlanTooFewRows).
TEST(PlanDialog, APlanCoreRefusesIsSaidInTheUsersLanguage) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("one-row.csv"));
    {
        QFile f(path);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write("md_m,inclination_deg,azimuth_deg\n100,5,30\n");
    }
    PlanDialog dialog;
    dialog.setProperty("quiet", true);
    dialog.setInputs(path, 61.0, 1.0, 0.0, core::SurveyMode::Point);
    EXPECT_FALSE(dialog.compute());
    EXPECT_FALSE(dialog.plan());
    EXPECT_EQ(dialog.errorText(),
              QStringLiteral("a plan needs at least two rows (MD, inclination, azimuth)"));
    text::setUiLanguage(QStringLiteral("ru"));
    EXPECT_FALSE(dialog.compute());
    EXPECT_EQ(dialog.errorText(), QStringLiteral("в плане нужно не меньше двух строк (глубина, "
                                                 "зенитный угол, азимут)"));
    EXPECT_EQ(dialog.verdictText(), dialog.errorText());
    text::setUiLanguage(QString());
}

TEST(PlanDialog, TheMenuOpensIt) {
    MainWindow window;
    window.setProperty("quiet", true);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    auto* action = window.findChild<QAction*>(QStringLiteral("planSurvey"));
    ASSERT_NE(action, nullptr);
    action->trigger();
    auto* dialog = window.findChild<PlanDialog*>();
    ASSERT_NE(dialog, nullptr);
    EXPECT_TRUE(dialog->isVisible());
    dialog->close();
}

}  // namespace
}  // namespace apsida::app
