#include "MainWindow.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableView>
#include <QUndoStack>
#include <filesystem>
#include <functional>

#include "AllanDialog.h"
#include "Commands.h"
#include "SettingsDialog.h"
#include "io/AtomicFile.h"
#include "run/Outputs.h"
#include "run/PassportModule.h"
#include "run/Version.h"
#include "views/AzimuthErrorView.h"
#include "views/DependencyInfo.h"
#include "views/PlanView.h"
#include "views/RawLogView.h"
#include "views/SectionView.h"
#include "views/StationTableModel.h"
#include "views/TrajectoryView.h"
#include "views/WhipstockView.h"

namespace apsida::app {

namespace {
constexpr int kMaxRecent = 8;
}

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    setWindowTitle(tr("Apsida"));
    setAcceptDrops(true);
    undo_ = new QUndoStack(this);
    model_ = new views::StationTableModel(this);

    tabs_ = new QTabWidget;
    buildViews();
    table_ = new QTableView;
    table_->setModel(model_);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setAlternatingRowColors(true);
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->setObjectName(QStringLiteral("stations"));
    auto* splitter = new QSplitter(Qt::Vertical);
    splitter->addWidget(tabs_);
    splitter->addWidget(table_);
    splitter->setStretchFactor(0, 3);
    splitter->setStretchFactor(1, 2);
    setCentralWidget(splitter);

    progress_ = new QProgressBar;
    progress_->setRange(0, 100);
    progress_->setMaximumWidth(220);
    progress_->hide();
    cancel_ = new QPushButton(tr("Cancel"));
    cancel_->hide();
    status_ = new QLabel;
    statusBar()->addWidget(status_, 1);
    statusBar()->addPermanentWidget(progress_);
    statusBar()->addPermanentWidget(cancel_);
    connect(cancel_, &QPushButton::clicked, &processor_, &Processor::cancel);
    connect(&processor_, &Processor::progress, this,
            [this](double done) { progress_->setValue(static_cast<int>(done * 100.0)); });
    connect(&processor_, &Processor::finished, this, &MainWindow::onFinished);
    connect(&processor_, &Processor::failed, this, &MainWindow::onFailed);
    connect(&document_, &RunDocument::changed, this, &MainWindow::refresh);
    connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this] { updateStationMenu(); });

    buildMenus();
    resize(1280, 860);
}

MainWindow::~MainWindow() = default;

void MainWindow::buildViews() {
    const std::pair<QString, views::RunView*> all[] = {
        {QStringLiteral("trajectory"), new views::TrajectoryView},
        {QStringLiteral("plan"), new views::PlanView},
        {QStringLiteral("section"), new views::SectionView},
        {QStringLiteral("azimuth-error"), new views::AzimuthErrorView},
        {QStringLiteral("whipstock"), new views::WhipstockView},
        {QStringLiteral("raw-log"), new views::RawLogView},
    };
    const QString titles[] = {tr("Trajectory 3D"), tr("Plan"),      tr("Vertical section"),
                              tr("Azimuth error"), tr("Whipstock"), tr("Raw log")};
    for (std::size_t i = 0; i < std::size(all); ++i) {
        views_.push_back(all[i]);
        all[i].second->setObjectName(all[i].first);
        tabs_->addTab(all[i].second, titles[i]);
        connect(all[i].second, &views::RunView::stationPicked, this, [this](int index) {
            table_->selectRow(index);
            table_->scrollTo(model_->index(index, 0));
        });
    }
}

QWidget* MainWindow::viewByName(const QString& name) const {
    if (name == QStringLiteral("stations"))
        return table_;
    for (const auto& [n, v] : views_)
        if (n == name)
            return v;
    return nullptr;
}

