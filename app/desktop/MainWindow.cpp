#include "MainWindow.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QFileInfo>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableView>
#include <QTimer>
#include <QUndoStack>
#include <algorithm>

#include "PlanDialog.h"
#include "RunMessages.h"
#include "views/AzimuthErrorView.h"
#include "views/ContinuousTableModel.h"
#include "views/MessagesModel.h"
#include "views/PlanView.h"
#include "views/RawLogView.h"
#include "views/RunSummaryPanel.h"
#include "views/SectionView.h"
#include "views/StationTableModel.h"
#include "views/TrajectoryView.h"
#include "views/WhipstockView.h"

namespace apsida::app {

namespace {

QTableView* makeTable(QAbstractItemModel* model, const char* name) {
    auto* table = new QTableView;
    table->setModel(model);
    table->setSelectionBehavior(QAbstractItemView::SelectRows);
    table->setSelectionMode(QAbstractItemView::ExtendedSelection);
    table->setAlternatingRowColors(true);
    table->verticalHeader()->hide();
    table->horizontalHeader()->setStretchLastSection(true);
    table->setContextMenuPolicy(Qt::CustomContextMenu);
    table->setObjectName(QString::fromLatin1(name));
    return table;
}

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    setWindowTitle(tr("Apsida"));
    setAcceptDrops(true);
    undo_ = new QUndoStack(this);
    model_ = new views::StationTableModel(this);
    continuousModel_ = new views::ContinuousTableModel(this);
    messagesModel_ = new views::MessagesModel(this);
    buildLayout();

    progress_ = new QProgressBar;
    progress_->setRange(0, 100);
    progress_->setMaximumWidth(220);
    progress_->hide();
    cancel_ = new QPushButton(tr("Cancel"));
    cancel_->setObjectName(QStringLiteral("cancel"));
    cancel_->hide();
    status_ = new QLabel;
    status_->setObjectName(QStringLiteral("status"));
    statusBar()->addWidget(status_, 1);
    statusBar()->addPermanentWidget(progress_);
    statusBar()->addPermanentWidget(cancel_);
    connect(cancel_, &QPushButton::clicked, &processor_, &Processor::cancel);
    // The bar in steps of 2 % (or after 0.1 s without one): QProgressBar repaints at once, and
    // each repaint composes the whole window (the views are OpenGL) on the GUI thread while the
    // worker reads; 50 repaints a job instead of 100.
    connect(&processor_, &Processor::progress, this, [this](double done) {
        const int value = static_cast<int>(done * 100.0);
        if (value < progress_->value() + 2 && progressClock_.isValid() &&
            progressClock_.elapsed() < 100)
            return;
        progressClock_.start();
        progress_->setValue(value);
    });
    connect(&processor_, &Processor::finished, this, &MainWindow::onFinished);
    connect(&processor_, &Processor::failed, this, &MainWindow::onFailed);
    connect(&processor_, &Processor::logRead, this, &MainWindow::showLogRead);
    highlight_ = std::make_unique<views::Highlight>();
    connect(&document_, &RunDocument::changed, this, &MainWindow::refresh);
    connect(undo_, &QUndoStack::cleanChanged, this, [this] { updateTitle(); });

