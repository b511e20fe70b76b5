// The main window's files: open (with the unsaved-changes prompt), save, export, print, the recent
// files, drag and drop, and closing.

#include <QApplication>
#include <QCloseEvent>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QEventLoop>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QLocale>
#include <QMenu>
#include <QMessageBox>
#include <QMimeData>
#include <QPrintDialog>
#include <QPrinter>
#include <QPushButton>
#include <QSettings>
#include <QTimer>
#include <QUndoStack>
#include <filesystem>

#include "CompanyDefaults.h"
#include "MainWindow.h"
#include "io/AtomicFile.h"
#include "run/Outputs.h"
#include "run/PassportModule.h"
#include "text/Wording.h"

namespace apsida::app {

namespace {
constexpr int kMaxRecent = 8;
}

bool MainWindow::openFile(const QString& path) {
    if (processor_.busy() || !maybeSave())
        return false;
    const io::ProjectSettings defaults = CompanyDefaults::load().settings();
    Processor* processor = &processor_;  // the job's log is shown as soon as it is read
    startJob(
        [path, defaults, processor](const core::ProgressCallback& p) {
            return loadAndProcess(path, defaults, p, [processor](auto log) {
                processor->reportLogRead(std::move(log));
            });
        },
        tr("Opening %1…").arg(QFileInfo(path).fileName()));
    pendingProjectPath_ = path;
    latitudeGiven_ = false;
    return true;
}

void MainWindow::reprocessFromDisk() {
    if (!document_.isOpen() || processor_.busy())
        return;
    const std::string path = document_.log().path;
    const io::ProjectSettings settings = document_.settings();
    const run::Overrides overrides = document_.overrides();
    pendingEdit_.reset();
    Processor* processor = &processor_;
    startJob(
        [path, settings, overrides, processor](const core::ProgressCallback& p) {
            run::ReadOptions read;
            if (p)
                read.progress = [&p](double done) { return p(0.4 * done); };
            const auto log = run::readLog(path, settings, read);
            processor->reportLogRead(log);
            return reprocess(log, settings, overrides,
                             [&p](double done) { return !p || p(0.4 + 0.6 * done); });
        },
        tr("Reading %1 again…").arg(QFileInfo(QString::fromStdString(path)).fileName()));
}

QString MainWindow::uiLanguage() const {
    return text::uiLanguage();
}

bool MainWindow::writeFiles(const std::function<std::vector<std::string>()>& write,
                            const QString& what) {
    try {
        const std::vector<std::string> written = write();
        status_->setText(
            tr("Wrote %1")
                .arg(written.size() == 1 ? QString::fromStdString(written.front()) : what));
        return true;
    } catch (const std::exception& e) {
        if (!property("quiet").toBool())
            QMessageBox::warning(this, tr("Apsida"), tr("Could not export: %1").arg(e.what()));
        status_->setText(tr("Could not export: %1").arg(e.what()));
        return false;
    }
}

bool MainWindow::exportData(const QString& path, const QString& format) {
    const auto f = run::exportFormatFromString(format.toStdString());
    if (!f || !document_.isOpen())
        return false;
    const io::CsvLocale locale =
        uiLanguage() == QStringLiteral("ru") ? io::CsvLocale::Comma : io::CsvLocale::Point;
    return writeFiles(
        [&] {
            io::writeFileAtomically(path.toStdString(),
                                    run::exportText(document_.processed(), *f, locale));
            return std::vector<std::string>{path.toStdString()};
        },
        path);
}

bool MainWindow::exportPassport(const QString& path, const QString& language) {
    if (!document_.isOpen())
        return false;
    return writeFiles(
        [&] {
            const std::string pdf =
                run::renderPassport(document_.processed(), language.toStdString(),
                                    run::processedAt(run::OutputRequest{}));
            io::writeFileAtomically(path.toStdString(), pdf);
            return std::vector<std::string>{path.toStdString()};
        },
        path);
}

bool MainWindow::printPassport(QPrinter& printer) {
    if (!document_.isOpen())
        return false;
    try {
        run::paintPassport(document_.processed(), uiLanguage().toStdString(),
                           run::processedAt(run::OutputRequest{}), &printer);
        status_->setText(tr("The passport went to %1.")
                             .arg(printer.outputFileName().isEmpty() ? printer.printerName()
                                                                     : printer.outputFileName()));
        return true;
    } catch (const std::exception& e) {
        if (!property("quiet").toBool())
            QMessageBox::warning(this, tr("Apsida"), tr("Could not print: %1").arg(e.what()));
        status_->setText(tr("Could not print: %1").arg(e.what()));
        return false;
    }
}

void MainWindow::printDialog() {
    if (!document_.isOpen())
        return;
    QPrinter printer(QPrinter::HighResolution);
    printer.setDocName(tr("Well passport"));
    QPrintDialog dialog(&printer, this);
    dialog.setObjectName(QStringLiteral("printDialog"));
    if (dialog.exec() == QDialog::Accepted)
        printPassport(printer);
}

bool MainWindow::exportAll(const QString& folder, const QString& language) {
    if (!document_.isOpen())
        return false;
    // The same request apsida-cli process makes with --export csv,las,witsml,json --report
    // FOLDER/passport.pdf: the same files from the same code.
    run::OutputRequest request;
    request.folder = folder.toStdString();
    request.exports.assign(std::begin(run::kAllExports), std::end(run::kAllExports));
    request.passportPath = (std::filesystem::path(request.folder) / "passport.pdf").string();
    request.language = language.toStdString();
    request.csvLocale =
        language == QStringLiteral("ru") ? io::CsvLocale::Comma : io::CsvLocale::Point;
    return writeFiles([&] { return run::writeOutputs(document_.processed(), request); }, folder);
}

bool MainWindow::saveProject(const QString& path) {
    try {
        document_.saveProject(path);
        undo_->setClean();
        rememberRecent(path);
        status_->setText(tr("Saved %1").arg(path));
        updateTitle();
        return true;
    } catch (const std::exception& e) {
        if (!property("quiet").toBool())
            QMessageBox::warning(this, tr("Apsida"), tr("Could not save: %1").arg(e.what()));
        status_->setText(tr("Could not save: %1").arg(e.what()));
        return false;
    }
}

void MainWindow::waitIdle() {
    // An edit still being processed is not in the document yet: let it land first.
    while (processor_.busy() || queued_) {
        QEventLoop loop;
        connect(this, &MainWindow::processed, &loop, &QEventLoop::quit);
        QTimer::singleShot(200, &loop, &QEventLoop::quit);
        loop.exec();
    }
}

bool MainWindow::saveInteractive() {
    if (!document_.isOpen())
        return false;
    waitIdle();
    if (document_.projectPath().isEmpty())
        return saveAsDialog();
    return saveProject(document_.projectPath());
}

bool MainWindow::maybeSave() {
    if (!document_.isOpen() || !isModified())
        return true;
    QMessageBox box(QMessageBox::Warning, tr("Apsida"),
                    tr("The run has changes that are not saved in a project."),
                    QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, this);
    box.setObjectName(QStringLiteral("unsavedChanges"));
    box.setInformativeText(tr("Save them before going on?"));
    box.setDefaultButton(QMessageBox::Save);
    switch (box.exec()) {
        case QMessageBox::Save:
            return saveInteractive();
        case QMessageBox::Discard:
            return true;
        default:
            return false;
    }
}

void MainWindow::openDialog() {
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Open a raw log or a project"), {},
        tr("Raw logs and projects (*.las *.LAS *.apsida);;All files (*)"));
    if (!path.isEmpty())
        openFile(path);
}

