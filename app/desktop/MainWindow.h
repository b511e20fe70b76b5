#pragma once
// The main window wires things together and does not process: the document, the worker, the
// views and the station table, the menus, the undo stack, the status bar with progress and cancel.

#include <QMainWindow>
#include <QStringList>
#include <functional>
#include <string>
#include <vector>

#include "Processor.h"
#include "RunDocument.h"

class QAction;
class QLabel;
class QMenu;
class QProgressBar;
class QPushButton;
class QTabWidget;
class QTableView;
class QUndoStack;

namespace apsida::views {
class RunView;
class StationTableModel;
}  // namespace apsida::views

namespace apsida::app {

class MainWindow : public QMainWindow {
    Q_OBJECT
  public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Opens a raw log or a project on the worker; false when busy.
    bool openFile(const QString& path);
    /// Saves the project atomically; false (with a message) on failure.
    bool saveProject(const QString& path);
    /// Writes the well passport of the open run (the same code as apsida-cli --report).
    bool exportPassport(const QString& path, const QString& language);
    /// Writes one export of the open run atomically: csv, las, witsml or json.
    bool exportData(const QString& path, const QString& format);
    /// File ▸ Export ▸ Everything: the tables, result.json, every export and passport.pdf into the
    /// folder, committed together — the files apsida-cli process writes, from the same code.
    bool exportAll(const QString& folder, const QString& language);

    [[nodiscard]] RunDocument& document() { return document_; }
    [[nodiscard]] QUndoStack& undoStack() { return *undo_; }
    [[nodiscard]] QTableView& stationTable() { return *table_; }
    [[nodiscard]] views::StationTableModel& stationModel() { return *model_; }
    [[nodiscard]] QTabWidget& viewTabs() { return *tabs_; }
    /// The view by its command-line name (cli.md: trajectory, plan, section, azimuth-error,
    /// whipstock, raw-log, stations), or null.
    [[nodiscard]] QWidget* viewByName(const QString& name) const;
    [[nodiscard]] bool busy() const { return processor_.busy(); }

    /// The edits of the review, each undoable (they reprocess on the worker).
    void setStationFormula(std::size_t station, std::optional<core::FormulaPolicy> formula);
    void setStationExcluded(std::size_t station, bool excluded);
    /// The quadrant branch near horizontal (none: the run's neighbours' rule).
    void setStationQuadrant(std::size_t station, std::optional<core::QuadrantChoice> quadrant);
    void setPositionExcluded(std::size_t station, std::size_t position, bool excluded);
    void setSettings(const io::ProjectSettings& settings);
    /// The 95 % error ellipses of the 3D, plan and section views on or off (View menu).
    void showEllipses(bool show);

  signals:
    /// A job ended (success or failure); the document holds the latest run.
    void processed(bool ok);

  protected:
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;
    void closeEvent(QCloseEvent* event) override;

  private:
    void buildMenus();
    [[nodiscard]] QString uiLanguage() const;
    bool writeFiles(const std::function<std::vector<std::string>()>& write, const QString& what);
    void buildViews();
    void refresh();
    void startJob(Processor::Job job, const QString& what);
    void applyOverride(std::size_t station, const core::StationOverride& change);
    void applySettings(const io::ProjectSettings& settings);
    void onFinished(const std::shared_ptr<RunOutcome>& outcome);
    void onFailed(const QString& message, bool badInput, bool cancelled);
    void openDialog();
    void saveAsDialog();
    void settingsDialog();
    void allanDialog();
    void rememberRecent(const QString& path);
    void rebuildRecentMenu();
    void updateStationMenu();
    [[nodiscard]] std::optional<std::size_t> currentStation() const;
    void runQueued();

    RunDocument document_;
    Processor processor_;
    QUndoStack* undo_ = nullptr;
    views::StationTableModel* model_ = nullptr;
    QTableView* table_ = nullptr;
    QTabWidget* tabs_ = nullptr;
    std::vector<std::pair<QString, views::RunView*>> views_;
    QProgressBar* progress_ = nullptr;
    QPushButton* cancel_ = nullptr;
    QLabel* status_ = nullptr;
    QMenu* recentMenu_ = nullptr;
    QMenu* stationMenu_ = nullptr;
    QString pendingProjectPath_;
    Processor::Job queued_;
    QString queuedText_;
};

}  // namespace apsida::app
