// One path for a run (run/): File ▸ Export ▸ Everything in the desktop app writes the very files
// `apsida-cli process --export csv,las,witsml,json --report` writes for the same log, byte for byte
// (the tables, the exports, result.json), and the two passports carry the same text (pdftotext).
// Fixed language (Russian: the survey CSV in its comma locale, the passport in Russian) and fixed
// processing time (SOURCE_DATE_EPOCH, which both read through run::processedAt). The menu is
// driven as a user drives it: the action is triggered and its folder dialog answered.

#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QFileDialog>
#include <QLocale>
#include <QProcess>
#include <QSignalSpy>
#include <QTest>
#include <QTimer>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "MainWindow.h"
#include "support/FileText.h"

namespace apsida::app {
namespace {

namespace fs = std::filesystem;

const QString kSample = QStringLiteral(APSIDA_RESOURCES_DIR "/samples/sample-stations.las");

using test::bytesOf;
using test::pdfText;

bool waitProcessed(MainWindow& w) {
    QSignalSpy spy(&w, &MainWindow::processed);
    return w.busy() && spy.wait(60000) && spy.takeFirst().at(0).toBool();
}

TEST(ExportIdentity, FileExportEverythingWritesWhatTheCliWrites) {
    if (QProcess::execute(QStringLiteral("pdftotext"), {QStringLiteral("-v")}) < 0)
        GTEST_SKIP() << "poppler-utils not installed";
    ::setenv("SOURCE_DATE_EPOCH", "1765000000", 1);
    const fs::path root =
        fs::temp_directory_path() /
        ("apsida-export-identity-" + std::to_string(QCoreApplication::applicationPid()));
    fs::remove_all(root);
    const fs::path cliDir = root / "cli", guiDir = root / "gui";
    fs::create_directories(guiDir);

    QProcess cli;
    cli.start(QStringLiteral(APSIDA_CLI),
              {QStringLiteral("process"), kSample, QStringLiteral("--out"),
               QString::fromStdString(cliDir.string()), QStringLiteral("--export"),
               QStringLiteral("csv,las,witsml,json"), QStringLiteral("--csv-locale"),
               QStringLiteral("comma"), QStringLiteral("--report"),
               QString::fromStdString((cliDir / "passport.pdf").string()), QStringLiteral("--lang"),
               QStringLiteral("ru")});
    ASSERT_TRUE(cli.waitForFinished(120000));
    ASSERT_EQ(cli.exitCode(), 0) << cli.readAllStandardError().toStdString();

    const QLocale before;
    QLocale::setDefault(QLocale(QLocale::Russian, QLocale::Russia));
    {
        MainWindow window;
        window.setProperty("quiet", true);
        window.show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
        ASSERT_TRUE(window.openFile(kSample));
        ASSERT_TRUE(waitProcessed(window));
        auto* action = window.findChild<QAction*>(QStringLiteral("exportAll"));
        ASSERT_NE(action, nullptr);
        // The folder dialog is modal: answer it once it is up.
        bool answered = false;
        QTimer answer;
        QObject::connect(&answer, &QTimer::timeout, [&] {
            auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget());
            if (dialog == nullptr)
                return;
            // The folder itself as the dialog's directory, nothing selected: what it gives back
            // (selecting the folder inside its parent raced the dialog's file-system model,
            // which may not have listed it yet, and then gave the parent).
            dialog->setDirectory(QString::fromStdString(guiDir.string()));
            answered = true;
            QMetaObject::invokeMethod(dialog, "accept", Qt::QueuedConnection);
        });
        answer.start(50);
        action->trigger();
        answer.stop();
        ASSERT_TRUE(answered) << "File ▸ Export ▸ Everything showed no folder dialog";
    }
    QLocale::setDefault(before);

    for (const char* name : {"stations.csv", "trajectory.csv", "survey.csv", "survey.las",
                             "trajectory.xml", "result.json"}) {
        ASSERT_TRUE(fs::exists(cliDir / name)) << name;
        ASSERT_TRUE(fs::exists(guiDir / name)) << name << " not written by File ▸ Export";
        const std::string a = bytesOf(cliDir / name), b = bytesOf(guiDir / name);
        EXPECT_FALSE(a.empty()) << name;
        EXPECT_TRUE(a == b) << name << " differs between the CLI and File ▸ Export";
    }
    // Only what the CLI wrote (no inrun-outrun.csv for a survey made once).
    std::size_t files = 0;
    for (const auto& e : fs::directory_iterator(guiDir)) {
        EXPECT_TRUE(fs::exists(cliDir / e.path().filename())) << e.path();
        ++files;
    }
    EXPECT_EQ(files, 7U);
    const std::string cliText = pdfText(cliDir / "passport.pdf");
    const std::string guiText = pdfText(guiDir / "passport.pdf");
    ASSERT_FALSE(cliText.empty());
    EXPECT_NE(cliText.find("Паспорт скважины"), std::string::npos) << "not the Russian passport";
    EXPECT_NE(cliText.find("2025-12-06 05:46 UTC"), std::string::npos) << "not SOURCE_DATE_EPOCH";
    EXPECT_EQ(cliText, guiText);
    ::unsetenv("SOURCE_DATE_EPOCH");
    fs::remove_all(root);
}

}  // namespace
}  // namespace apsida::app