bool MainWindow::saveAsDialog() {
    if (!document_.isOpen())
        return false;
    waitIdle();
    const QString suggested =
        QFileInfo(QString::fromStdString(document_.log().path)).completeBaseName() +
        QStringLiteral(".apsida");
    const QString path = QFileDialog::getSaveFileName(this, tr("Save the project"), suggested,
                                                      tr("Apsida projects (*.apsida)"), nullptr,
                                                      QFileDialog::DontUseNativeDialog);
    if (path.isEmpty())
        return false;
    return saveProject(path.endsWith(QStringLiteral(".apsida")) ? path
                                                                : path + QStringLiteral(".apsida"));
}

void MainWindow::rememberRecent(const QString& path) {
    QSettings settings;
    QStringList recent = settings.value(QStringLiteral("recent")).toStringList();
    const QString absolute = QFileInfo(path).absoluteFilePath();
    recent.removeAll(absolute);
    recent.prepend(absolute);
    while (recent.size() > kMaxRecent)
        recent.removeLast();
    settings.setValue(QStringLiteral("recent"), recent);
    rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
    recentMenu_->clear();
    const QStringList recent = QSettings().value(QStringLiteral("recent")).toStringList();
    for (const QString& path : recent)
        recentMenu_->addAction(path, this, [this, path] { openFile(path); });
    recentMenu_->setEnabled(!recent.isEmpty());
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
    if (event->mimeData()->hasUrls())
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
    const auto urls = event->mimeData()->urls();
    if (!urls.isEmpty() && urls.front().isLocalFile())
        openFile(urls.front().toLocalFile());
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    saveLayout();
    processor_.cancel();
    event->accept();
}

}  // namespace apsida::app