    buildMenus();
    buildToolBar();
    restoreLayout();
    updateTitle();
}

MainWindow::~MainWindow() {
    // The undo stack, a child deleted after this body, tells cleanChanged as it goes.
    disconnect(undo_, nullptr, this, nullptr);
}

void MainWindow::buildLayout() {
    tabs_ = new QTabWidget;
    tabs_->setObjectName(QStringLiteral("views"));
    buildViews();
    table_ = makeTable(model_, "stations");
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    continuousTable_ = makeTable(continuousModel_, "continuous");
    messagesTable_ = makeTable(messagesModel_, "messages");
    messagesTable_->setWordWrap(false);
    tableTabs_ = new QTabWidget;
    tableTabs_->setObjectName(QStringLiteral("tables"));
    tableTabs_->addTab(table_, tr("Stations"));
    tableTabs_->addTab(continuousTable_, tr("Continuous points"));
    tableTabs_->addTab(messagesTable_, tr("Messages"));

    // The views take most of the height; the tables below can be dragged smaller or away.
    splitter_ = new QSplitter(Qt::Vertical);
    splitter_->setObjectName(QStringLiteral("mainSplitter"));
    splitter_->addWidget(tabs_);
    splitter_->addWidget(tableTabs_);
    splitter_->setHandleWidth(9);
    splitter_->setChildrenCollapsible(true);
    splitter_->setCollapsible(0, false);
    splitter_->setStretchFactor(0, 1);
    splitter_->setStretchFactor(1, 0);
    splitter_->setStyleSheet(QStringLiteral(
        "QSplitter::handle:vertical { background: palette(midlight); border-top: 1px solid "
        "palette(mid); border-bottom: 1px solid palette(mid); } "
        "QSplitter::handle:vertical:hover { background: palette(highlight); }"));
    setCentralWidget(splitter_);

    // The run summary docked beside the views (it can be closed, moved or floated).
    summary_ = new views::RunSummaryPanel;
    summary_->setObjectName(QStringLiteral("summary"));
    auto* scroll = new QScrollArea;
    scroll->setWidget(summary_);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    summaryDock_ = new QDockWidget(tr("Run summary"), this);
    summaryDock_->setObjectName(QStringLiteral("summaryDock"));
    summaryDock_->setWidget(scroll);
    summaryDock_->setMinimumWidth(260);
    addDockWidget(Qt::RightDockWidgetArea, summaryDock_);
    resizeDocks({summaryDock_}, {300}, Qt::Horizontal);

    connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this](const QModelIndex& current) {
                updateStationMenu();
                if (current.isValid() && !restoring_) {
                    views::Highlight h;
                    h.station = current.row();
                    highlight(h);
                }
            });
    connect(
        continuousTable_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
        [this](const QModelIndex& current) {
            if (!current.isValid() || restoring_)
                return;
            views::Highlight h;
            h.measuredDepth =
                continuousModel_->data(current, views::ContinuousTableModel::MeasuredDepthRole)
                    .toDouble();
            h.time =
                continuousModel_->data(current, views::ContinuousTableModel::TimeRole).toDouble();
            highlight(h);
        });
    // A message with a time takes the raw log there.
    connect(messagesTable_, &QTableView::clicked, this, [this](const QModelIndex& index) {
        const QVariant t = messagesModel_->data(index, views::MessagesModel::TimeRole);
        if (!t.isValid())
            return;
        if (auto* raw = qobject_cast<views::RawLogView*>(viewByName(QStringLiteral("raw-log")))) {
            views::Highlight h;
            h.time = t.toDouble();
            raw->setHighlight(h);
            tabs_->setCurrentWidget(raw);
        }
    });
    for (QTableView* t : {table_, continuousTable_, messagesTable_})
        connect(t, &QTableView::customContextMenuRequested, this,
                [this, t](const QPoint& at) { tableContextMenu(t, at); });
}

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
        views::RunView* view = all[i].second;
        views_.push_back(all[i]);
        view->setObjectName(all[i].first);
        view->setToolTip({});
        tabs_->addTab(view, titles[i]);
        // A station clicked in a view is selected in the table (and so shown in every view).
        connect(view, &views::RunView::stationPicked, this, [this](int index) {
            if (index < 0 || index >= model_->rowCount())
                return;
            tableTabs_->setCurrentWidget(table_);
            table_->selectRow(index);
            table_->scrollTo(model_->index(index, 0));
        });
        connect(view, &views::VtkView::contextMenuRequested, this,
                [this, view](QPoint at) { viewContextMenu(view, at); });
    }
    // A view shown gets the run it has not been given yet before it is painted.
    connect(tabs_, &QTabWidget::currentChanged, this, [this](int index) {
        if (auto* view = qobject_cast<views::RunView*>(tabs_->widget(index)))
            buildStaleViews(view);
    });
}

namespace {

views::RawLogView* rawLogOf(const std::vector<std::pair<QString, views::RunView*>>& all) {
    for (const auto& [name, view] : all)
        if (auto* raw = qobject_cast<views::RawLogView*>(view))
            return raw;
    return nullptr;
}

}  // namespace

void MainWindow::buildView(views::RunView* view) const {
    const io::ProjectSettings& s = document_.settings();
    if (auto* trajectory = qobject_cast<views::TrajectoryView*>(view))
        trajectory->setDoglegPer(s.doglegPer);
    if (auto* section = qobject_cast<views::SectionView*>(view))
        section->presetSectionAzimuth(s.well.sectionAzimuthDeg);
    if (auto* azimuth = qobject_cast<views::AzimuthErrorView*>(view))
        azimuth->setTruth(document_.processed().truth);
    view->setRun(document_.run(), document_.log().log);
    view->setHighlight(*highlight_);
}

void MainWindow::buildStaleViews(views::RunView* only) const {
    // Taken off the list before each build: a build that asks for the views finds it done.
    while (!stale_.empty()) {
        const auto it = only ? std::find(stale_.begin(), stale_.end(), only) : stale_.begin();
        if (it == stale_.end())
            return;
        views::RunView* view = *it;
        stale_.erase(it);
        if (document_.isOpen())
            buildView(view);
        if (only)
            return;
    }
}

