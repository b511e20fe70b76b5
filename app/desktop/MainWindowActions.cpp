// The main window's menus, toolbar, shortcuts and context menus, and the copy of table rows.

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QClipboard>
#include <QDockWidget>
#include <QFileDialog>
#include <QHeaderView>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStyle>
#include <QTabWidget>
#include <QTableView>
#include <QToolBar>
#include <QUndoStack>
#include <algorithm>

#include "MainWindow.h"
#include "PlanDialog.h"
#include "run/Version.h"
#include "views/DependencyInfo.h"
#include "views/StationTableModel.h"
#include "views/TrajectoryView.h"
#include "views/VtkWidget.h"
#include "views/WellPlotView.h"

namespace apsida::app {

void MainWindow::buildMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* open = file->addAction(tr("&Open log or project…"), QKeySequence::Open, this,
                                    &MainWindow::openDialog);
    open->setObjectName(QStringLiteral("open"));
    recentMenu_ = file->addMenu(tr("Open &recent"));
    recentMenu_->setObjectName(QStringLiteral("recentMenu"));  // its entries are the user's paths
    rebuildRecentMenu();
    QAction* save = file->addAction(tr("&Save project"), QKeySequence::Save, this,
                                    [this] { saveInteractive(); });
    save->setObjectName(QStringLiteral("save"));
    file->addAction(tr("Save project &as…"), QKeySequence::SaveAs, this,
                    [this] { saveAsDialog(); });
    QAction* reprocess =
        file->addAction(tr("Re&process (read the log again)"), QKeySequence(Qt::Key_F5), this,
                        &MainWindow::reprocessFromDisk);
    reprocess->setObjectName(QStringLiteral("reprocess"));
    file->addSeparator();
    QAction* passport = file->addAction(
        tr("Export the well &passport (PDF)…"), QKeySequence(tr("Ctrl+Shift+P")), this, [this] {
            if (!document_.isOpen())
                return;
            const QString path = QFileDialog::getSaveFileName(
                this, tr("Export the well passport"), tr("passport.pdf"), tr("PDF (*.pdf)"));
            if (!path.isEmpty())
                exportPassport(path, uiLanguage());
        });
    passport->setObjectName(QStringLiteral("passport"));
    QAction* print = file->addAction(tr("Pr&int the passport…"), QKeySequence::Print, this,
                                     &MainWindow::printDialog);
    print->setObjectName(QStringLiteral("print"));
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
    all->setShortcut(QKeySequence(tr("Ctrl+E")));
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
    QAction* quit = file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
    quit->setObjectName(QStringLiteral("quit"));

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = undo_->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = undo_->createRedoAction(this, tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    QAction* copy =
        edit->addAction(tr("&Copy the selected rows"), QKeySequence::Copy, this, [this] {
            QTableView* tables[] = {table_, continuousTable_, messagesTable_};
            QTableView* current = qobject_cast<QTableView*>(tableTabs_->currentWidget());
            for (QTableView* t : tables)
                if (t->hasFocus())
                    current = t;
            if (current)
                copyRows(*current);
        });
    copy->setObjectName(QStringLiteral("copyRows"));

    QMenu* well = menuBar()->addMenu(tr("&Well"));
    QAction* wellData = well->addAction(tr("&Well and run data…"), QKeySequence(tr("Ctrl+D")), this,
                                        &MainWindow::wellDataDialog);
    wellData->setObjectName(QStringLiteral("wellData"));
    stationMenu_ = menuBar()->addMenu(tr("&Station"));
    updateStationMenu();

    QMenu* view = menuBar()->addMenu(tr("&View"));
    const QString titles[] = {tr("&Trajectory 3D"), tr("&Plan"),      tr("Vertical &section"),
                              tr("&Azimuth error"), tr("&Whipstock"), tr("&Raw log")};
    for (int i = 0; i < static_cast<int>(std::size(titles)); ++i)
        view->addAction(titles[i], QKeySequence(Qt::CTRL | static_cast<Qt::Key>(Qt::Key_1 + i)),
                        this, [this, i] { tabs_->setCurrentIndex(i); });
    QAction* reset = view->addAction(tr("Reset the &zoom"), this, [this] {
        if (auto* v = qobject_cast<views::VtkView*>(tabs_->currentWidget())) {
            v->resetView();
            v->vtkWidget()->requestRender();
        }
    });
    reset->setShortcut(QKeySequence(Qt::Key_Home));
    reset->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    tabs_->addAction(reset);
    view->addAction(summaryDock_->toggleViewAction());
    view->addSeparator();
    QAction* ellipses = view->addAction(tr("Error &ellipses (95 %)"));
    ellipses->setObjectName(QStringLiteral("showEllipses"));
    ellipses->setCheckable(true);
    ellipses->setChecked(QSettings().value(QStringLiteral("view/ellipses"), true).toBool());
    connect(ellipses, &QAction::toggled, this, [this](bool on) {
        QSettings().setValue(QStringLiteral("view/ellipses"), on);
        showEllipses(on);
    });
    showEllipses(ellipses->isChecked());
    showPlan_ = view->addAction(tr("P&lanned survey"));
    showPlan_->setObjectName(QStringLiteral("showPlan"));
    showPlan_->setCheckable(true);
    showPlan_->setChecked(true);
    showPlan_->setEnabled(false);
    connect(showPlan_, &QAction::toggled, this, &MainWindow::showPlan);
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
    QAction* defaults =
        settings->addAction(tr("&Company defaults…"), this, &MainWindow::defaultsDialog);
    defaults->setObjectName(QStringLiteral("companyDefaults"));

    QMenu* tools = menuBar()->addMenu(tr("&Tools"));
    QAction* allan = tools->addAction(tr("&Allan deviation…"), this, &MainWindow::allanDialog);
    allan->setObjectName(QStringLiteral("allanDeviation"));
    QAction* planSurvey = tools->addAction(tr("&Plan a survey…"), this, &MainWindow::planDialog);
    planSurvey->setObjectName(QStringLiteral("planSurvey"));
    closePlan_ = tools->addAction(tr("&Close the plan"), this, [this] {
        if (planDialog_)
            planDialog_->closePlan();
    });
    closePlan_->setObjectName(QStringLiteral("closePlan"));
    closePlan_->setEnabled(false);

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

void MainWindow::buildToolBar() {
    toolBar_ = addToolBar(tr("Main"));
    toolBar_->setObjectName(QStringLiteral("mainToolBar"));
    toolBar_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    toolBar_->setMovable(false);
    const std::pair<const char*, QStyle::StandardPixmap> items[] = {
        {"open", QStyle::SP_DialogOpenButton},           {"save", QStyle::SP_DialogSaveButton},
        {"reprocess", QStyle::SP_BrowserReload},         {"exportAll", QStyle::SP_DirIcon},
        {"passport", QStyle::SP_FileDialogDetailedView}, {"print", QStyle::SP_FileIcon},
        {"wellData", QStyle::SP_FileDialogInfoView}};
    for (const auto& [name, icon] : items) {
        if (auto* a = findChild<QAction*>(QString::fromLatin1(name))) {
            a->setIcon(style()->standardIcon(icon));
            toolBar_->addAction(a);
        }
    }
    const std::pair<const char*, QString> shortNames[] = {
        {"open", tr("Open")},         {"save", tr("Save")},         {"reprocess", tr("Reprocess")},
        {"exportAll", tr("Export")},  {"passport", tr("Passport")}, {"print", tr("Print")},
        {"wellData", tr("Well data")}};
    for (const auto& [name, text] : shortNames)
        if (auto* a = findChild<QAction*>(QString::fromLatin1(name)))
            a->setIconText(text);
}

void MainWindow::showEllipses(bool show) {
    for (auto& [name, v] : views_) {
        if (auto* trajectory = qobject_cast<views::TrajectoryView*>(v))
            trajectory->setShowEllipses(show);
        else if (auto* plot = qobject_cast<views::WellPlotView*>(v))
            plot->setShowEllipses(show);
    }
}

void MainWindow::updateStationMenu() {
    fillStationMenu(stationMenu_, currentStation());
}

void MainWindow::fillStationMenu(QMenu* menu, std::optional<std::size_t> station) {
    menu->clear();
    const bool ready = document_.isOpen() && station && !processor_.busy() &&
                       *station < document_.run().run.point.stations.size();
    const core::StationOverride current =
        station ? document_.overrideOf(*station) : core::StationOverride{};
    // One checkable choice of a submenu: checked when it is the station's, applied on a click.
    auto addChoice = [&](QMenu* sub, const QString& text, bool checked, auto apply) {
        QAction* a = sub->addAction(text, this, [station, apply] {
            if (station)
                apply(*station);
        });
        a->setCheckable(true);
        a->setChecked(checked);
        a->setEnabled(ready);
    };
    QMenu* formula = menu->addMenu(tr("&Formula"));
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
    QMenu* quadrant = menu->addMenu(tr("&Quadrant"));
    auto addQuadrant = [&](const QString& text, std::optional<core::QuadrantChoice> choice) {
        addChoice(quadrant, text, current.quadrant == choice,
                  [this, choice](std::size_t s) { setStationQuadrant(s, choice); });
    };
    addQuadrant(tr("As the run (the neighbouring stations decide)"), std::nullopt);
    addQuadrant(tr("The formulas' branch A"), core::QuadrantChoice::Formula);
    addQuadrant(tr("The mirror 180° − A"), core::QuadrantChoice::Mirror);
    QAction* exclude = menu->addAction(tr("&Exclude station"), this, [this, station] {
        if (station)
            setStationExcluded(*station, !document_.overrideOf(*station).excluded);
    });
    exclude->setCheckable(true);
    exclude->setChecked(current.excluded);
    exclude->setEnabled(ready);
    QMenu* positions = menu->addMenu(tr("Exclude &position"));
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

void MainWindow::copyRows(QTableView& table) {
    const QAbstractItemModel* model = table.model();
    if (!model)
        return;
    std::vector<int> rows;
    for (const QModelIndex& i : table.selectionModel()->selectedRows())
        rows.push_back(i.row());
    if (rows.empty() && table.currentIndex().isValid())
        rows.push_back(table.currentIndex().row());
    std::sort(rows.begin(), rows.end());
    // Tab-separated with the header, as a spreadsheet pastes it; numbers as shown.
    QStringList lines;
    QStringList header;
    for (int c = 0; c < model->columnCount(); ++c)
        header << model->headerData(c, Qt::Horizontal, Qt::DisplayRole).toString();
    lines << header.join('\t');
    for (int r : rows) {
        QStringList cells;
        for (int c = 0; c < model->columnCount(); ++c)
            cells << model->data(model->index(r, c), Qt::DisplayRole)
                         .toString()
                         .replace('\t', ' ')
                         .replace('\n', ' ');
        lines << cells.join('\t');
    }
    QApplication::clipboard()->setText(lines.join('\n') + '\n');
    status_->setText(tr("Copied %n row(s).", nullptr, static_cast<int>(rows.size())));
}

QMenu* MainWindow::contextMenuFor(QTableView* table, const QPoint& at) {
    auto* menu = new QMenu(this);
    menu->setAttribute(Qt::WA_DeleteOnClose);
    menu->setObjectName(QStringLiteral("tableMenu"));
    const QModelIndex index = table->indexAt(at);
    QAction* copy =
        menu->addAction(tr("&Copy the selected rows"), this, [this, table] { copyRows(*table); });
    copy->setShortcut(QKeySequence::Copy);
    if (table == table_ && index.isValid()) {
        menu->addSeparator();
        QMenu* station = menu->addMenu(tr("Station %1").arg(index.row() + 1));
        fillStationMenu(station, static_cast<std::size_t>(index.row()));
    }
    if (table == messagesTable_ && index.isValid())
        menu->addAction(tr("Show in the raw log"), this,
                        [this, index] { emit messagesTable_->clicked(index); });
    return menu;
}

QMenu* MainWindow::contextMenuFor(views::RunView* view) {
    auto* menu = new QMenu(this);
    menu->setAttribute(Qt::WA_DeleteOnClose);
    menu->setObjectName(QStringLiteral("viewMenu"));
    QAction* reset = menu->addAction(tr("Reset the &zoom"), this, [view] {
        view->resetView();
        view->vtkWidget()->requestRender();
    });
    reset->setObjectName(QStringLiteral("resetZoom"));
    menu->addAction(tr("&Copy the image"), this,
                    [view] { QApplication::clipboard()->setImage(view->renderImage()); });
    menu->addAction(tr("&Save the image…"), this, [this, view] {
        const QString path = QFileDialog::getSaveFileName(
            this, tr("Save the image"), view->objectName() + QStringLiteral(".png"),
            tr("PNG (*.png)"));
        if (!path.isEmpty())
            view->renderImage().save(path, "PNG");
    });
    if (const auto station = currentStation()) {
        menu->addSeparator();
        QMenu* sub = menu->addMenu(tr("Station %1").arg(*station + 1));
        fillStationMenu(sub, station);
    }
    return menu;
}

void MainWindow::tableContextMenu(QTableView* table, const QPoint& at) {
    contextMenuFor(table, at)->popup(table->viewport()->mapToGlobal(at));
}

void MainWindow::viewContextMenu(views::RunView* view, const QPoint& at) {
    contextMenuFor(view)->popup(view->mapToGlobal(at));
}

}  // namespace apsida::app
