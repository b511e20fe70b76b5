#pragma once
// What the desktop app has open: the raw log as read, the user's settings and station overrides,
// and the processed run they give. Changing settings or overrides goes through reprocess(); the
// MainWindow runs the heavy parts on a worker (Processor) and installs the outcome here.

#include <QObject>
#include <QString>
#include <map>
#include <memory>
#include <optional>

#include "core/processing/Processing.h"
#include "io/ProjectFile.h"
#include "io/RawLogFile.h"

namespace apsida::app {

/// Everything one processing job produces; made on a worker, installed on the GUI thread.
struct RunOutcome {
    std::shared_ptr<const io::RawLogFile> log;
    io::ProjectSettings settings;
    std::map<std::size_t, core::StationOverride> overrides;
    std::shared_ptr<const core::ProcessedRun> run;
    QString projectPath;  ///< empty for a log opened without a project
    QString warning;      ///< e.g. the log changed since the project was saved
};

/// The processing settings of core for the user's settings and overrides.
core::ProcessingSettings processingSettings(
    const io::ProjectSettings& settings,
    const std::map<std::size_t, core::StationOverride>& overrides);

/// Reads a raw log or a project (by its extension, `.apsida`) and processes it; throws
/// io::InputError on a bad file, std::runtime_error when processing fails or is cancelled.
RunOutcome loadAndProcess(const QString& path, const core::ProgressCallback& progress);

/// Processes an open log again with other settings or overrides.
RunOutcome reprocess(std::shared_ptr<const io::RawLogFile> log, const io::ProjectSettings& settings,
                     const std::map<std::size_t, core::StationOverride>& overrides,
                     const core::ProgressCallback& progress);

class RunDocument : public QObject {
    Q_OBJECT
  public:
    explicit RunDocument(QObject* parent = nullptr);

    [[nodiscard]] bool isOpen() const { return static_cast<bool>(run_); }
    [[nodiscard]] const io::RawLogFile& log() const { return *log_; }
    [[nodiscard]] std::shared_ptr<const io::RawLogFile> logPointer() const { return log_; }
    [[nodiscard]] const core::ProcessedRun& run() const { return *run_; }
    [[nodiscard]] const io::ProjectSettings& settings() const { return settings_; }
    [[nodiscard]] const std::map<std::size_t, core::StationOverride>& overrides() const {
        return overrides_;
    }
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
    std::shared_ptr<const io::RawLogFile> log_;
    io::ProjectSettings settings_;
    std::map<std::size_t, core::StationOverride> overrides_;
    std::shared_ptr<const core::ProcessedRun> run_;
    QString projectPath_;
};

}  // namespace apsida::app
