// The whole run on screen (issue 15, item 2): the run summary states what the CLI prints — the
// stations solved and rejected, each continuous span with its closure (misfit ± σ, the
// initial-azimuth correction, σA at its end), the in/out verdict, the QC and warning counts, the
// 95 % ellipse and TVD at TD (ProcessedRun::accuracy.back()); the continuous points have a table
// of their own; the messages list every warning with its time, and a click takes the raw log
// there; all of them follow each reprocessing.

#include <gtest/gtest.h>

#include <QTableView>
#include <cmath>

#include "AppTestSupport.h"
#include "core/base/Units.h"
#include "views/ContinuousTableModel.h"
#include "views/MessagesModel.h"
#include "views/RawLogView.h"
#include "views/RunSummaryPanel.h"
#include "views/TrajectoryView.h"

namespace apsida::app {
namespace {

using test::Opened;
using test::waitProcessed;

QString deg(double rad, int decimals) {
    return QString::number(core::units::radToDeg(rad), 'f', decimals);
}

TEST(RunPanels, ThePointSurveysSummaryStatesTheStationsAndTheBottomHoleAccuracy) {
    Opened o;
    const auto& run = o.window.document().run();
    views::RunSummaryPanel& s = o.window.summary();
    EXPECT_EQ(s.text(QStringLiteral("stations")), QStringLiteral("14 solved, 0 rejected"));
    EXPECT_TRUE(s.text(QStringLiteral("spans")).startsWith(QStringLiteral("none")));
    ASSERT_FALSE(run.accuracy.empty());
    const auto& a = run.accuracy.back();
    EXPECT_TRUE(s.text(QStringLiteral("ellipse"))
                    .contains(QStringLiteral("%1 × %2 m")
                                  .arg(a.horizontal.semiMajor, 0, 'f', 2)
                                  .arg(a.horizontal.semiMinor, 0, 'f', 2)))
        << s.text(QStringLiteral("ellipse")).toStdString();
    EXPECT_TRUE(s.text(QStringLiteral("tvd"))
                    .contains(QStringLiteral("± %1 m").arg(a.vertical95, 0, 'f', 2)));
    EXPECT_EQ(s.text(QStringLiteral("warnings")),
              QString::number(o.window.messagesModel().rowCount()));
    EXPECT_EQ(o.window.continuousModel().rowCount(), 0);

    // An excluded station: the summary follows the reprocessing.
    o.window.setStationExcluded(3, true);
    ASSERT_TRUE(waitProcessed(o.window));
    EXPECT_EQ(s.text(QStringLiteral("stations")), QStringLiteral("13 solved, 1 rejected"));
}

TEST(RunPanels, AContinuousRunShowsItsPointsAndItsClosure) {
    Opened o(test::simulatedLog("bystrinskoye"));
    const auto& run = o.window.document().run();
    std::size_t points = 0;
    const core::ContinuousResult* first = nullptr;
    for (const auto& c : run.run.continuous)
        if (c.solved && c.result) {
            points += c.result->points.size();
            first = first ? first : &*c.result;
        }
    ASSERT_NE(first, nullptr) << "the scenario has a continuous span";
    ASSERT_GT(points, 10U);
    views::ContinuousTableModel& m = o.window.continuousModel();
    ASSERT_EQ(m.rowCount(), static_cast<int>(points));
    const auto& p0 = first->points.front();
    EXPECT_EQ(m.data(m.index(0, views::ContinuousTableModel::Depth), Qt::DisplayRole).toString(),
              QString::number(p0.measuredDepth, 'f', 2));
    EXPECT_EQ(m.data(m.index(0, views::ContinuousTableModel::Azimuth), Qt::DisplayRole).toString(),
              deg(p0.azimuth, 2));
    EXPECT_EQ(
        m.data(m.index(0, views::ContinuousTableModel::SigmaAzimuth), Qt::DisplayRole).toString(),
        deg(p0.azimuthSigma, 3));

    const QString spans = o.window.summary().text(QStringLiteral("spans"));
    ASSERT_TRUE(first->closure.closed);
    EXPECT_TRUE(
        spans.contains(QStringLiteral("misfit %1 ± %2°")
                           .arg(deg(first->closure.misfit, 3), deg(first->closure.misfitSigma, 3))))
        << spans.toStdString();
    EXPECT_TRUE(spans.contains(deg(-first->closure.initialAzimuthCorrection, 3)));
    EXPECT_TRUE(spans.contains(
        QStringLiteral("σA at the end %1°").arg(deg(first->points.back().azimuthSigma, 3))));
    EXPECT_TRUE(o.window.tableTabs().tabText(1).contains(QString::number(points)));

    // A continuous point selected is shown in the views: the 3D marker at its MD, the raw log
    // centred on its time.
    auto* trajectory = qobject_cast<views::TrajectoryView*>(o.window.viewByName("trajectory"));
    auto* raw = qobject_cast<views::RawLogView*>(o.window.viewByName("raw-log"));
    ASSERT_TRUE(trajectory && raw);
    const int row = m.rowCount() / 2;
    o.window.continuousTable().selectRow(row);
    const double md =
        m.data(m.index(row, 0), views::ContinuousTableModel::MeasuredDepthRole).toDouble();
    const double t = m.data(m.index(row, 0), views::ContinuousTableModel::TimeRole).toDouble();
    ASSERT_TRUE(trajectory->highlight().measuredDepth);
    EXPECT_DOUBLE_EQ(*trajectory->highlight().measuredDepth, md);
    EXPECT_TRUE(trajectory->scene().highlightShown());
    const auto range = raw->timeRange();
    EXPECT_NEAR(0.5 * (range[0] + range[1]), t, 1e-6);
}

TEST(RunPanels, MessagesListEveryWarningAndTakeTheRawLogToItsTime) {
    Opened o;
    const run::Run& run = o.window.document().processed();
    std::size_t expected = run.warnings.size() + run.result.qc.flags.size();
    for (const auto& s : run.result.run.point.stations)
        expected += s.flags.size() + (s.ok ? 0 : 1);
    views::MessagesModel& m = o.window.messagesModel();
    ASSERT_EQ(m.rowCount(), static_cast<int>(expected));
    ASSERT_GT(m.rowCount(), 0) << "the sample has flagged stations";
    // Every reader warning is there with its text.
    for (std::size_t i = 0; i < run.warnings.size(); ++i)
        EXPECT_EQ(m.messages()[i].text, QString::fromStdString(run.warnings[i].text));
    int timed = -1;
    for (int r = 0; r < m.rowCount() && timed < 0; ++r)
        if (m.data(m.index(r, 0), views::MessagesModel::TimeRole).isValid())
            timed = r;
    ASSERT_GE(timed, 0);
    const double t = m.data(m.index(timed, 0), views::MessagesModel::TimeRole).toDouble();
    auto* raw = qobject_cast<views::RawLogView*>(o.window.viewByName("raw-log"));
    raw->setTimeRange(0.0, 50.0);
    emit o.window.messagesTable().clicked(m.index(timed, 2));
    EXPECT_EQ(o.window.viewTabs().currentWidget(), raw);
    const auto range = raw->timeRange();
    EXPECT_NEAR(0.5 * (range[0] + range[1]), t, 1e-6);
    EXPECT_NEAR(range[1] - range[0], 50.0, 1e-6) << "the zoom is kept";
}

TEST(RunPanels, AnInRunOutRunPairCountsItsExpectedBand) {
    // The bundled pair (sample-inout.las): the verdict against the acceptance, then the count
    // inside the band the run's budget expects (core::expectComparison).
    Opened o(QStringLiteral(APSIDA_RESOURCES_DIR "/samples/sample-inout.las"));
    const auto& run = o.window.document().run();
    ASSERT_GT(run.comparison.size(), 60U);
    int inside = 0;
    for (const core::ComparisonRow& r : run.comparison)
        inside += r.expectedStated && r.withinExpected ? 1 : 0;
    const QString text = o.window.summary().text(QStringLiteral("inout"));
    EXPECT_TRUE(text.contains(QStringLiteral("%1 of %2 within the expected ±2σ of both runs")
                                  .arg(inside)
                                  .arg(run.comparison.size())))
        << text.toStdString();
    EXPECT_TRUE(text.contains(QStringLiteral("depths within the acceptance")))
        << text.toStdString();
}

}  // namespace
}  // namespace apsida::app
