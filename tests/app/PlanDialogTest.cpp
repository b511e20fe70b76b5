// Tools ▸ Plan a survey under Xvfb: on a bundled plan the dialog shows the programme that
// core::planSurvey (the CLI's code) recommends, row by row, with its verdict; a plan that no
// programme meets says so; a bad plan gives the CLI's FILE:LINE text and no programme; the menu
// opens the dialog. Save programme… writes the files `apsida-cli plan` writes for the same plan,
// tool and tolerances (the CSVs byte for byte, the PDF's text); the tool model file is read as the
// CLI reads it, with the CLI's words for a bad one.

#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QFile>
#include <QFileDialog>
#include <QLabel>
#include <QProcess>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "MainWindow.h"
#include "PlanDialog.h"
#include "core/base/Units.h"
#include "io/TrajectoryTable.h"
#include "support/FileText.h"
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

namespace fs = std::filesystem;

using test::bytesOf;
using test::pdfText;

struct CliResult {
    int exitCode = -1;
    std::string err;
};

CliResult runCli(const QStringList& args) {
    QProcess cli;
    cli.start(QStringLiteral(APSIDA_CLI), args);
    if (!cli.waitForFinished(300000))
        return {};
    return {cli.exitCode(), cli.readAllStandardError().toStdString()};
}

