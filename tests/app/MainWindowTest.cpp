// The desktop app as a user drives it, under Xvfb with QTest (design.md "Tests"): open the bundled
// sample (resources/samples/sample-stations.las, 14 stations), the station table has its rows;
// changing a station's formula changes its azimuth and the trajectory, undo restores them; a
// station left out and brought back; a project saved and reopened gives the same table; a
// refused log says so and leaves the open run as it was.

#include <gtest/gtest.h>

#include <QAction>
#include <QFile>
#include <QFileInfo>
#include <QSignalSpy>
#include <QTableView>
#include <QTest>
#include <QUndoStack>
#include <cmath>
#include <filesystem>

#include "MainWindow.h"
#include "core/base/Units.h"
#include "io/ProjectFile.h"
#include "views/PlanView.h"
#include "views/SectionView.h"
#include "views/StationTableModel.h"
#include "views/TrajectoryView.h"

namespace apsida::app {
namespace {

namespace fs = std::filesystem;
using views::StationTableModel;

const QString kSample = QStringLiteral(APSIDA_RESOURCES_DIR "/samples/sample-stations.las");

/// Waits for the job the window runs to end; true when it succeeded.
bool waitProcessed(MainWindow& w, int timeoutMs = 60000) {
    QSignalSpy spy(&w, &MainWindow::processed);
    if (!w.busy())
        return false;
    if (!spy.wait(timeoutMs))
        return false;
    return spy.takeFirst().at(0).toBool();
}

QString cell(const MainWindow& w, int row, int column) {
    auto& model = const_cast<MainWindow&>(w).stationModel();
    return model.data(model.index(row, column), Qt::DisplayRole).toString();
}

/// Every displayed cell of the table, row by row.
QStringList tableText(const MainWindow& w) {
    QStringList out;
    auto& model = const_cast<MainWindow&>(w).stationModel();
    for (int r = 0; r < model.rowCount(); ++r) {
        QStringList row;
        for (int c = 0; c < model.columnCount(); ++c)
            row << cell(w, r, c);
        out << row.join('|');
    }
    return out;
}

struct Opened {
    MainWindow window;
    Opened() {
        window.setProperty("quiet", true);  // no message boxes in tests
        window.show();
        EXPECT_TRUE(QTest::qWaitForWindowExposed(&window));
        EXPECT_TRUE(window.openFile(kSample));
        EXPECT_TRUE(waitProcessed(window));
    }
};

TEST(MainWindow, OpensTheSampleWithItsStations) {
    Opened o;
    EXPECT_EQ(o.window.stationModel().rowCount(), 14);
    for (int r = 0; r < 14; ++r)
        EXPECT_EQ(cell(o.window, r, StationTableModel::Status), QStringLiteral("ok")) << r;
    EXPECT_EQ(cell(o.window, 0, StationTableModel::Depth), QStringLiteral("50.00"));
    EXPECT_EQ(o.window.document().run().trajectory.size(), 14U);
    for (const char* name :
         {"trajectory", "plan", "section", "azimuth-error", "whipstock", "raw-log", "stations"})
        EXPECT_NE(o.window.viewByName(QString::fromLatin1(name)), nullptr) << name;
}

// View ▸ Error ellipses: the run carries its covariance, the 3D, plan and section views draw its
// ellipses, and the menu switches all three off and on again.
TEST(MainWindow, EllipsesOfTheRunInTheViewsAndTheirSwitch) {
    Opened o;
    EXPECT_EQ(o.window.document().run().positionCovariance.size(), 14U);
    auto* trajectory = qobject_cast<views::TrajectoryView*>(o.window.viewByName("trajectory"));
    auto* plan = qobject_cast<views::PlanView*>(o.window.viewByName("plan"));
    auto* section = qobject_cast<views::SectionView*>(o.window.viewByName("section"));
    ASSERT_TRUE(trajectory && plan && section);
    auto* action = o.window.findChild<QAction*>(QStringLiteral("showEllipses"));
    ASSERT_NE(action, nullptr);
    action->setChecked(true);
    EXPECT_EQ(trajectory->scene().ellipseCount(), 14U);
    EXPECT_EQ(plan->scene().ellipseCount(), 14U);
    EXPECT_EQ(section->scene().ellipseCount(), 14U);
    action->setChecked(false);
    EXPECT_FALSE(plan->showEllipses());
    EXPECT_EQ(trajectory->scene().ellipseCount(), 0U);
    EXPECT_EQ(plan->scene().ellipseCount(), 0U);
    EXPECT_EQ(section->scene().ellipseCount(), 0U);
    action->setChecked(true);  // the choice is remembered: leave it as the default
    EXPECT_EQ(plan->scene().ellipseCount(), 14U);
}

TEST(MainWindow, FormulaChangeMovesTheStationAndTheTrajectoryAndUndoRestores) {
    Opened o;
    const int row = 6;  // 1200 m, 62°: sin and ML differ by a few hundredths of a degree
    const QString azimuth = cell(o.window, row, StationTableModel::Azimuth);
    const double east = o.window.document().run().trajectory.back().east;
    o.window.setStationFormula(static_cast<std::size_t>(row), core::FormulaPolicy::Ml);
    ASSERT_TRUE(waitProcessed(o.window));
    const auto& st = o.window.document().run().run.point.stations[row];
    ASSERT_TRUE(st.ok);
    EXPECT_EQ(st.result->formula, core::AzimuthFormula::Ml);
    EXPECT_NE(cell(o.window, row, StationTableModel::Azimuth), azimuth);
    EXPECT_TRUE(cell(o.window, row, StationTableModel::Formula).startsWith(QStringLiteral("ml")));
    EXPECT_NE(o.window.document().run().trajectory.back().east, east);

    o.window.undoStack().undo();
    ASSERT_TRUE(waitProcessed(o.window));
    EXPECT_EQ(cell(o.window, row, StationTableModel::Azimuth), azimuth);
    EXPECT_DOUBLE_EQ(o.window.document().run().trajectory.back().east, east);
    o.window.undoStack().redo();
    ASSERT_TRUE(waitProcessed(o.window));
    EXPECT_NE(cell(o.window, row, StationTableModel::Azimuth), azimuth);
}

// Station ▸ Quadrant: the 89° station set to the mirror shows 180° − A in the table and moves the
// bottom of the trajectory; undo gives the run's branch back.
TEST(MainWindow, QuadrantOverrideIsUndoable) {
    Opened o;
    const int row = 13;
    const double before = cell(o.window, row, StationTableModel::Azimuth).toDouble();
    const double east = o.window.document().run().trajectory.back().east;
    o.window.setStationQuadrant(static_cast<std::size_t>(row), core::QuadrantChoice::Mirror);
    ASSERT_TRUE(waitProcessed(o.window));
    const double after = cell(o.window, row, StationTableModel::Azimuth).toDouble();
    EXPECT_NEAR(std::remainder(after - (180.0 - before), 360.0), 0.0, 0.02);
    EXPECT_NE(o.window.document().run().trajectory.back().east, east);
    EXPECT_EQ(o.window.document().overrideOf(row).quadrant, core::QuadrantChoice::Mirror);
    o.window.undoStack().undo();
    ASSERT_TRUE(waitProcessed(o.window));
    EXPECT_DOUBLE_EQ(cell(o.window, row, StationTableModel::Azimuth).toDouble(), before);
    EXPECT_FALSE(o.window.document().overrideOf(row).quadrant);
}

TEST(MainWindow, ExcludeAStationAndAPosition) {
    Opened o;
    o.window.setStationExcluded(3, true);
    ASSERT_TRUE(waitProcessed(o.window));
    EXPECT_EQ(cell(o.window, 3, StationTableModel::Status), QStringLiteral("rejected"));
    EXPECT_EQ(o.window.document().run().trajectory.size(), 13U);
    o.window.setPositionExcluded(5, 4, true);
    ASSERT_TRUE(waitProcessed(o.window));
    EXPECT_EQ(cell(o.window, 5, StationTableModel::Positions), QStringLiteral("4"));
    o.window.undoStack().undo();
    ASSERT_TRUE(waitProcessed(o.window));
    o.window.undoStack().undo();
    ASSERT_TRUE(waitProcessed(o.window));
    EXPECT_EQ(cell(o.window, 3, StationTableModel::Status), QStringLiteral("ok"));
    EXPECT_EQ(cell(o.window, 5, StationTableModel::Positions), QStringLiteral("5"));
}

TEST(MainWindow, ProjectSavedAndReopenedGivesTheSameTable) {
    const fs::path dir = fs::temp_directory_path() / "apsida-gui-project";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const QString project = QString::fromStdString((dir / "sample.apsida").string());
    QStringList before;
    {
        Opened o;
        o.window.setStationFormula(2, core::FormulaPolicy::Sin);
        ASSERT_TRUE(waitProcessed(o.window));
        o.window.setStationExcluded(9, true);
        ASSERT_TRUE(waitProcessed(o.window));
        io::ProjectSettings s = o.window.document().settings();
        s.estimator = core::RateEstimator::Corrected;
        o.window.setSettings(s);
        ASSERT_TRUE(waitProcessed(o.window));
        ASSERT_TRUE(o.window.saveProject(project));
        before = tableText(o.window);
    }
    MainWindow again;
    again.setProperty("quiet", true);
    again.show();
    ASSERT_TRUE(again.openFile(project));
    ASSERT_TRUE(waitProcessed(again));
    EXPECT_EQ(tableText(again), before);
    EXPECT_EQ(again.document().settings().estimator, core::RateEstimator::Corrected);
    EXPECT_EQ(again.document().projectPath(), project);
}

TEST(MainWindow, ExportsThePassport) {
    Opened o;
    const QString pdf =
        QString::fromStdString((fs::temp_directory_path() / "apsida-gui-passport.pdf").string());
    QFile::remove(pdf);
    ASSERT_TRUE(o.window.exportPassport(pdf, QStringLiteral("ru")));
    QFile f(pdf);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    EXPECT_TRUE(f.read(5).startsWith("%PDF-"));
    EXPECT_GT(f.size(), 20000);
}

TEST(MainWindow, ExportsFromTheMenu) {
    Opened o;
    for (const char* format : {"csv", "las", "witsml", "json"}) {
        const QString path = QString::fromStdString(
            (fs::temp_directory_path() / ("apsida-gui-export." + std::string(format))).string());
        QFile::remove(path);
        ASSERT_TRUE(o.window.exportData(path, QString::fromLatin1(format))) << format;
        EXPECT_GT(QFileInfo(path).size(), 500) << format;
    }
}

TEST(MainWindow, ALatitudeChangeReprocessesWithoutReadingTheLogAgain) {
    // The latitude is a processing setting (run::processingSettings): the log keeps its LATI and
    // is not read again; the passport and result.json state both.
    Opened o;
    const auto log = o.window.document().logPointer();
    const double azimuth = o.window.document().run().run.point.stations[5].result->azimuth.value;
    io::ProjectSettings s = o.window.document().settings();
    s.latitudeDeg = 52.0;
    o.window.setSettings(s);
    ASSERT_TRUE(waitProcessed(o.window));
    EXPECT_EQ(o.window.document().logPointer(), log) << "the log was read again";
    EXPECT_DOUBLE_EQ(o.window.document().log().log.site.latitude, 60.0 * core::units::kDegree);
    EXPECT_DOUBLE_EQ(o.window.document().processed().site.latitude, 52.0 * core::units::kDegree);
    EXPECT_TRUE(o.window.document().processed().description.latitudeFromSettings);
    EXPECT_NE(o.window.document().run().run.point.stations[5].result->azimuth.value, azimuth);
    o.window.undoStack().undo();
    ASSERT_TRUE(waitProcessed(o.window));
    EXPECT_DOUBLE_EQ(o.window.document().run().run.point.stations[5].result->azimuth.value,
                     azimuth);
}

TEST(MainWindow, AProjectGivesALatitudeToALogWithout) {
    const fs::path dir = fs::temp_directory_path() / "apsida-gui-latitude";
    fs::create_directories(dir);
    io::Project project;
    project.logPath = APSIDA_TEST_DATA_DIR "/rawlog/bad/no-latitude.las";
    project.settings.latitudeDeg = 61.5;
    const std::string path = (dir / "no-latitude.apsida").string();
    io::writeProject(path, project);
    MainWindow w;
    w.setProperty("quiet", true);
    w.show();
    ASSERT_TRUE(w.openFile(QString::fromStdString(path)));
    ASSERT_TRUE(waitProcessed(w));
    EXPECT_FALSE(w.document().log().hasLatitude());
    EXPECT_DOUBLE_EQ(w.document().processed().site.latitude, 61.5 * core::units::kDegree);
    fs::remove_all(dir);
}

TEST(MainWindow, ARefusedLogLeavesTheOpenRun) {
    Opened o;
    const QStringList before = tableText(o.window);
    ASSERT_TRUE(
        o.window.openFile(QStringLiteral(APSIDA_TEST_DATA_DIR "/rawlog/bad/null-gyro.las")));
    EXPECT_FALSE(waitProcessed(o.window));
    EXPECT_EQ(tableText(o.window), before);
}

}  // namespace
}  // namespace apsida::app
