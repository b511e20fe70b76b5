// What a passport needs, set in the desktop (issue 15, item 3): the well and run data (tie-on,
// rotary-table elevation, vertical-section azimuth, pad, crew, calibration date) are one undoable
// edit, reach the run's description, the passport (read back with pdftotext) and the project file,
// and reopen as they were; the tie-on moves the trajectory's start; the map grid is chosen from a
// validated list and a grid that cannot be used is refused on entry; a log without LATI asks for
// the latitude (the last one offered) and opens; the company defaults start every new log.

#include <gtest/gtest.h>

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDateEdit>
#include <QDialogButtonBox>
#include <QFile>
#include <QInputDialog>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLineEdit>
#include <QProcess>
#include <QPushButton>
#include <QStandardPaths>
#include <QUndoStack>
#include <cmath>
#include <filesystem>

#include "AppTestSupport.h"
#include "CompanyDefaults.h"
#include "GridChooser.h"
#include "WellDataDialog.h"
#include "core/base/Units.h"

namespace apsida::app {
namespace {

namespace fs = std::filesystem;
using test::Opened;
using test::waitProcessed;

QString fileText(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
}

QString pdfText(const QString& pdf) {
    QProcess p;
    p.start(QStringLiteral("pdftotext"), {QStringLiteral("-layout"), pdf, QStringLiteral("-")});
    p.waitForFinished(60000);
    return QString::fromUtf8(p.readAllStandardOutput());
}

io::ProjectSettings withWellData(io::ProjectSettings s) {
    s.well.pad = "Pad 7";
    s.well.crew = "Ivanov, Petrov";
    s.well.calibrationDate = "2026-03-14";
    s.well.rotaryTableElevation = 187.4;
    s.well.sectionAzimuthDeg = 35.0;
    s.grid = "gk-sk42";
    return s;
}

TEST(WellData, IsUndoableInTheDescriptionThePassportAndTheProject) {
    if (QStandardPaths::findExecutable(QStringLiteral("pdftotext")).isEmpty())
        GTEST_SKIP() << "poppler-utils not installed";
    const fs::path dir = fs::temp_directory_path() / "apsida-gui-well";
    fs::create_directories(dir);
    Opened o;
    const io::ProjectSettings before = o.window.document().settings();
    o.window.setSettings(withWellData(before), QStringLiteral("Well and run data"));
    ASSERT_TRUE(waitProcessed(o.window));
    const io::RunDescription& d = o.window.document().processed().description;
    EXPECT_EQ(d.pad, "Pad 7");
    EXPECT_TRUE(d.padFromProject);
    EXPECT_EQ(d.crew, "Ivanov, Petrov");
    EXPECT_EQ(d.calibrationDate, "2026-03-14");
    ASSERT_TRUE(d.rotaryTableElevation);
    EXPECT_DOUBLE_EQ(*d.rotaryTableElevation, 187.4);
    ASSERT_TRUE(d.sectionAzimuth);
    EXPECT_NEAR(core::units::radToDeg(*d.sectionAzimuth), 35.0, 1e-12);

    const QString pdf = QString::fromStdString((dir / "passport.pdf").string());
    ASSERT_TRUE(o.window.exportPassport(pdf, QStringLiteral("en")));
    const QString text = pdfText(pdf);
    for (const char* expected :
         {"Pad 7", "Ivanov, Petrov", "2026-03-14", "187.40", "azimuth 35.0°"})
        EXPECT_TRUE(text.contains(QString::fromUtf8(expected))) << expected;

    // The vertical-section azimuth reaches the exports that have one: WITSML's aziVertSect and
    // every station's vertSect (the bottom's along 35°), result.json's settings.
    const QString xml = QString::fromStdString((dir / "trajectory.xml").string());
    const QString json = QString::fromStdString((dir / "result.json").string());
    ASSERT_TRUE(o.window.exportData(xml, QStringLiteral("witsml")));
    ASSERT_TRUE(o.window.exportData(json, QStringLiteral("json")));
    const auto& trajectory = o.window.document().run().trajectory;
    ASSERT_FALSE(trajectory.empty());
    const auto& bottom = trajectory.back();
    const double az = 35.0 * core::units::kDegree;
    const double bottomSection = bottom.north * std::cos(az) + bottom.east * std::sin(az);
    const QString witsml = fileText(xml);
    EXPECT_TRUE(witsml.contains(QStringLiteral("<aziVertSect uom=\"dega\">35.0000</aziVertSect>")))
        << witsml.left(2000).toStdString();
    EXPECT_EQ(witsml.count(QStringLiteral("<vertSect uom=\"m\">")),
              static_cast<qsizetype>(trajectory.size()));
    EXPECT_TRUE(witsml.contains(
        QStringLiteral("<vertSect uom=\"m\">%1</vertSect>").arg(bottomSection, 0, 'f', 3)))
        << bottomSection;
    const QJsonObject result = QJsonDocument::fromJson(fileText(json).toUtf8()).object();
    EXPECT_NEAR(result[QStringLiteral("settings")][QStringLiteral("sectionAzimuth_deg")].toDouble(),
                35.0, 1e-9);

    const QString project = QString::fromStdString((dir / "well.apsida").string());
    ASSERT_TRUE(o.window.saveProject(project));
    o.window.undoStack().undo();
    ASSERT_TRUE(waitProcessed(o.window));
    EXPECT_TRUE(o.window.document().settings() == before);
    // Without one the exports state none.
    ASSERT_TRUE(o.window.exportData(xml, QStringLiteral("witsml")));
    ASSERT_TRUE(o.window.exportData(json, QStringLiteral("json")));
    EXPECT_FALSE(fileText(xml).contains(QStringLiteral("aziVertSect")));
    EXPECT_TRUE(QJsonDocument::fromJson(fileText(json).toUtf8())
                    .object()[QStringLiteral("settings")][QStringLiteral("sectionAzimuth_deg")]
                    .isNull());
    EXPECT_EQ(o.window.document().processed().description.pad,
              o.window.document().log().header.strings.location);

    MainWindow again;
    again.setProperty("quiet", true);
    again.show();
    ASSERT_TRUE(again.openFile(project));
    ASSERT_TRUE(waitProcessed(again));
    EXPECT_TRUE(again.document().settings() == withWellData(before));
}

// The calibration date is a date, never free text ("foo" used to reach the passport): unset by
// default (the log's CALD), a date edit in yyyy-mm-dd that takes no letters once set; the date
// chosen in the dialog reaches the run, the passport and the project as ISO yyyy-mm-dd.
TEST(WellData, TheCalibrationDateIsADateAndReachesThePassportAndTheProject) {
    if (QStandardPaths::findExecutable(QStringLiteral("pdftotext")).isEmpty())
        GTEST_SKIP() << "poppler-utils not installed";
    Opened o;
    {
        WellDataDialog dialog(o.window.document().settings(), o.window.document().log());
        auto* on = dialog.findChild<QCheckBox*>(QStringLiteral("calibrationOn"));
        auto* date = dialog.findChild<QDateEdit*>(QStringLiteral("calibrationDate"));
        ASSERT_TRUE(on && date);
        EXPECT_EQ(date->displayFormat(), QStringLiteral("yyyy-MM-dd"));
        EXPECT_FALSE(on->isChecked()) << "not set: the log's";
        EXPECT_FALSE(date->isEnabled());
        EXPECT_EQ(dialog.settings().well.calibrationDate, "");
        on->setChecked(true);
        EXPECT_TRUE(date->isEnabled());
        date->setDate(QDate(2026, 3, 14));
        dialog.show();
        date->setFocus();
        date->setSelectedSection(QDateTimeEdit::YearSection);
        QTest::keyClicks(date, QStringLiteral("foo"));
        date->interpretText();
        EXPECT_TRUE(date->date().isValid());
        EXPECT_EQ(date->date(), QDate(2026, 3, 14)) << "letters are not taken";
        EXPECT_EQ(dialog.settings().well.calibrationDate, "2026-03-14");
        on->setChecked(false);
        EXPECT_EQ(dialog.settings().well.calibrationDate, "") << "unset again: the log's";
    }

    // Through Well ▸ Well and run data: the date chosen, OK.
    test::ModalAnswer<WellDataDialog> answer(
        [](WellDataDialog* d) {
            d->findChild<QCheckBox*>(QStringLiteral("calibrationOn"))->setChecked(true);
            d->findChild<QDateEdit*>(QStringLiteral("calibrationDate"))
                ->setDate(QDate(2025, 11, 3));
            d->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
        },
        QStringLiteral("wellDataDialog"));
    auto* action = o.window.findChild<QAction*>(QStringLiteral("wellData"));
    ASSERT_NE(action, nullptr);
    action->trigger();
    ASSERT_TRUE(answer.seen());
    ASSERT_TRUE(waitProcessed(o.window));
    EXPECT_EQ(o.window.document().settings().well.calibrationDate, "2025-11-03");
    EXPECT_EQ(o.window.document().processed().description.calibrationDate, "2025-11-03");
    EXPECT_TRUE(o.window.document().processed().description.calibrationFromProject);

    const fs::path dir = fs::temp_directory_path() / "apsida-gui-calibration";
    fs::create_directories(dir);
    const QString pdf = QString::fromStdString((dir / "passport.pdf").string());
    ASSERT_TRUE(o.window.exportPassport(pdf, QStringLiteral("en")));
    EXPECT_TRUE(pdfText(pdf).contains(QStringLiteral("2025-11-03")));
    const QString project = QString::fromStdString((dir / "calibration.apsida").string());
    ASSERT_TRUE(o.window.saveProject(project));
    EXPECT_TRUE(fileText(project).contains(QStringLiteral("\"calibration_date\": \"2025-11-03\"")))
        << fileText(project).toStdString();
}

TEST(WellData, TheTieOnStartsTheTrajectory) {
    Opened o;
    io::ProjectSettings s = o.window.document().settings();
    // The sample's first station is at 50 m, inclined 1.15°: tied on to a known point above it.
    s.tieOn =
        core::TieOn{30.0, 29.9, 0.4, 0.1, 1.0 * core::units::kDegree, 10.0 * core::units::kDegree};
    o.window.setSettings(s, QStringLiteral("Well and run data"));
    ASSERT_TRUE(waitProcessed(o.window));
    const auto& r = o.window.document().run();
    EXPECT_EQ(r.tieSource, core::TieSource::User);
    ASSERT_FALSE(r.trajectory.empty());
    // The first survey point is joined to the tie-on by minimum curvature: 20 m further down,
    // its TVD a little under 20 m below the tie-on's and its position beyond the tie-on's.
    const auto& first = r.trajectory.front();
    EXPECT_NEAR(first.verticalDepth - 29.9, 20.0, 0.01);
    EXPECT_GT(first.north, 0.4);
}

TEST(WellData, TheGridIsChosenFromAValidatedList) {
    GridChooser chooser;
    chooser.setWellhead(60.0, 30.0);
    chooser.setGrid("gk-sk42:6");
    EXPECT_EQ(chooser.grid(), "gk-sk42:6");
    EXPECT_TRUE(chooser.valid()) << chooser.error().toStdString();
    chooser.setGrid("utm:36N");
    EXPECT_EQ(chooser.grid(), "utm:36N");
    EXPECT_TRUE(chooser.valid());
    chooser.setGrid("EPSG:28406");
    EXPECT_EQ(chooser.grid(), "EPSG:28406");
    EXPECT_TRUE(chooser.valid()) << chooser.error().toStdString();
    // A code that is no projected CRS, and free text, are refused.
    chooser.setGrid("EPSG:4326");
    EXPECT_FALSE(chooser.valid());
    auto* epsg = chooser.findChild<QLineEdit*>(QStringLiteral("gridEpsg"));
    ASSERT_NE(epsg, nullptr);
    epsg->setText(QStringLiteral("999999"));
    EXPECT_FALSE(chooser.valid());
    EXPECT_FALSE(chooser.error().isEmpty());
    chooser.setGrid("foo");  // what the old free-text field accepted
    EXPECT_EQ(chooser.grid(), "none");

    // In the dialog an unusable grid disables OK.
    Opened o;
    WellDataDialog dialog(o.window.document().settings(), o.window.document().log());
    auto* grid = dialog.findChild<GridChooser*>(QStringLiteral("grid"));
    auto* ok = dialog.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
    ASSERT_TRUE(grid && ok);
    EXPECT_TRUE(ok->isEnabled());
    grid->setGrid("EPSG:4326");
    EXPECT_FALSE(ok->isEnabled());
    grid->setGrid("utm");
    EXPECT_TRUE(ok->isEnabled());
    EXPECT_EQ(dialog.settings().grid, "utm");
}

TEST(WellData, ALogWithoutLatitudeAsksForOneAndOpens) {
    test::freshSettings();
    CompanyDefaults::rememberLatitude(58.25);
    MainWindow w;
    w.setProperty("quiet", true);
    w.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
    double offered = 0.0;
    test::ModalAnswer<QInputDialog> answer(
        [&offered](QInputDialog* d) {
            offered = d->doubleValue();
            d->setDoubleValue(61.5);
            d->accept();
        },
        QStringLiteral("latitudeDialog"));
    ASSERT_TRUE(w.openFile(QStringLiteral(APSIDA_TEST_DATA_DIR "/rawlog/bad/no-latitude.las")));
    // The read ends in the prompt, answered; then the run is processed with the latitude given.
    ASSERT_TRUE(waitProcessed(w));
    EXPECT_TRUE(answer.seen());
    EXPECT_DOUBLE_EQ(offered, 58.25) << "the remembered latitude is offered";
    ASSERT_TRUE(w.document().isOpen());
    EXPECT_FALSE(w.document().log().hasLatitude());
    EXPECT_DOUBLE_EQ(w.document().processed().site.latitude, 61.5 * core::units::kDegree);
    EXPECT_EQ(CompanyDefaults::rememberedLatitude(), 61.5);
    EXPECT_TRUE(w.isModified()) << "the latitude given is not in a project yet";
}

TEST(WellData, CompanyDefaultsStartEveryNewLog) {
    test::freshSettings();
    CompanyDefaults d;
    d.doglegPer = 30;
    d.grid = "gk-gsk2011";
    d.save();
    EXPECT_EQ(CompanyDefaults::load().doglegPer, 30);
    Opened o;
    EXPECT_EQ(o.window.document().settings().doglegPer, 30);
    EXPECT_EQ(o.window.document().settings().grid, "gk-gsk2011");
    EXPECT_EQ(o.window.document().processed().description.doglegPer, 30);
    test::freshSettings();
}

}  // namespace
}  // namespace apsida::app
