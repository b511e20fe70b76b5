// The plan in the views and beside the run (issue 16, item 2) under Xvfb: a bundled plan computed
// in Tools ▸ Plan a survey shows in the 3D, plan and section views — as many predicted ellipses
// as `apsida-cli plan` writes rows of predicted-accuracy.csv for the same plan, each of the
// semi-major axis (and TVD half-width) the CLI states, within its rounding — with no run open,
// named in the legend; closing the plan removes them; with the sample run open the dialog shows
// the predicted and the achieved figures (the run's own stated accuracy at its TD) and a verdict;
// in Russian its new strings hold no Latin word.

#include <gtest/gtest.h>

#include <QAction>
#include <QFile>
#include <QGroupBox>
#include <QHeaderView>
#include <QLibraryInfo>
#include <QProcess>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTranslator>
#include <algorithm>
#include <cmath>
#include <vector>

#include "AppTestSupport.h"
#include "PlanDialog.h"
#include "core/processing/Processing.h"
#include "support/LatinWords.h"
#include "text/Wording.h"
#include "views/PlanView.h"
#include "views/PlannedPath.h"
#include "views/SectionView.h"
#include "views/TrajectoryView.h"

namespace apsida::app {
namespace {

using test::kSample;
using test::waitProcessed;

const QString kPlan = QStringLiteral(APSIDA_RESOURCES_DIR "/plans/deviated-2700.csv");

struct CsvRow {
    double md, major, tvd;
};

/// predicted-accuracy.csv of `apsida-cli plan` for the plan at 60 N, 8 m horizontal tolerance.
std::vector<CsvRow> cliPrediction() {
    QTemporaryDir dir;
    QProcess cli;
    cli.start(QStringLiteral(APSIDA_CLI),
              {QStringLiteral("plan"), kPlan, QStringLiteral("--latitude"), QStringLiteral("60"),
               QStringLiteral("--tolerance-h"), QStringLiteral("8"), QStringLiteral("--out"),
               dir.path()});
    EXPECT_TRUE(cli.waitForFinished(120000));
    std::vector<CsvRow> rows;
    QFile f(dir.filePath(QStringLiteral("predicted-accuracy.csv")));
    EXPECT_TRUE(f.open(QIODevice::ReadOnly)) << cli.readAllStandardError().toStdString();
    f.readLine();  // the header
    while (!f.atEnd()) {
        const QStringList c = QString::fromUtf8(f.readLine()).trimmed().split(QLatin1Char(','));
        if (c.size() == 5)
            rows.push_back({c[0].toDouble(), c[1].toDouble(), c[4].toDouble()});
    }
    return rows;
}

/// The largest distance of an outline's points from its centre (its drawn semi-major axis).
template <typename Outline, typename Centre>
double drawnSemiMajor(const Outline& outline, const Centre& c) {
    double r = 0.0;
    for (const auto& p : outline)
        r = std::max(r, std::hypot(p[0] - c[0], p[1] - c[1]));
    return r;
}

struct Views {
    views::TrajectoryView* trajectory;
    views::PlanView* plan;
    views::SectionView* section;
};

Views viewsOf(MainWindow& w) {
    return {qobject_cast<views::TrajectoryView*>(w.viewByName(QStringLiteral("trajectory"))),
            qobject_cast<views::PlanView*>(w.viewByName(QStringLiteral("plan"))),
            qobject_cast<views::SectionView*>(w.viewByName(QStringLiteral("section")))};
}

/// Tools ▸ Plan a survey on `plan` (the deviated well at 60 N, 8 m, point survey by default).
PlanDialog* openPlanner(MainWindow& w, const QString& plan = kPlan, double latitude = 60.0,
                        double tolerance = 8.0, core::SurveyMode mode = core::SurveyMode::Point) {
    auto* action = w.findChild<QAction*>(QStringLiteral("planSurvey"));
    EXPECT_NE(action, nullptr);
    action->trigger();
    PlanDialog* dialog = w.planner();
    EXPECT_NE(dialog, nullptr);
    dialog->setProperty("quiet", true);
    dialog->setInputs(plan, latitude, tolerance, 0.0, mode);
    EXPECT_TRUE(dialog->compute()) << dialog->errorText().toStdString();
    return dialog;
}

TEST(PlanOverlay, ThePlanInTheViewsAsTheCliPredictsIt) {
    const std::vector<CsvRow> csv = cliPrediction();
    ASSERT_GE(csv.size(), 3u);

    MainWindow window;
    window.setProperty("quiet", true);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    PlanDialog* dialog = openPlanner(window);
    ASSERT_TRUE(dialog->plan());
    const Views v = viewsOf(window);
    ASSERT_TRUE(v.trajectory && v.plan && v.section);

    // No run open: the plan alone, every predicted point an ellipse (a point survey's stations).
    const auto& plan = v.plan->scene();
    ASSERT_EQ(plan.plannedEllipseCount(), csv.size());
    EXPECT_EQ(v.section->scene().plannedEllipseCount(), csv.size());
    EXPECT_EQ(plan.ellipseCount(), 0u);
    const auto& scene = v.trajectory->scene();
    ASSERT_EQ(scene.plannedRings().size(), csv.size());
    const double xPlan = plan.ellipseExaggeration(), x3d = scene.ellipseExaggeration();
    EXPECT_GE(xPlan, 1.0);
    EXPECT_DOUBLE_EQ(xPlan, x3d);
    EXPECT_TRUE(plan.plannedLabel().startsWith(QStringLiteral("planned, predicted 95 %")))
        << plan.plannedLabel().toStdString();
    bool captioned = false;
    for (const auto& box : v.trajectory->textBoxes())
        captioned |= box.text.startsWith(QStringLiteral("planned (dashed), predicted 95 %"));
    EXPECT_TRUE(captioned);
    for (std::size_t i = 0; i < csv.size(); ++i) {
        // Rounding: the CSV's 3 decimals; the outline's 48 points lie within cos(π/48) of the
        // axis.
        const double tolerance = 0.0006 + 0.003 * csv[i].major;
        EXPECT_NEAR(drawnSemiMajor(plan.plannedOutlines()[i], plan.plannedCentres()[i]) / xPlan,
                    csv[i].major, tolerance)
            << "plan view, MD " << csv[i].md;
        EXPECT_NEAR(drawnSemiMajor(scene.plannedRings()[i], scene.plannedCentres()[i]) / x3d,
                    csv[i].major, tolerance)
            << "3D, MD " << csv[i].md;
        EXPECT_NEAR(scene.plannedBars()[i] / x3d, csv[i].tvd, 0.0006)
            << "TVD bar, MD " << csv[i].md;
    }
    // The ellipses grow down the well (relative to the first station: none there).
    EXPECT_NEAR(csv.front().major, 0.0, 1e-9);
    EXPECT_GT(csv.back().major, csv[1].major);

    // View ▸ Planned survey off and on.
    auto* toggle = window.findChild<QAction*>(QStringLiteral("showPlan"));
    ASSERT_NE(toggle, nullptr);
    EXPECT_TRUE(toggle->isEnabled());
    toggle->setChecked(false);
    EXPECT_EQ(plan.plannedEllipseCount(), 0u);
    EXPECT_TRUE(scene.plannedRings().empty());
    toggle->setChecked(true);
    EXPECT_EQ(plan.plannedEllipseCount(), csv.size());

    // Closing the plan removes it from every view.
    dialog->findChild<QPushButton*>(QStringLiteral("closePlan"))->click();
    EXPECT_FALSE(dialog->plan());
    EXPECT_EQ(plan.plannedEllipseCount(), 0u);
    EXPECT_EQ(v.section->scene().plannedEllipseCount(), 0u);
    EXPECT_TRUE(scene.plannedRings().empty());
    EXPECT_FALSE(toggle->isEnabled());
}

// A continuous plan in the views: its every station (initial, the ones between, closing) and
// its continuous points thinned to at most 20 get an ellipse, each on the planned path at its MD,
// as large as the plan predicts there (the predicted points' own covariance, not a run's).
TEST(PlanOverlay, AContinuousPlanInTheViews) {
    MainWindow window;
    window.setProperty("quiet", true);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    PlanDialog* dialog =
        openPlanner(window, QStringLiteral(APSIDA_RESOURCES_DIR "/plans/bystrinskoye-690.csv"),
                    61.1, 1.1, core::SurveyMode::Continuous);
    ASSERT_TRUE(dialog != nullptr && dialog->plan());
    const core::SurveyPlan& plan = *dialog->plan();
    ASSERT_EQ(plan.mode, core::SurveyMode::Continuous);
    const auto& stops = plan.programme.stops;
    const auto& predicted = plan.programme.accuracy;
    ASSERT_GE(stops.size(), 2u);
    ASSERT_GT(predicted.size(), stops.size() + 20) << "continuous points between the stations";

    const Views v = viewsOf(window);
    const auto& planScene = v.plan->scene();
    const auto& scene = v.trajectory->scene();
    const std::size_t drawn = planScene.plannedEllipseCount();
    EXPECT_EQ(scene.plannedRings().size(), drawn);
    EXPECT_EQ(v.section->scene().plannedEllipseCount(), drawn);
    EXPECT_GE(drawn, stops.size());
    EXPECT_LE(drawn, stops.size() + 20 + 1);

    // Each drawn ellipse: at a predicted point's MD on the planned path, its size the plan's.
    const views::PlannedPath path = views::plannedPath(dialog->rows(), plan);
    ASSERT_EQ(path.points.size(), drawn);
    const double k = planScene.ellipseExaggeration();
    std::size_t stations = 0;
    for (std::size_t i = 0; i < drawn; ++i) {
        const double md = path.points[i].station.measuredDepth;
        const auto at = std::find_if(predicted.begin(), predicted.end(),
                                     [&](const auto& p) { return p.measuredDepth == md; });
        ASSERT_NE(at, predicted.end()) << md;
        EXPECT_TRUE(path.covariance[i].isApprox(at->covariance)) << md;
        EXPECT_NEAR(planScene.plannedCentres()[i][0], path.points[i].east, 1e-9) << md;
        EXPECT_NEAR(planScene.plannedCentres()[i][1], path.points[i].north, 1e-9) << md;
        const double major =
            drawnSemiMajor(planScene.plannedOutlines()[i], planScene.plannedCentres()[i]) / k;
        EXPECT_NEAR(major, at->accuracy.horizontal.semiMajor,
                    0.0006 + 0.003 * at->accuracy.horizontal.semiMajor)
            << md;
        stations += std::any_of(stops.begin(), stops.end(), [&](const auto& s) {
            return std::abs(s.measuredDepth - md) < 0.5;
        });
    }
    EXPECT_EQ(stations, stops.size()) << "every station of the programme has its ellipse";
}

TEST(PlanOverlay, PredictedBesideAchievedWithTheSampleRun) {
    test::Opened o;
    MainWindow& window = o.window;
    PlanDialog* dialog = openPlanner(window);
    const Views v = viewsOf(window);
    // Both drawn, under one exaggeration.
    EXPECT_EQ(v.plan->scene().plannedEllipseCount(), dialog->plan()->programme.accuracy.size());
    EXPECT_EQ(v.plan->scene().ellipseCount(), 14u);
    EXPECT_EQ(v.trajectory->scene().ellipseCount(), 14u);
    EXPECT_EQ(v.trajectory->scene().plannedRings().size(),
              dialog->plan()->programme.accuracy.size());

    ASSERT_TRUE(dialog->comparison());
    const core::ProcessedRun& run = window.document().run();
    const core::PlanComparison& c = *dialog->comparison();
    EXPECT_DOUBLE_EQ(c.td.measuredDepth, run.trajectory.back().station.measuredDepth);
    EXPECT_FALSE(c.reachedPlanTd);  // the sample ends at 2600 m, the plan at 2700 m
    QTableWidget& t = dialog->comparisonTable();
    ASSERT_EQ(t.rowCount(), 1 + static_cast<int>(c.stations.size()));
    EXPECT_GE(c.stations.size(), 2u);
    // The achieved figures are the run's own stated accuracy at its TD.
    const core::PointAccuracy& td = run.accuracy.back();
    EXPECT_EQ(t.item(0, 2)->text(), QString::number(td.horizontal.semiMajor, 'f', 3));
    EXPECT_EQ(t.item(0, 4)->text(), QString::number(td.horizontal.semiMinor, 'f', 3));
    EXPECT_EQ(t.item(0, 6)->text(), QString::number(td.vertical95, 'f', 3));
    // The predicted at each planned station it reached are the plan's own.
    const auto& predicted = dialog->plan()->programme.accuracy;
    for (std::size_t i = 0; i < c.stations.size(); ++i) {
        const auto found = std::find_if(predicted.begin(), predicted.end(), [&](const auto& x) {
            return x.measuredDepth == c.stations[i].measuredDepth;
        });
        ASSERT_NE(found, predicted.end()) << c.stations[i].measuredDepth;
        const auto& p = *found;
        EXPECT_GE(p.measuredDepth, run.trajectory.front().station.measuredDepth);
        EXPECT_LE(p.measuredDepth, run.trajectory.back().station.measuredDepth);
        EXPECT_NEAR(c.stations[i].semiMajor.predicted, p.accuracy.horizontal.semiMajor, 1e-9);
        EXPECT_EQ(t.item(static_cast<int>(i) + 1, 1)->text(),
                  QString::number(p.accuracy.horizontal.semiMajor, 'f', 3));
    }
    EXPECT_NE(c.verdict, core::PlanVerdict::NoTolerance);
    const QString verdict = dialog->comparisonText();
    EXPECT_TRUE(verdict.contains(c.verdict == core::PlanVerdict::Met
                                     ? QStringLiteral("the run met the plan's tolerance")
                                     : QStringLiteral("did not meet the plan's tolerance")))
        << verdict.toStdString();
    EXPECT_TRUE(verdict.contains(QStringLiteral("stops short")));

    // A new plan replaces the old one in the views and in the comparison.
    dialog->setInputs(QStringLiteral(APSIDA_RESOURCES_DIR "/plans/vertical-top-build-60.csv"), 60.0,
                      5.0, 0.0, core::SurveyMode::Point);
    ASSERT_TRUE(dialog->compute());
    EXPECT_EQ(v.plan->scene().plannedEllipseCount(), dialog->plan()->programme.accuracy.size());
    ASSERT_TRUE(dialog->comparison());
    EXPECT_EQ(dialog->comparison()->stations.size() + 1,
              static_cast<std::size_t>(dialog->comparisonTable().rowCount()));
    // Tools ▸ Close the plan.
    window.findChild<QAction*>(QStringLiteral("closePlan"))->trigger();
    EXPECT_EQ(v.plan->scene().plannedEllipseCount(), 0u);
    EXPECT_EQ(v.plan->scene().ellipseCount(), 14u);
    EXPECT_FALSE(dialog->comparison());
}

TEST(PlanOverlay, RussianHoldsNoLatinWord) {
    QTranslator ours, qt;
    ASSERT_TRUE(ours.load(QStringLiteral(":/i18n/apsida_ru.qm")));
    (void)qt.load(QLocale(QLocale::Russian), QStringLiteral("qtbase"), QStringLiteral("_"),
                  QLibraryInfo::path(QLibraryInfo::TranslationsPath));
    QCoreApplication::installTranslator(&ours);
    QCoreApplication::installTranslator(&qt);
    text::setUiLanguage(QStringLiteral("ru"));
    {
        test::Opened o;
        PlanDialog* dialog = openPlanner(o.window);
        const Views v = viewsOf(o.window);
        QStringList strings{dialog->comparisonText(), v.plan->scene().plannedLabel()};
        for (const auto& box : v.trajectory->textBoxes())
            strings << box.text;
        for (const auto* g : dialog->findChildren<QGroupBox*>())
            strings << g->title();
        for (const auto* b : dialog->findChildren<QPushButton*>())
            strings << b->text();
        for (const char* name : {"showPlan", "closePlan", "planSurvey"})
            strings << o.window.findChild<QAction*>(QString::fromLatin1(name))->text();
        QTableWidget& t = dialog->comparisonTable();
        for (int c = 0; c < t.columnCount(); ++c)
            strings << t.horizontalHeaderItem(c)->text();
        for (int r = 0; r < t.rowCount(); ++r)
            for (int c = 0; c < t.columnCount(); ++c)
                strings << t.item(r, c)->text();
        EXPECT_FALSE(dialog->comparisonText().isEmpty());
        for (const QString& s : strings) {
            const auto latin = apsida::test::latinWordsOutside(s.toStdString());
            EXPECT_TRUE(latin.empty()) << s.toStdString() << ": " << *latin.begin();
        }
    }
    text::setUiLanguage(QString());
    QCoreApplication::removeTranslator(&qt);
    QCoreApplication::removeTranslator(&ours);
}

/// docs/screenshots/desktop-plan-*.png: with APSIDA_PLAN_SCREENSHOTS naming a folder (and
/// APSIDA_PLAN_SCREENSHOTS_LANG en or ru), the whole screen (`import -window root`) with the sample
/// run and the deviated plan in the plan and 3D views, and the dialog's predicted against
/// achieved. Skipped without it (it writes files, it checks nothing the tests above do not).
TEST(PlanOverlay, Screenshots) {
    const QString folder = qEnvironmentVariable("APSIDA_PLAN_SCREENSHOTS");
    if (folder.isEmpty())
        GTEST_SKIP() << "APSIDA_PLAN_SCREENSHOTS not set";
    const QString lang = qEnvironmentVariable("APSIDA_PLAN_SCREENSHOTS_LANG", QStringLiteral("en"));
    QTranslator ours, qt;
    if (lang == QStringLiteral("ru")) {
        ASSERT_TRUE(ours.load(QStringLiteral(":/i18n/apsida_ru.qm")));
        (void)qt.load(QLocale(QLocale::Russian), QStringLiteral("qtbase"), QStringLiteral("_"),
                      QLibraryInfo::path(QLibraryInfo::TranslationsPath));
        QCoreApplication::installTranslator(&ours);
        QCoreApplication::installTranslator(&qt);
        text::setUiLanguage(QStringLiteral("ru"));
    }
    {
        test::Opened o;
        MainWindow& w = o.window;
        w.setGeometry(0, 0, 1280, 1000);
        PlanDialog* dialog = openPlanner(w);
        const auto shoot = [&](const QString& name) {
            for (int i = 0; i < 20; ++i)
                QTest::qWait(50);
            const QString file = folder + QStringLiteral("/desktop-plan-%1-%2.png").arg(name, lang);
            ASSERT_EQ(QProcess::execute(QStringLiteral("import"),
                                        {QStringLiteral("-window"), QStringLiteral("root"), file}),
                      0);
        };
        dialog->move(340, 120);
        dialog->resize(920, 860);
        shoot(QStringLiteral("compare"));
        dialog->hide();
        w.viewTabs().setCurrentIndex(1);
        shoot(QStringLiteral("view"));
        w.viewTabs().setCurrentIndex(0);
        shoot(QStringLiteral("3d"));
    }
    if (lang == QStringLiteral("ru")) {
        text::setUiLanguage(QString());
        QCoreApplication::removeTranslator(&qt);
        QCoreApplication::removeTranslator(&ours);
    }
}

}  // namespace
}  // namespace apsida::app