void MainWindow::buildNextStaleView() {
    if (stale_.empty())
        return;
    buildStaleViews(stale_.front());
    if (!stale_.empty())
        QTimer::singleShot(0, this, [this] { buildNextStaleView(); });
}

void MainWindow::showLogRead(const std::shared_ptr<const io::RawLogFile>& log) {
    if (views::RawLogView* raw = rawLogOf(views_); raw && log) {
        raw->showLog(std::shared_ptr<const core::RawLog>(log, &log->log));
        shownLog_ = log;
    }
}

void MainWindow::syncRawLog() {
    const auto log = document_.isOpen() ? document_.logPointer() : nullptr;
    views::RawLogView* raw = rawLogOf(views_);
    if (!raw || shownLog_ == log)
        return;
    if (log) {
        raw->showLog(std::shared_ptr<const core::RawLog>(log, &log->log));
        raw->showRun(document_.run());
        raw->setHighlight(*highlight_);
    } else {
        raw->clear();
    }
    shownLog_ = log;
}

QWidget* MainWindow::viewByName(const QString& name) const {
    if (name == QStringLiteral("stations"))
        return table_;
    buildStaleViews();  // the caller looks at it: it shows the document's run
    for (const auto& [n, v] : views_)
        if (n == name)
            return v;
    return nullptr;
}

std::vector<views::RunView*> MainWindow::runViews() const {
    buildStaleViews();
    std::vector<views::RunView*> out;
    for (const auto& [n, v] : views_)
        out.push_back(v);
    return out;
}

QString MainWindow::statusText() const {
    return status_->text();
}

bool MainWindow::isModified() const {
    return !undo_->isClean();
}

void MainWindow::updateTitle() {
    QString name;
    if (document_.isOpen()) {
        const QString log = QFileInfo(QString::fromStdString(document_.log().path)).fileName();
        name = document_.projectPath().isEmpty()
                   ? log
                   : tr("%1 (%2)").arg(QFileInfo(document_.projectPath()).fileName(), log);
    }
    setWindowTitle(name.isEmpty() ? tr("Apsida[*]") : tr("Apsida — %1[*]").arg(name));
    setWindowModified(isModified());
}

void MainWindow::highlight(const views::Highlight& h) {
    *highlight_ = h;
    for (auto& [name, view] : views_)
        if (std::find(stale_.begin(), stale_.end(), view) == stale_.end())
            view->setHighlight(h);  // a stale view takes it when it is built
}

std::optional<std::size_t> MainWindow::currentStation() const {
    const QModelIndex i = table_->currentIndex();
    if (!i.isValid())
        return std::nullopt;
    return static_cast<std::size_t>(i.row());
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
    progressClock_.invalidate();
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
    if (outcome->needsLatitude) {
        askLatitude(*outcome);  // processes it when one is given
        if (!processor_.busy()) {
            syncRawLog();
            emit processed(false);
        }
        return;
    }
    const bool newFile = !pendingProjectPath_.isEmpty();
    if (newFile) {
        undo_->clear();
        if (latitudeGiven_)
            undo_->resetClean();  // the latitude typed is an edit the project does not hold yet
        latitudeGiven_ = false;
        rememberRecent(pendingProjectPath_);
        pendingProjectPath_.clear();
        pendingEdit_.reset();
    }
    const QString warning = outcome->warning;
    const std::shared_ptr<const run::Run> before =
        pendingEdit_ && !queued_ ? pendingEdit_->before : nullptr;
    document_.install(std::move(*outcome));
    const auto& stations = document_.run().run.point.stations;
    const auto solved =
        std::count_if(stations.begin(), stations.end(), [](const auto& s) { return s.ok; });
    status_->setText(tr("%1: %2 stations, %3 solved, %4 continuous spans")
                         .arg(QFileInfo(QString::fromStdString(document_.log().path)).fileName())
                         .arg(stations.size())
                         .arg(solved)
                         .arg(document_.run().run.continuous.size()));
    if (before) {
        noteSideEffects(*before, document_.processed());
        pendingEdit_.reset();
    } else if (!queued_) {
        changed_.clear();
        model_->setChangedByEdit({}, {});
    }
    updateTitle();
    if (!warning.isEmpty() && !property("quiet").toBool())
        QMessageBox::warning(this, tr("Apsida"), warning);
    runQueued();
    if (!processor_.busy())
        emit processed(true);
}