void MainWindow::buildMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&Open log or project…"), QKeySequence::Open, this, &MainWindow::openDialog);
    recentMenu_ = file->addMenu(tr("Open &recent"));
    rebuildRecentMenu();
    file->addAction(tr("&Save project"), QKeySequence::Save, this, [this] {
        if (document_.projectPath().isEmpty())
            saveAsDialog();
        else
            saveProject(document_.projectPath());
    });
    file->addAction(tr("Save project &as…"), QKeySequence::SaveAs, this, &MainWindow::saveAsDialog);
    file->addSeparator();
    file->addAction(tr("Export the well &passport (PDF)…"), this, [this] {
        if (!document_.isOpen())
            return;
        const QString path = QFileDialog::getSaveFileName(this, tr("Export the well passport"),
                                                          tr("passport.pdf"), tr("PDF (*.pdf)"));
        if (!path.isEmpty())
            exportPassport(path, uiLanguage());
    });
    QMenu* exports = file->addMenu(tr("E&xport"));
    QAction* all = exports->addAction(tr("&Everything to a folder…"), this, [this] {
        if (!document_.isOpen())
            return;
        const QString folder = QFileDialog::getExistingDirectory(
            this, tr("Export the run's tables, exports and passport into"), {},
            QFileDialog::ShowDirsOnly | QFileDialog::DontUseNativeDialog);
        if (!folder.isEmpty())
            exportAll(folder, uiLanguage());
    });
    all->setObjectName(QStringLiteral("exportAll"));
    exports->addSeparator();
    const std::pair<QString, QString> formats[] = {
        {QStringLiteral("csv"), tr("Survey table (CSV)…")},
        {QStringLiteral("las"), tr("Processed LAS 2.0…")},
        {QStringLiteral("witsml"), tr("WITSML 1.4.1.1 trajectory…")},
        {QStringLiteral("json"), tr("The whole result (JSON)…")}};
    for (const auto& [format, text] : formats) {
        const QString f = format;
        exports->addAction(text, this, [this, f] {
            if (!document_.isOpen())
                return;
            const QString suffix = f == QStringLiteral("witsml") ? QStringLiteral("xml") : f;
            const QString path =
                QFileDialog::getSaveFileName(this, tr("Export"), QStringLiteral("survey.") + suffix,
                                             QStringLiteral("*.") + suffix);
            if (!path.isEmpty())
                exportData(path, f);
        });
    }
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = undo_->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = undo_->createRedoAction(this, tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
    edit->addAction(undo);
    edit->addAction(redo);

    stationMenu_ = menuBar()->addMenu(tr("&Station"));
    updateStationMenu();

    QMenu* view = menuBar()->addMenu(tr("&View"));
    QAction* ellipses = view->addAction(tr("Error &ellipses (95 %)"));
    ellipses->setObjectName(QStringLiteral("showEllipses"));
    ellipses->setCheckable(true);
    ellipses->setChecked(QSettings().value(QStringLiteral("view/ellipses"), true).toBool());
    connect(ellipses, &QAction::toggled, this, [this](bool on) {
        QSettings().setValue(QStringLiteral("view/ellipses"), on);
        showEllipses(on);
    });
    showEllipses(ellipses->isChecked());
    view->addSeparator();
    auto* colours = new QActionGroup(this);
    const std::pair<QString, views::ColourBy> colourings[] = {
        {tr("Colour the path by &dogleg severity"), views::ColourBy::DoglegSeverity},
        {tr("Colour the path by azimuth &σ"), views::ColourBy::AzimuthSigma}};
    for (const auto& [text, by] : colourings) {
        QAction* a = view->addAction(text);
        a->setCheckable(true);
        a->setChecked(by == views::ColourBy::DoglegSeverity);
        colours->addAction(a);
        const views::ColourBy colourBy = by;
        connect(a, &QAction::triggered, this, [this, colourBy] {
            for (auto& [name, v] : views_)
                if (auto* trajectory = qobject_cast<views::TrajectoryView*>(v))
                    trajectory->setColourBy(colourBy);
        });
    }

    QMenu* settings = menuBar()->addMenu(tr("S&ettings"));
    settings->addAction(tr("&Processing…"), this, &MainWindow::settingsDialog);

    QMenu* tools = menuBar()->addMenu(tr("&Tools"));
    QAction* allan = tools->addAction(tr("&Allan deviation…"), this, &MainWindow::allanDialog);
    allan->setObjectName(QStringLiteral("allanDeviation"));

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About Apsida"), this, [this] {
        const views::DependencyInfo d = views::dependencyInfo();
        QMessageBox::about(
            this, tr("About Apsida"),
            tr("Apsida %1: post-processing of one-axis gyroscopic inclinometer logs.\n\n"
               "Qt %2, VTK %3.")
                .arg(QString::fromUtf8(apsida::kVersion), QString::fromStdString(d.qtVersion),
                     QString::fromStdString(d.vtkVersion)));
    });
}

