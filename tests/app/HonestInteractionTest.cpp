// Honest interaction (issue 15, item 6): an override that changes other stations says so — the
// stations whose azimuth, inclination or status changed between the run before the job and the run
// after it are marked in the table and named in the status bar, and only they; the Formula column
// marks only a formula override; Cancel stops reading a big log within half a second (a log of
// tests/bench/SyntheticRawLog.h, the bar moving while it reads); Tools ▸ Allan deviation opens on
// the open log and, for a survey log, says it is not static and computes on its longest static
// stretch when asked.

#include <gtest/gtest.h>

#include <QAction>
#include <QElapsedTimer>
#include <QFont>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QUndoStack>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <set>

#include "AllanDialog.h"
#include "AppTestSupport.h"
#include "io/RawLogWriter.h"
#include "tests/bench/SyntheticRawLog.h"
#include "tests/support/StaticRecord.h"

namespace apsida::app {
namespace {

using test::Opened;
using test::waitProcessed;
using views::StationTableModel;

/// The stations other than `edited` whose azimuth (or status) differ between two runs.
std::set<std::size_t> changedBetween(const core::ProcessedRun& a, const core::ProcessedRun& b,
                                     std::size_t edited) {
    std::set<std::size_t> out;
    for (std::size_t i = 0; i < a.run.point.stations.size(); ++i) {
        const auto& x = a.run.point.stations[i];
        const auto& y = b.run.point.stations[i];
        if (i == edited)
            continue;
        if (x.ok != y.ok ||
            (x.ok && std::abs(std::remainder(y.result->azimuth.value - x.result->azimuth.value,
                                             2.0 * std::numbers::pi)) > 1e-4))
            out.insert(i);
    }
    return out;
}

TEST(HonestInteraction, AnOverrideThatChangesOtherStationsSaysSo) {
    Opened o;
    // Near horizontal the quadrant of a station decides its weak neighbours' (resolveQuadrants):
    // the issue's own observation. Every branch of the last stations is tried until one moves a
    // neighbour; the window must name exactly the stations that moved.
    bool found = false;
    for (std::size_t station = 13; station >= 9 && !found; --station) {
        for (const auto choice : {core::QuadrantChoice::Mirror, core::QuadrantChoice::Formula}) {
            const core::ProcessedRun before = o.window.document().run();
            o.window.setStationQuadrant(station, choice);
            ASSERT_TRUE(waitProcessed(o.window));
            const auto expected = changedBetween(before, o.window.document().run(), station);
            EXPECT_EQ(o.window.changedByLastEdit(), expected) << station;
            for (std::size_t i = 0; i < 14; ++i)
                EXPECT_EQ(o.window.stationModel()
                              .data(o.window.stationModel().index(static_cast<int>(i), 0),
                                    StationTableModel::ChangedByEditRole)
                              .toBool(),
                          expected.count(i) == 1)
                    << i;
            if (!expected.empty()) {
                found = true;
                const QString status = o.window.statusText();
                EXPECT_TRUE(status.contains(
                    QStringLiteral("Quadrant of station %1 also changed").arg(station + 1)))
                    << status.toStdString();
                EXPECT_TRUE(
                    status.contains(QStringLiteral("station %1").arg(*expected.begin() + 1)));
                EXPECT_TRUE(status.contains(QStringLiteral("→")));
                break;
            }
            o.window.undoStack().undo();
            ASSERT_TRUE(waitProcessed(o.window));
        }
    }
    EXPECT_TRUE(found) << "no quadrant override of the sample moved a neighbour";
    // An edit that moves nobody else clears the marks.
    o.window.setStationFormula(2, core::FormulaPolicy::Sin);
    ASSERT_TRUE(waitProcessed(o.window));
    EXPECT_TRUE(o.window.changedByLastEdit().empty());
}

TEST(HonestInteraction, TheFormulaColumnMarksOnlyAFormulaOverride) {
    Opened o;
    const int row = 13;
    o.window.setStationQuadrant(row, core::QuadrantChoice::Mirror);
    ASSERT_TRUE(waitProcessed(o.window));
    EXPECT_FALSE(test::cell(o.window, row, StationTableModel::Formula).contains('*'))
        << test::cell(o.window, row, StationTableModel::Formula).toStdString();
    auto& m = o.window.stationModel();
    EXPECT_TRUE(
        m.data(m.index(row, StationTableModel::Azimuth), Qt::FontRole).value<QFont>().bold());
    EXPECT_FALSE(
        m.data(m.index(row, StationTableModel::Formula), Qt::FontRole).value<QFont>().bold());
    EXPECT_TRUE(m.data(m.index(row, StationTableModel::Azimuth), Qt::ToolTipRole)
                    .toString()
                    .contains(QStringLiteral("mirror")));
    o.window.setStationFormula(row, core::FormulaPolicy::Tg);
    ASSERT_TRUE(waitProcessed(o.window));
    EXPECT_TRUE(
        test::cell(o.window, row, StationTableModel::Formula).endsWith(QStringLiteral(" *")));
}

TEST(HonestInteraction, CancelStopsReadingABigLogWithinHalfASecond) {
    namespace fs = std::filesystem;
    const fs::path path = fs::temp_directory_path() / "apsida-gui-big.las";
    // About 80 MB (900 000 rows of the eight curves): read in about a quarter of a second here,
    // in 80 pieces of 1 MiB, each a progress report and a chance to stop.
    io::writeRawLog(path.string(), bench::syntheticRawLog(900000));
    const QString big = QString::fromStdString(path.string());
    Opened o;
    auto* progress = o.window.findChild<QProgressBar*>();
    auto* cancel = o.window.findChild<QPushButton*>(QStringLiteral("cancel"));
    ASSERT_TRUE(progress && cancel);

    // Read to the end: the bar moves through the read's 40 % (not 0 % then 91 %).
    std::set<int> seen;
    const auto watch =
        QObject::connect(progress, &QProgressBar::valueChanged, [&seen](int v) { seen.insert(v); });
    ASSERT_TRUE(o.window.openFile(big));
    ASSERT_TRUE(waitProcessed(o.window));
    QObject::disconnect(watch);
    EXPECT_GE(std::count_if(seen.begin(), seen.end(), [](int v) { return v > 0 && v < 40; }), 10)
        << "the bar did not move while reading";

    // Again, Cancel clicked as soon as the read reports: it stops within half a second.
    o.window.openFile(test::kSample);
    ASSERT_TRUE(waitProcessed(o.window));
    QElapsedTimer stop;
    bool clicked = false;
    int clickedAt = -1;
    const auto early = QObject::connect(progress, &QProgressBar::valueChanged, [&](int v) {
        if (clicked || v <= 0)
            return;
        clicked = true;
        clickedAt = v;
        stop.start();
        cancel->click();
    });
    QSignalSpy done(&o.window, &MainWindow::processed);
    ASSERT_TRUE(o.window.openFile(big));
    ASSERT_TRUE(done.wait(20000));
    QObject::disconnect(early);
    ASSERT_TRUE(clicked);
    EXPECT_LT(clickedAt, 40) << "clicked while reading";
    const qint64 ms = stop.elapsed();
    EXPECT_FALSE(done.takeFirst().at(0).toBool());
    // The bound is the target itself, half a second. Measured on the 2-core build machine with
    // other builds running (load average 8 to 12, four to six jobs per core): 41 to 199 ms over
    // seven runs, 86 ms typical — the reader stops at its next 1 MiB piece, the rest is the wait
    // for a core and the queued signal. 500 ms is 2.5 times the worst seen, so a busy machine
    // does not fail it, and a reader that checks less often than the target asks does.
    ::testing::Test::RecordProperty("cancel_ms", static_cast<int>(ms));
    std::printf("cancel took %lld ms\n", static_cast<long long>(ms));
    EXPECT_LT(ms, 500) << "Cancel took " << ms << " ms";
    EXPECT_EQ(o.window.statusText(), QStringLiteral("Cancelled."));
    EXPECT_EQ(o.window.stationModel().rowCount(), 14) << "the open run stays";
    EXPECT_EQ(o.window.document().log().path, test::kSample.toStdString());
    fs::remove(path);
}

TEST(HonestInteraction, TheAllanToolOpensOnTheLogAndSaysItIsNotStatic) {
    Opened o;
    o.window.allanDialog();
    auto* dialog = o.window.findChild<AllanDialog*>(QStringLiteral("allanDialog"));
    ASSERT_NE(dialog, nullptr);
    auto* record = dialog->findChild<QLineEdit*>(QStringLiteral("record"));
    EXPECT_EQ(record->text().toStdString(), o.window.document().log().path);
    EXPECT_FALSE(dialog->staticCheck().isStatic);
    EXPECT_GT(dialog->staticCheck().frameTurns, 10U) << "14 stations of 5 positions";
    EXPECT_GT(dialog->staticCheck().depthMove, 2000.0);
    auto* warning = dialog->findChild<QLabel*>(QStringLiteral("staticWarning"));
    auto* use = dialog->findChild<QPushButton*>(QStringLiteral("useStretch"));
    ASSERT_TRUE(warning && use);
    EXPECT_TRUE(warning->isVisible());
    EXPECT_TRUE(warning->text().contains(QStringLiteral("not static")))
        << warning->text().toStdString();
    use->click();
    EXPECT_TRUE(dialog->onStretch());
    ASSERT_TRUE(dialog->analysis().has_value());
    const auto& s = o.window.document().log().log.samples;
    const auto& c = dialog->staticCheck();
    EXPECT_EQ(dialog->analysis()->allan.samples, c.end - c.begin);
    // The stretch is static: no frame turn and no depth move inside it.
    core::RawSamples part;
    for (std::size_t i = c.begin; i < c.end; ++i) {
        part.time.push_back(s.time[i]);
        part.depth.push_back(s.depth[i]);
        part.frameAngle.push_back(s.frameAngle[i]);
    }
    EXPECT_TRUE(checkStatic(part).isStatic);
    dialog->close();

    // A static record: no warning.
    AllanDialog quiet;
    quiet.setProperty("quiet", true);
    quiet.show();
    quiet.setInputs(
        QString::fromStdString(apsida::test::writeStaticRecord("apsida-gui-static.las", {600.0})),
        io::StaticCurve::Gyro, 10.0, 600.0);
    ASSERT_TRUE(quiet.compute());
    EXPECT_TRUE(quiet.staticCheck().isStatic);
    EXPECT_FALSE(quiet.findChild<QLabel*>(QStringLiteral("staticWarning"))->isVisible());
}

}  // namespace
}  // namespace apsida::app