fs::path freshDir(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() /
                         (name + "-" + std::to_string(QCoreApplication::applicationPid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

/// The data sheet's tool model under another name, with twice its angle random walk.
fs::path writeTool(const fs::path& dir) {
    std::string json = bytesOf(APSIDA_RESOURCES_DIR "/tools/datasheet-1ax.json");
    const auto replace = [&json](const std::string& from, const std::string& to) {
        const auto at = json.find(from);
        if (at != std::string::npos)
            json.replace(at, from.size(), to);
        return at != std::string::npos;
    };
    EXPECT_TRUE(replace("\"name\": \"datasheet-1ax\"", "\"name\": \"rig-7 probe\""));
    EXPECT_TRUE(replace("\"arw_deg_per_sqrt_h\": 0.01", "\"arw_deg_per_sqrt_h\": 0.02"));
    const fs::path path = dir / "rig-7.json";
    std::ofstream(path, std::ios::binary) << json;
    return path;
}

TEST(PlanDialog, SaveProgrammeWritesWhatTheCliWrites) {
    if (QProcess::execute(QStringLiteral("pdftotext"), {QStringLiteral("-v")}) < 0)
        GTEST_SKIP() << "poppler-utils not installed";
    const fs::path root = freshDir("apsida-plan-save");
    const fs::path cliDir = root / "cli", guiDir = root / "gui";
    fs::create_directories(guiDir);
    const fs::path tool = writeTool(root);
    const QString plan = kPlans + QStringLiteral("bystrinskoye-690.csv");
    const CliResult cli = runCli(
        {QStringLiteral("plan"), plan, QStringLiteral("--latitude"), QStringLiteral("61.1"),
         QStringLiteral("--tool"), QString::fromStdString(tool.string()),
         QStringLiteral("--tolerance-h"), QStringLiteral("1.1"), QStringLiteral("--tolerance-tvd"),
         QStringLiteral("2"), QStringLiteral("--tolerance-azimuth"), QStringLiteral("1.5"),
         QStringLiteral("--out"), QString::fromStdString(cliDir.string()),
         QStringLiteral("--report"), QString::fromStdString((cliDir / "programme.pdf").string()),
         QStringLiteral("--lang"), QStringLiteral("ru")});
    ASSERT_TRUE(cli.exitCode == 0 || cli.exitCode == 3) << cli.err;

    text::setUiLanguage(QStringLiteral("ru"));  // the PDF in the interface's language
    {
        PlanDialog dialog;
        dialog.setProperty("quiet", true);
        dialog.show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(&dialog));
        auto* save = dialog.findChild<QPushButton*>(QStringLiteral("savePlan"));
        ASSERT_NE(save, nullptr);
        EXPECT_FALSE(save->isEnabled());  // nothing to save before a plan
        dialog.setInputs(plan, 61.1, 1.1, 2.0, core::SurveyMode::Point, 1.5);
        ASSERT_TRUE(dialog.setToolPath(QString::fromStdString(tool.string())))
            << dialog.errorText().toStdString();
        ASSERT_TRUE(dialog.compute()) << dialog.errorText().toStdString();
        EXPECT_EQ(dialog.tool().name, "rig-7 probe");
        ASSERT_TRUE(save->isEnabled());
        // The folder dialog is modal: answer it once it is up (as File ▸ Export's test does).
        bool answered = false;
        QTimer answer;
        QObject::connect(&answer, &QTimer::timeout, [&] {
            auto* folder = qobject_cast<QFileDialog*>(QApplication::activeModalWidget());
            if (folder == nullptr)
                return;
            folder->setDirectory(QString::fromStdString(guiDir.string()));
            answered = true;
            QMetaObject::invokeMethod(folder, "accept", Qt::QueuedConnection);
        });
        answer.start(50);
        save->click();
        answer.stop();
        ASSERT_TRUE(answered) << "Save programme… showed no folder dialog";
        EXPECT_TRUE(dialog.errorText().isEmpty()) << dialog.errorText().toStdString();
    }
    text::setUiLanguage(QString());

    for (const char* name : {"programme.csv", "predicted-accuracy.csv"}) {
        ASSERT_TRUE(fs::exists(guiDir / name)) << name << " not written by Save programme…";
        const std::string a = bytesOf(cliDir / name), b = bytesOf(guiDir / name);
        EXPECT_FALSE(a.empty()) << name;
        EXPECT_TRUE(a == b) << name << " differs between the CLI and Save programme…";
    }
    ASSERT_TRUE(fs::exists(guiDir / "programme.pdf"));
    const std::string cliText = pdfText(cliDir / "programme.pdf");
    const std::string guiText = pdfText(guiDir / "programme.pdf");
    EXPECT_NE(cliText.find("rig-7 probe"), std::string::npos) << cliText;
    EXPECT_NE(cliText.find("Программа инклинометрии"), std::string::npos) << cliText;
    EXPECT_NE(cliText.find("σ азимута каждой точки"), std::string::npos) << cliText;
    EXPECT_EQ(cliText, guiText);

    // The dialog's tool was the file's: the data sheet's own gives another programme.
    PlanDialog other;
    other.setProperty("quiet", true);
    other.setInputs(plan, 61.1, 1.1, 2.0, core::SurveyMode::Point, 1.5);
    ASSERT_TRUE(other.compute());
    const fs::path otherDir = root / "datasheet";
    ASSERT_TRUE(other.savePlan(QString::fromStdString(otherDir.string()), QStringLiteral("en")));
    EXPECT_NE(bytesOf(otherDir / "predicted-accuracy.csv"),
              bytesOf(cliDir / "predicted-accuracy.csv"));
    EXPECT_NE(pdfText(otherDir / "programme.pdf").find("datasheet-1ax"), std::string::npos);
}

// The tool model picker: empty, the project's model; a file, read as `plan --tool` reads it; a
// bad or missing file refused with the CLI's very words, the plan not made with it.
TEST(PlanDialog, TheToolModelPickerReadsAsTheCliDoes) {
    const fs::path root = freshDir("apsida-plan-tool");
    const QString plan = kPlans + QStringLiteral("bystrinskoye-690.csv");
    PlanDialog dialog;
    dialog.setProperty("quiet", true);
    core::ToolModel project = core::defaultToolModel();
    project.name = "project tool";
    dialog.setTool(project);
    EXPECT_EQ(dialog.tool().name, "project tool");
    auto* label = dialog.findChild<QLabel*>(QStringLiteral("planToolName"));
    ASSERT_NE(label, nullptr);
    EXPECT_EQ(label->text(), QStringLiteral("project tool"));

    const fs::path good = writeTool(root);
    ASSERT_TRUE(dialog.setToolPath(QString::fromStdString(good.string())));
    EXPECT_EQ(dialog.tool().name, "rig-7 probe");
    EXPECT_EQ(label->text(), QStringLiteral("rig-7 probe"));

    const fs::path bad = root / "bad.json";
    {
        std::string json = bytesOf(good);
        json.replace(json.find("\"bias_deg_per_h\""), 16, "\"bias_deg_per_hour\"");
        std::ofstream(bad, std::ios::binary) << json;
    }
    const fs::path missing = root / "no-such-tool.json";
    for (const fs::path& refused : {bad, missing}) {
        const CliResult cli = runCli(
            {QStringLiteral("plan"), plan, QStringLiteral("--latitude"), QStringLiteral("61.1"),
             QStringLiteral("--tool"), QString::fromStdString(refused.string()),
             QStringLiteral("--out"), QString::fromStdString((root / "out").string())});
        EXPECT_EQ(cli.exitCode, 2) << cli.err;
        EXPECT_FALSE(dialog.setToolPath(QString::fromStdString(refused.string())));
        EXPECT_EQ(dialog.errorText().toStdString() + "\n", cli.err);
        EXPECT_TRUE(dialog.errorText().startsWith(QString::fromStdString(refused.string() + ":")))
            << dialog.errorText().toStdString();
        EXPECT_EQ(dialog.tool().name, "project tool");  // the project's stays in use
        // Planning with the refused file in the field: no plan, the same words.
        dialog.setInputs(plan, 61.1, 1.1, 0.0, core::SurveyMode::Point);
        EXPECT_FALSE(dialog.compute());
        EXPECT_FALSE(dialog.plan());
        EXPECT_EQ(dialog.errorText().toStdString() + "\n", cli.err);
    }
    EXPECT_TRUE(dialog.setToolPath(QString()));
    EXPECT_EQ(dialog.tool().name, "project tool");
    dialog.setInputs(plan, 61.1, 1.1, 0.0, core::SurveyMode::Point);
    EXPECT_TRUE(dialog.compute()) << dialog.errorText().toStdString();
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