void MainWindow::showEllipses(bool show) {
    for (auto& [name, v] : views_) {
        if (auto* trajectory = qobject_cast<views::TrajectoryView*>(v))
            trajectory->setShowEllipses(show);
        else if (auto* plot = qobject_cast<views::WellPlotView*>(v))
            plot->setShowEllipses(show);
    }
}

std::optional<std::size_t> MainWindow::currentStation() const {
    const QModelIndex i = table_->currentIndex();
    if (!i.isValid())
        return std::nullopt;
    return static_cast<std::size_t>(i.row());
}

void MainWindow::updateStationMenu() {
    stationMenu_->clear();
    const auto station = currentStation();
    const bool ready = document_.isOpen() && station && !processor_.busy();
    const core::StationOverride current =
        station ? document_.overrideOf(*station) : core::StationOverride{};
    // One checkable choice of a submenu: checked when it is the station's, applied on a click.
    auto addChoice = [&](QMenu* menu, const QString& text, bool checked, auto apply) {
        QAction* a = menu->addAction(text, this, [station, apply] {
            if (station)
                apply(*station);
        });
        a->setCheckable(true);
        a->setChecked(checked);
        a->setEnabled(ready);
    };
    QMenu* formula = stationMenu_->addMenu(tr("&Formula"));
    auto addFormula = [&](const QString& text, std::optional<core::FormulaPolicy> policy) {
        addChoice(formula, text, current.formula == policy,
                  [this, policy](std::size_t s) { setStationFormula(s, policy); });
    };
    addFormula(tr("As the run (no override)"), std::nullopt);
    addFormula(tr("auto: smaller σ of sin and tg"), core::FormulaPolicy::Auto);
    addFormula(tr("rule: the paper's rule"), core::FormulaPolicy::Rule);
    addFormula(QStringLiteral("sin"), core::FormulaPolicy::Sin);
    addFormula(QStringLiteral("tg"), core::FormulaPolicy::Tg);
    addFormula(tr("ml: maximum likelihood"), core::FormulaPolicy::Ml);
    QMenu* quadrant = stationMenu_->addMenu(tr("&Quadrant"));
    auto addQuadrant = [&](const QString& text, std::optional<core::QuadrantChoice> choice) {
        addChoice(quadrant, text, current.quadrant == choice,
                  [this, choice](std::size_t s) { setStationQuadrant(s, choice); });
    };
    addQuadrant(tr("As the run (the neighbouring stations decide)"), std::nullopt);
    addQuadrant(tr("The formulas' branch A"), core::QuadrantChoice::Formula);
    addQuadrant(tr("The mirror 180° − A"), core::QuadrantChoice::Mirror);
    QAction* exclude = stationMenu_->addAction(tr("&Exclude station"), this, [this, station] {
        if (station)
            setStationExcluded(*station, !document_.overrideOf(*station).excluded);
    });
    exclude->setCheckable(true);
    exclude->setChecked(current.excluded);
    exclude->setEnabled(ready);
    QMenu* positions = stationMenu_->addMenu(tr("Exclude &position"));
    if (ready) {
        const auto& st = document_.run().run.point.stations[*station];
        const std::size_t count = st.segment.positions.size() + current.excludedPositions.size();
        for (std::size_t k = 0; k < count; ++k) {
            const bool out =
                std::find(current.excludedPositions.begin(), current.excludedPositions.end(), k) !=
                current.excludedPositions.end();
            QAction* a = positions->addAction(
                tr("Position %1").arg(k + 1), this,
                [this, station, k, out] { setPositionExcluded(*station, k, !out); });
            a->setCheckable(true);
            a->setChecked(out);
        }
    }
    positions->setEnabled(ready);
}

