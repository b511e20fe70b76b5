// Never lose an edit (issue 15, item 1), driven as a user would under Xvfb: the title names the
// log or the project and carries the modified mark; with an edit made, Quit, closing the window
// and opening another file ask Save / Discard / Cancel (the prompt is found as the active modal
// widget and its button clicked): Cancel keeps everything, Discard goes on, Save writes the
// project (to its path, or through the Save As dialog) and goes on; without edits nothing asks.

#include <gtest/gtest.h>

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QLineEdit>
#include <QUndoStack>
#include <filesystem>

#include "AppTestSupport.h"
#include "io/ProjectFile.h"

namespace apsida::app {
namespace {

namespace fs = std::filesystem;
using test::answerUnsaved;
using test::Opened;
using test::waitProcessed;

QString tempPath(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / "apsida-gui-safety";
    fs::create_directories(dir);
    return QString::fromStdString((dir / name).string());
}

void makeAnEdit(MainWindow& w) {
    w.setStationFormula(6, core::FormulaPolicy::Ml);
    ASSERT_TRUE(waitProcessed(w));
    ASSERT_TRUE(w.isModified());
}

TEST(DataSafety, TheTitleNamesTheFileAndMarksAnEdit) {
    Opened o;
    EXPECT_TRUE(o.window.windowTitle().contains(QStringLiteral("sample-stations.las")));
    EXPECT_FALSE(o.window.isWindowModified());
    makeAnEdit(o.window);
    EXPECT_TRUE(o.window.isWindowModified());
    o.window.undoStack().undo();
    ASSERT_TRUE(waitProcessed(o.window));
    EXPECT_FALSE(o.window.isWindowModified()) << "back at the saved state";
    o.window.undoStack().redo();
    ASSERT_TRUE(waitProcessed(o.window));
    const QString project = tempPath("title.apsida");
    ASSERT_TRUE(o.window.saveProject(project));
    EXPECT_FALSE(o.window.isWindowModified());
    EXPECT_TRUE(o.window.windowTitle().contains(QStringLiteral("title.apsida")))
        << o.window.windowTitle().toStdString();
    EXPECT_TRUE(o.window.windowTitle().contains(QStringLiteral("sample-stations.las")));
}

TEST(DataSafety, QuitWithAnEditAsksAndCancelKeepsTheWindow) {
    Opened o;
    makeAnEdit(o.window);
    auto* quit = o.window.findChild<QAction*>(QStringLiteral("quit"));
    ASSERT_NE(quit, nullptr);
    EXPECT_EQ(quit->shortcut(), QKeySequence(QKeySequence::Quit));
    const auto answer = answerUnsaved(QMessageBox::Cancel);
    quit->trigger();
    EXPECT_TRUE(answer.seen()) << "no prompt";
    EXPECT_TRUE(o.window.isVisible());
    EXPECT_TRUE(o.window.isModified());
    EXPECT_EQ(o.window.document().overrideOf(6).formula, core::FormulaPolicy::Ml);
}

TEST(DataSafety, CloseWithAnEditAndDiscardCloses) {
    Opened o;
    makeAnEdit(o.window);
    const auto answer = answerUnsaved(QMessageBox::Discard);
    EXPECT_TRUE(o.window.close());
    EXPECT_TRUE(answer.seen());
    EXPECT_FALSE(o.window.isVisible());
}

TEST(DataSafety, QuitWithSaveWritesTheProjectItCameFrom) {
    const QString project = tempPath("quit-save.apsida");
    {
        Opened o;
        ASSERT_TRUE(o.window.saveProject(project));
    }
    Opened o(project);
    makeAnEdit(o.window);
    const auto answer = answerUnsaved(QMessageBox::Save);
    o.window.findChild<QAction*>(QStringLiteral("quit"))->trigger();
    EXPECT_TRUE(answer.seen());
    EXPECT_FALSE(o.window.isVisible());
    const io::Project saved = io::readProject(project.toStdString());
    ASSERT_EQ(saved.overrides.count(6), 1U);
    EXPECT_EQ(saved.overrides.at(6).change.formula, core::FormulaPolicy::Ml);
}

TEST(DataSafety, CloseWithSaveAndNoProjectAsksWhereThroughSaveAs) {
    const QString project = tempPath("save-as.apsida");
    QFile::remove(project);
    Opened o;
    makeAnEdit(o.window);
    const auto prompt = answerUnsaved(QMessageBox::Save);
    // The Save As dialog comes after the prompt: answered with the path.
    test::ModalAnswer<QFileDialog> where([project](QFileDialog* d) {
        d->selectFile(project);
        QMetaObject::invokeMethod(d, "accept", Qt::QueuedConnection);
    });
    EXPECT_TRUE(o.window.close());
    EXPECT_TRUE(prompt.seen());
    EXPECT_TRUE(where.seen()) << "no Save As dialog";
    EXPECT_FALSE(o.window.isVisible());
    ASSERT_TRUE(QFileInfo::exists(project));
    EXPECT_EQ(io::readProject(project.toStdString()).overrides.at(6).change.formula,
              core::FormulaPolicy::Ml);
}

TEST(DataSafety, OpeningAnotherFileAsksFirst) {
    Opened o;
    makeAnEdit(o.window);
    const QString other = QStringLiteral(APSIDA_TEST_DATA_DIR "/rawlog/bad/null-gyro.las");
    {
        const auto answer = answerUnsaved(QMessageBox::Cancel);
        EXPECT_FALSE(o.window.openFile(other)) << "opened despite Cancel";
        EXPECT_TRUE(answer.seen());
        EXPECT_FALSE(o.window.busy());
        EXPECT_TRUE(o.window.isModified());
    }
    {
        const auto answer = answerUnsaved(QMessageBox::Discard);
        EXPECT_TRUE(o.window.openFile(test::kSample));
        EXPECT_TRUE(answer.seen());
        ASSERT_TRUE(waitProcessed(o.window));
        EXPECT_FALSE(o.window.isModified());
        EXPECT_FALSE(o.window.document().overrideOf(6).formula) << "the edit should be gone";
    }
}

TEST(DataSafety, WithoutAnEditNothingAsks) {
    Opened o;
    const auto answer = answerUnsaved(QMessageBox::Cancel);
    EXPECT_TRUE(o.window.close());
    test::settle(100);
    EXPECT_FALSE(answer.seen());
}

}  // namespace
}  // namespace apsida::app