void MainWindow::onFailed(const QString& message, bool badInput, bool cancelled) {
    progress_->hide();
    cancel_->hide();
    pendingProjectPath_.clear();
    pendingEdit_.reset();
    latitudeGiven_ = false;
    syncRawLog();
    status_->setText(cancelled ? tr("Cancelled.") : message);
    updateStationMenu();
    if (!cancelled) {
        const QString advice =
            badInput ? tr("The file was refused:\n\n%1\n\nCheck it against the raw-log profile "
                          "(sections ~V ~W ~C ~A; curves TIME, DEPT, GYRO, ACCX, ACCY, ACCZ, FRAM "
                          "with their units; LATI and LONG in ~W).")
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
        continuousModel_->setRun(nullptr);
        messagesModel_->setMessages({});
        summary_->clear();
        stale_.clear();
        shownLog_.reset();
        for (auto& [name, view] : views_)
            view->clear();
        if (planDialog_)
            planDialog_->setRun(nullptr);
        return;
    }
    restoring_ = true;
    const int row = table_->currentIndex().row();
    const int continuousRow = continuousTable_->currentIndex().row();
    model_->setRun(&document_.run(), document_.overrides());
    continuousModel_->setRun(&document_.run());
    std::vector<views::RunMessage> messages = runMessages(document_.processed());
    const std::size_t warnings = messages.size();
    messagesModel_->setMessages(std::move(messages));
    summary_->setRun(document_.run(), warnings);
    tableTabs_->setTabText(2, tr("Messages (%1)").arg(warnings));
    tableTabs_->setTabText(1, tr("Continuous points (%1)").arg(continuousModel_->rowCount()));
    // The raw log first: when it shows this log's curves already (read before the processing,
    // or an edit that processed the same log again) only its stations are new. Then the view on
    // show; the others are built when shown or asked for, or one at a time at the next turns of
    // the event loop, after this frame is painted.
    stale_.clear();
    views::RawLogView* raw = rawLogOf(views_);
    if (raw && shownLog_ && shownLog_ == document_.logPointer()) {
        raw->showRun(document_.run());
    } else if (raw) {
        shownLog_ = document_.logPointer();
        raw->showLog(std::shared_ptr<const core::RawLog>(shownLog_, &shownLog_->log));
        raw->showRun(document_.run());
    }
    for (auto& [name, view] : views_) {
        if (view == raw)
            continue;
        if (view == tabs_->currentWidget())
            buildView(view);
        else
            stale_.push_back(view);
    }
    if (!stale_.empty())
        QTimer::singleShot(0, this, [this] { buildNextStaleView(); });
    if (planDialog_)
        planDialog_->setRun(document_.processedPointer());
    for (QTableView* t : {table_, continuousTable_})
        t->resizeColumnsToContents();
    messagesTable_->resizeColumnToContents(0);
    messagesTable_->resizeColumnToContents(1);
    views::Highlight h;
    if (row >= 0 && row < model_->rowCount()) {
        table_->selectRow(row);
        h.station = row;
    } else if (continuousRow >= 0 && continuousRow < continuousModel_->rowCount()) {
        continuousTable_->selectRow(continuousRow);
    }
    restoring_ = false;
    highlight(h);
    updateTitle();
    updateStationMenu();
}

void MainWindow::restoreLayout() {
    QSettings s;
    const int viewsHeight = 560, tablesHeight = 210;  // the views' ≥ 60 % of the first window
    resize(1280, 860);
    splitter_->setSizes({viewsHeight, tablesHeight});
    if (const QByteArray g = s.value(QStringLiteral("window/geometry")).toByteArray(); !g.isEmpty())
        restoreGeometry(g);
    if (const QByteArray st = s.value(QStringLiteral("window/state")).toByteArray(); !st.isEmpty())
        restoreState(st);
    if (const QByteArray sp = s.value(QStringLiteral("window/splitter")).toByteArray();
        !sp.isEmpty())
        splitter_->restoreState(sp);
    tabs_->setCurrentIndex(s.value(QStringLiteral("window/view"), 0).toInt());
    tableTabs_->setCurrentIndex(s.value(QStringLiteral("window/table"), 0).toInt());
}

void MainWindow::saveLayout() const {
    QSettings s;
    s.setValue(QStringLiteral("window/geometry"), saveGeometry());
    s.setValue(QStringLiteral("window/state"), saveState());
    s.setValue(QStringLiteral("window/splitter"), splitter_->saveState());
    s.setValue(QStringLiteral("window/view"), tabs_->currentIndex());
    s.setValue(QStringLiteral("window/table"), tableTabs_->currentIndex());
}

}  // namespace apsida::app