bool MainWindow::openFile(const QString& path) {
    if (processor_.busy())
        return false;
    startJob([path](const core::ProgressCallback& p) { return loadAndProcess(path, p); },
             tr("Opening %1…").arg(QFileInfo(path).fileName()));
    pendingProjectPath_ = path;
    return true;
}

void MainWindow::startJob(Processor::Job job, const QString& what) {
    if (processor_.busy()) {
        // An edit made while a job runs: the latest one runs next (each job carries its state).
        queued_ = std::move(job);
        queuedText_ = what;
        return;
    }
    processor_.start(std::move(job));
    status_->setText(what);
    progress_->setValue(0);
    progress_->show();
    cancel_->show();
    updateStationMenu();
}

void MainWindow::runQueued() {
    if (!queued_)
        return;
    Processor::Job job = std::move(queued_);
    queued_ = nullptr;
    startJob(std::move(job), queuedText_);
}

void MainWindow::onFinished(const std::shared_ptr<RunOutcome>& outcome) {
    progress_->hide();
    cancel_->hide();
    const bool newFile = !pendingProjectPath_.isEmpty();
    if (newFile) {
        undo_->clear();
        rememberRecent(pendingProjectPath_);
        pendingProjectPath_.clear();
    }
    const QString warning = outcome->warning;
    document_.install(std::move(*outcome));
    const auto& stations = document_.run().run.point.stations;
    const auto solved =
        std::count_if(stations.begin(), stations.end(), [](const auto& s) { return s.ok; });
    status_->setText(tr("%1: %2 stations, %3 solved, %4 continuous spans")
                         .arg(QString::fromStdString(document_.log().path))
                         .arg(stations.size())
                         .arg(solved)
                         .arg(document_.run().run.continuous.size()));
    if (!warning.isEmpty())
        QMessageBox::warning(this, tr("Apsida"), warning);
    runQueued();
    if (!processor_.busy())
        emit processed(true);
}

void MainWindow::onFailed(const QString& message, bool badInput, bool cancelled) {
    progress_->hide();
    cancel_->hide();
    pendingProjectPath_.clear();
    status_->setText(cancelled ? tr("Cancelled.") : message);
    updateStationMenu();
    if (!cancelled) {
        const QString advice =
            badInput ? tr("The file was refused:\n\n%1\n\nCheck it against the raw-log profile "
                          "(sections ~V ~W ~C ~A; curves TIME, DEPT, GYRO, ACCX, ACCY, ACCZ, FRAM "
                          "with their units; LATI and LONG in ~W). A log without LATI opens once "
                          "a latitude is set in Settings ▸ Processing.")
                           .arg(message)
                     : tr("Processing failed:\n\n%1").arg(message);
        if (!property("quiet").toBool())
            QMessageBox::warning(this, tr("Apsida"), advice);
    }
    runQueued();
    if (!processor_.busy())
        emit processed(false);
}

void MainWindow::refresh() {
    if (!document_.isOpen()) {
        model_->setRun(nullptr, {});
        for (auto& [name, view] : views_)
            view->clear();
        return;
    }
    const int row = table_->currentIndex().row();
    model_->setRun(&document_.run(), document_.overrides());
    for (auto& [name, view] : views_) {
        if (auto* trajectory = qobject_cast<views::TrajectoryView*>(view))
            trajectory->setDoglegPer(document_.settings().doglegPer);
        view->setRun(document_.run(), document_.log().log);
    }
    table_->resizeColumnsToContents();
    if (row >= 0 && row < model_->rowCount())
        table_->selectRow(row);
    setWindowTitle(
        tr("Apsida — %1").arg(QFileInfo(QString::fromStdString(document_.log().path)).fileName()));
    updateStationMenu();
}

void MainWindow::applyOverride(std::size_t station, const core::StationOverride& change) {
    auto overrides = document_.overrides();
    if (change.empty())
        overrides.erase(station);
    else
        overrides[station] = change;
    const auto log = document_.logPointer();
    const io::ProjectSettings settings = document_.settings();
    startJob(
        [log, settings, overrides](const core::ProgressCallback& p) {
            return reprocess(log, settings, overrides, p);
        },
        tr("Processing…"));
}

