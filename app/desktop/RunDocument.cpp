#include "RunDocument.h"

#include <QFileInfo>
#include <stdexcept>

#include "io/RawLogReader.h"

namespace apsida::app {

namespace {

/// The overrides that change something (an empty one is no override).
run::Overrides effective(const run::Overrides& overrides) {
    run::Overrides out;
    for (const auto& [index, o] : overrides)
        if (!o.empty())
            out[index] = o;
    return out;
}

}  // namespace

RunOutcome loadAndProcess(const QString& path, const io::ProjectSettings& logDefaults,
                          const core::ProgressCallback& progress,
                          const std::function<void(std::shared_ptr<const io::RawLogFile>)>& read) {
    RunOutcome out;
    io::ProjectSettings settings = logDefaults;
    run::Overrides overrides;
    std::string logPath = path.toStdString();
    if (QFileInfo(path).suffix().compare(QStringLiteral("apsida"), Qt::CaseInsensitive) == 0) {
        const io::Project project = io::readProject(path.toStdString());
        out.projectPath = path;
        settings = project.settings;
        logPath = project.logPath;
        if (!project.logChecksum.empty() && io::fileChecksum(logPath) != project.logChecksum)
            out.warning = QObject::tr(
                "The raw log changed since the project was saved; the "
                "station overrides may no longer fit it.");
        for (const auto& [index, o] : project.overrides)
            overrides[index] = o.change;
    }
    constexpr double kReadShare = 0.4;  // of the bar: reading, then processing
    run::ReadOptions options;
    options.latitudeLater = true;
    if (progress)
        options.progress = [&progress](double done) { return progress(kReadShare * done); };
    const auto log = run::readLog(logPath, settings, options);
    if (read)
        read(log);
    if (!log->hasLatitude() && !settings.latitudeDeg) {
        out.needsLatitude = true;
        out.log = log;
        out.settings = settings;
        out.overrides = effective(overrides);
        return out;
    }
    core::ProgressCallback processing;
    if (progress)
        processing = [&progress](double done) {
            return progress(kReadShare + (1.0 - kReadShare) * done);
        };
    out.run = std::make_shared<const run::Run>(
        run::process(log, settings, effective(overrides), processing));
    return out;
}

RunOutcome reprocess(std::shared_ptr<const io::RawLogFile> log, const io::ProjectSettings& settings,
                     const run::Overrides& overrides, const core::ProgressCallback& progress) {
    RunOutcome out;
    out.run = std::make_shared<const run::Run>(
        run::process(std::move(log), settings, effective(overrides), progress));
    return out;
}

RunDocument::RunDocument(QObject* parent) : QObject(parent) {}

core::StationOverride RunDocument::overrideOf(std::size_t station) const {
    if (!run_)
        return {};
    const auto it = run_->overrides.find(station);
    return it == run_->overrides.end() ? core::StationOverride{} : it->second;
}

void RunDocument::install(RunOutcome outcome) {
    run_ = std::move(outcome.run);
    if (!outcome.projectPath.isEmpty())
        projectPath_ = outcome.projectPath;
    emit changed();
}

io::Project RunDocument::project() const {
    io::Project p;
    p.logPath = run_->log->path;
    p.logSize =
        static_cast<std::uintmax_t>(QFileInfo(QString::fromStdString(run_->log->path)).size());
    p.logChecksum = io::fileChecksum(run_->log->path);
    p.settings = run_->settings;
    for (const auto& [index, o] : run_->overrides) {
        io::ProjectOverride po;
        po.change = o;
        if (index < run_->result.run.point.stations.size())
            po.startTime = run_->result.run.point.stations[index].segment.startTime;
        p.overrides[index] = po;
    }
    return p;
}

void RunDocument::saveProject(const QString& path) {
    io::writeProject(path.toStdString(), project());
    projectPath_ = path;
}

}  // namespace apsida::app
