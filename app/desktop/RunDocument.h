#pragma once
// What the desktop app has open: the raw log as read, the user's settings and station overrides,
// and the processed run they give (run::Run, the run layer both front ends share). Changing
// settings or overrides goes through reprocess(); the MainWindow runs the heavy parts on a worker
// (Processor) and installs the outcome here.

#include <QObject>
#include <QString>
#include <functional>
#include <map>
#include <memory>
#include <optional>

#include "io/ProjectFile.h"
#include "io/RawLogFile.h"
#include "run/Run.h"

namespace apsida::app {

/// Everything one processing job produces; made on a worker, installed on the GUI thread.
struct RunOutcome {
    std::shared_ptr<const run::Run> run;
    QString projectPath;  ///< empty for a log opened without a project
    QString warning;      ///< e.g. the log changed since the project was saved
    /// A log without LATI and no latitude in the settings: read, not processed (run is null);
    /// the window asks for a latitude and processes `log` with `settings` and `overrides`.
    bool needsLatitude = false;
    std::shared_ptr<const io::RawLogFile> log;
    io::ProjectSettings settings;
    run::Overrides overrides;
};

/// Reads a raw log or a project (by its extension, `.apsida`) and processes it; a bare log starts
/// from `logDefaults` (the company defaults), a project from its own settings. Throws
/// io::InputError on a bad file, std::runtime_error when processing fails (run::Cancelled when
/// cancelled). Progress: the read is the first 40 %, then the processing; both cancellable.
/// `read`, when given, gets the log as soon as it is read, before it is processed (the window
/// shows it meanwhile).
RunOutcome loadAndProcess(
    const QString& path, const io::ProjectSettings& logDefaults,
    const core::ProgressCallback& progress,
    const std::function<void(std::shared_ptr<const io::RawLogFile>)>& read = {});

/// Processes an open log again with other settings or overrides; the log is not read again (a
/// latitude or any other override is the processing's).
RunOutcome reprocess(std::shared_ptr<const io::RawLogFile> log, const io::ProjectSettings& settings,
                     const run::Overrides& overrides, const core::ProgressCallback& progress);

class RunDocument : public QObject {
    Q_OBJECT
  public:
    explicit RunDocument(QObject* parent = nullptr);

    [[nodiscard]] bool isOpen() const { return static_cast<bool>(run_); }
    [[nodiscard]] const io::RawLogFile& log() const { return *run_->log; }
    [[nodiscard]] std::shared_ptr<const io::RawLogFile> logPointer() const { return run_->log; }
    /// The processed run (core's result) and the whole run of the run layer.
    [[nodiscard]] const core::ProcessedRun& run() const { return run_->result; }
    [[nodiscard]] const run::Run& processed() const { return *run_; }
    [[nodiscard]] std::shared_ptr<const run::Run> processedPointer() const { return run_; }
    [[nodiscard]] const io::ProjectSettings& settings() const { return run_->settings; }
    [[nodiscard]] const run::Overrides& overrides() const { return run_->overrides; }
    [[nodiscard]] core::StationOverride overrideOf(std::size_t station) const;
    [[nodiscard]] const QString& projectPath() const { return projectPath_; }

    /// Installs the outcome of a job and tells the views.
    void install(RunOutcome outcome);
    /// The project as it would be saved.
    [[nodiscard]] io::Project project() const;
    /// Saves atomically; remembers the path. Throws on failure.
    void saveProject(const QString& path);

  signals:
    void changed();

  private:
    std::shared_ptr<const run::Run> run_;
    QString projectPath_;
};

}  // namespace apsida::app