void MainWindow::applySettings(const io::ProjectSettings& settings) {
    // Every setting is the processing's, the latitude too: the log is not read again.
    const auto log = document_.logPointer();
    const auto overrides = document_.overrides();
    startJob(
        [log, settings, overrides](const core::ProgressCallback& p) {
            return reprocess(log, settings, overrides, p);
        },
        tr("Processing…"));
}

void MainWindow::setStationFormula(std::size_t station, std::optional<core::FormulaPolicy> f) {
    const core::StationOverride before = document_.overrideOf(station);
    core::StationOverride after = before;
    after.formula = f;
    undo_->push(new StationOverrideCommand(
        station, before, after, [this](std::size_t s, const auto& o) { applyOverride(s, o); },
        tr("Formula of station %1").arg(station + 1)));
}

void MainWindow::setStationExcluded(std::size_t station, bool excluded) {
    const core::StationOverride before = document_.overrideOf(station);
    core::StationOverride after = before;
    after.excluded = excluded;
    undo_->push(new StationOverrideCommand(
        station, before, after, [this](std::size_t s, const auto& o) { applyOverride(s, o); },
        excluded ? tr("Exclude station %1").arg(station + 1)
                 : tr("Include station %1").arg(station + 1)));
}

void MainWindow::setStationQuadrant(std::size_t station,
                                    std::optional<core::QuadrantChoice> quadrant) {
    const core::StationOverride before = document_.overrideOf(station);
    core::StationOverride after = before;
    after.quadrant = quadrant;
    undo_->push(new StationOverrideCommand(
        station, before, after, [this](std::size_t s, const auto& o) { applyOverride(s, o); },
        tr("Quadrant of station %1").arg(station + 1)));
}

void MainWindow::setPositionExcluded(std::size_t station, std::size_t position, bool excluded) {
    const core::StationOverride before = document_.overrideOf(station);
    core::StationOverride after = before;
    auto& list = after.excludedPositions;
    list.erase(std::remove(list.begin(), list.end(), position), list.end());
    if (excluded)
        list.push_back(position);
    std::sort(list.begin(), list.end());
    undo_->push(new StationOverrideCommand(
        station, before, after, [this](std::size_t s, const auto& o) { applyOverride(s, o); },
        tr("Position %1 of station %2").arg(position + 1).arg(station + 1)));
}

void MainWindow::setSettings(const io::ProjectSettings& settings) {
    undo_->push(new SettingsCommand(
        document_.settings(), settings, [this](const io::ProjectSettings& s) { applySettings(s); },
        tr("Processing settings")));
}

QString MainWindow::uiLanguage() const {
    return QLocale().language() == QLocale::Russian ? QStringLiteral("ru") : QStringLiteral("en");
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
        rememberRecent(path);
        status_->setText(tr("Saved %1").arg(path));
        return true;
    } catch (const std::exception& e) {
        if (!property("quiet").toBool())
            QMessageBox::warning(this, tr("Apsida"), tr("Could not save: %1").arg(e.what()));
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

void MainWindow::saveAsDialog() {
    if (!document_.isOpen())
        return;
    const QString suggested =
        QFileInfo(QString::fromStdString(document_.log().path)).completeBaseName() +
        QStringLiteral(".apsida");
    const QString path = QFileDialog::getSaveFileName(this, tr("Save the project"), suggested,
                                                      tr("Apsida projects (*.apsida)"));
    if (!path.isEmpty())
        saveProject(path.endsWith(QStringLiteral(".apsida")) ? path
                                                             : path + QStringLiteral(".apsida"));
}

void MainWindow::settingsDialog() {
    SettingsDialog dialog(document_.settings(), this);
    if (dialog.exec() == QDialog::Accepted && document_.isOpen() &&
        !(dialog.settings() == document_.settings()))
        setSettings(dialog.settings());
}

void MainWindow::allanDialog() {
    // Not modal: the plot stays open beside the run.
    auto* dialog = new AllanDialog(this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setProperty("quiet", property("quiet"));
    dialog->show();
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
    processor_.cancel();
    event->accept();
}

}  // namespace apsida::app
