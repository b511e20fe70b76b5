#pragma once
// The main window wires things together and does not process: the document, the worker, the
// views, the tables (stations, continuous points, messages) and the run summary, the menus and the
// toolbar, the undo stack, the status bar with progress and cancel. Its parts live in
// MainWindow.cpp (layout, jobs, selection), MainWindowActions.cpp (menus, toolbar, context menus,
// copy), MainWindowEdits.cpp (the undoable edits and what they changed) and MainWindowFiles.cpp
// (open, save and the unsaved-changes prompt, export, print, recent files).

#include <QElapsedTimer>
#include <QMainWindow>
#include <QStringList>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "Processor.h"
#include "RunDocument.h"

class QAction;
class QDockWidget;
class QLabel;
class QMenu;
class QPrinter;
class QProgressBar;
class QPushButton;
class QSplitter;
class QTabWidget;
class QTableView;
class QToolBar;
class QUndoStack;

namespace apsida::views {
class ContinuousTableModel;
class MessagesModel;
class RunSummaryPanel;
class RunView;
class StationTableModel;
struct Highlight;
}  // namespace apsida::views

namespace apsida::app {

class PlanDialog;

class MainWindow : public QMainWindow {
    Q_OBJECT
  public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Opens a raw log or a project on the worker; false when busy or when the user cancelled
    /// the unsaved-changes prompt.
    bool openFile(const QString& path);
    /// Saves the project atomically; false (with a message) on failure.
    bool saveProject(const QString& path);
    /// Writes the well passport of the open run (the same code as apsida-cli --report).
    bool exportPassport(const QString& path, const QString& language);
    /// Prints the passport on the printer (the very pages of the PDF); false with a message.
    bool printPassport(QPrinter& printer);
    /// Writes one export of the open run atomically: csv, las, witsml or json.
    bool exportData(const QString& path, const QString& format);
    /// File ▸ Export ▸ Everything: the tables, result.json, every export and passport.pdf into the
    /// folder, committed together — the files apsida-cli process writes, from the same code.
    bool exportAll(const QString& folder, const QString& language);
    /// Reads the log again and processes it with the document's settings and overrides (F5).
    void reprocessFromDisk();

    [[nodiscard]] RunDocument& document() { return document_; }
    [[nodiscard]] QUndoStack& undoStack() { return *undo_; }
    [[nodiscard]] QTableView& stationTable() { return *table_; }
    [[nodiscard]] QTableView& continuousTable() { return *continuousTable_; }
    [[nodiscard]] QTableView& messagesTable() { return *messagesTable_; }
    [[nodiscard]] views::StationTableModel& stationModel() { return *model_; }
    [[nodiscard]] views::ContinuousTableModel& continuousModel() { return *continuousModel_; }
    [[nodiscard]] views::MessagesModel& messagesModel() { return *messagesModel_; }
    [[nodiscard]] views::RunSummaryPanel& summary() { return *summary_; }
    [[nodiscard]] QTabWidget& viewTabs() { return *tabs_; }
    [[nodiscard]] QTabWidget& tableTabs() { return *tableTabs_; }
    [[nodiscard]] QSplitter& splitter() { return *splitter_; }
    [[nodiscard]] QString statusText() const;
    /// The view by its command-line name (cli.md: trajectory, plan, section, azimuth-error,
    /// whipstock, raw-log, stations), or null.
    [[nodiscard]] QWidget* viewByName(const QString& name) const;
    [[nodiscard]] std::vector<views::RunView*> runViews() const;
    [[nodiscard]] bool busy() const { return processor_.busy(); }
    /// Unsaved edits: the undo stack is not at its clean state.
    [[nodiscard]] bool isModified() const;
    /// The stations the last edit changed besides its own (marked in the table).
    [[nodiscard]] const std::set<std::size_t>& changedByLastEdit() const { return changed_; }

    /// The edits of the review, each undoable (they reprocess on the worker).
    void setStationFormula(std::size_t station, std::optional<core::FormulaPolicy> formula);
    void setStationExcluded(std::size_t station, bool excluded);
    /// The quadrant branch near horizontal (none: the run's neighbours' rule).
    void setStationQuadrant(std::size_t station, std::optional<core::QuadrantChoice> quadrant);
    void setPositionExcluded(std::size_t station, std::size_t position, bool excluded);
    void setSettings(const io::ProjectSettings& settings, const QString& what = {});
    /// The 95 % error ellipses of the 3D, plan and section views on or off (View menu).
    void showEllipses(bool show);
    /// Copies the selected rows of the table (with its header) as tab-separated text.
    void copyRows(QTableView& table);
    /// The context menu of a table at a point of its viewport, and of a view (shown on a right
    /// click; deleted when closed).
    QMenu* contextMenuFor(QTableView* table, const QPoint& at);
    QMenu* contextMenuFor(views::RunView* view);
    /// Opens the Allan deviation tool on the open log (Tools menu).
    void allanDialog();
    /// Opens the survey planner (Tools ▸ Plan a survey), with the open project's tool model. One
    /// dialog for the window's life: its plan stays (shown in the 3D, plan and section views, View
    /// ▸ Planned survey) when it is closed, until Tools ▸ Close the plan or a new plan.
    void planDialog();
    /// The planner's dialog, or null before it was first opened.
    [[nodiscard]] PlanDialog* planner() const { return planDialog_; }
    /// The plan in the 3D, plan and section views on or off (View ▸ Planned survey).
    void showPlan(bool show);

  signals:
    /// A job ended (success or failure); the document holds the latest run.
    void processed(bool ok);

  protected:
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;
    void closeEvent(QCloseEvent* event) override;

  private:
    // MainWindow.cpp
    void buildLayout();
    void buildViews();
    void refresh();
    /// The log of a job, read and not yet processed: the raw-log view shows its curves.
    void showLogRead(const std::shared_ptr<const io::RawLogFile>& log);
    /// Puts the raw-log view back to the document's run (after a job that showed its log
    /// failed or was cancelled).
    void syncRawLog();
    /// Gives a view the document's run (the settings it takes, the run, the selection).
    void buildView(views::RunView* view) const;
    /// Builds the views the last run has not reached yet (all, or only `view` when given).
    void buildStaleViews(views::RunView* only = nullptr) const;
    /// One stale view built, the next at the next turn of the event loop.
    void buildNextStaleView();
    void updateTitle();
    void startJob(Processor::Job job, const QString& what);
    void onFinished(const std::shared_ptr<RunOutcome>& outcome);
    void onFailed(const QString& message, bool badInput, bool cancelled);
    void runQueued();
    void highlight(const views::Highlight& h);
    void restoreLayout();
    void saveLayout() const;
    [[nodiscard]] std::optional<std::size_t> currentStation() const;
    // MainWindowActions.cpp
    void buildMenus();
    void buildToolBar();
    void updateStationMenu();
    void fillStationMenu(QMenu* menu, std::optional<std::size_t> station);
    void tableContextMenu(QTableView* table, const QPoint& at);
    void viewContextMenu(views::RunView* view, const QPoint& at);
    // MainWindowEdits.cpp
    void applyOverride(std::size_t station, const core::StationOverride& change,
                       const QString& what);
    void applySettings(const io::ProjectSettings& settings);
    void noteSideEffects(const run::Run& before, const run::Run& after);
    void settingsDialog();
    void wellDataDialog();
    void defaultsDialog();
    void askLatitude(const RunOutcome& outcome);
    void planChanged();
    // MainWindowFiles.cpp
    [[nodiscard]] QString uiLanguage() const;
    bool writeFiles(const std::function<std::vector<std::string>()>& write, const QString& what);
    /// Save / Discard / Cancel when there are unsaved edits; true when the caller may go on.
    bool maybeSave();
    bool saveInteractive();
    void waitIdle();
    void openDialog();
    bool saveAsDialog();
    void printDialog();
    void rememberRecent(const QString& path);
    void rebuildRecentMenu();

    RunDocument document_;
    Processor processor_;
    QUndoStack* undo_ = nullptr;
    views::StationTableModel* model_ = nullptr;
    views::ContinuousTableModel* continuousModel_ = nullptr;
    views::MessagesModel* messagesModel_ = nullptr;
    views::RunSummaryPanel* summary_ = nullptr;
    QDockWidget* summaryDock_ = nullptr;
    QTableView* table_ = nullptr;
    QTableView* continuousTable_ = nullptr;
    QTableView* messagesTable_ = nullptr;
    QTabWidget* tabs_ = nullptr;
    QTabWidget* tableTabs_ = nullptr;
    QSplitter* splitter_ = nullptr;
    QToolBar* toolBar_ = nullptr;
    std::vector<std::pair<QString, views::RunView*>> views_;
    QProgressBar* progress_ = nullptr;
    QPushButton* cancel_ = nullptr;
    QLabel* status_ = nullptr;
    QMenu* recentMenu_ = nullptr;
    QMenu* stationMenu_ = nullptr;
    QString pendingProjectPath_;
    Processor::Job queued_;
    QString queuedText_;
    /// The edit whose job runs: what it was and the run before it, to tell what else it changed.
    struct PendingEdit {
        std::size_t station = 0;
        QString what;
        std::shared_ptr<const run::Run> before;
    };
    std::optional<PendingEdit> pendingEdit_;
    std::set<std::size_t> changed_;
    bool restoring_ = false;
    /// The log the raw-log view shows the curves of (it may be ahead of the document's while a
    /// job runs), and the views not yet given the document's run: the view on show and the raw
    /// log get it at once, the others when shown, asked for, or at the next turns of the loop.
    std::shared_ptr<const io::RawLogFile> shownLog_;
    mutable std::vector<views::RunView*> stale_;
    std::unique_ptr<views::Highlight> highlight_;
    QElapsedTimer progressClock_;  ///< since the progress bar last moved
    bool latitudeGiven_ = false;   ///< the file being opened got its latitude from the user
    PlanDialog* planDialog_ = nullptr;
    QAction* showPlan_ = nullptr;
    QAction* closePlan_ = nullptr;
};

}  // namespace apsida::app
