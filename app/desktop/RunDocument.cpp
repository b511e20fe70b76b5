#include "RunDocument.h"

#include <QFileInfo>
#include <stdexcept>

#include "core/base/Units.h"
#include "io/RawLogReader.h"

namespace apsida::app {

core::ProcessingSettings processingSettings(
    const io::ProjectSettings& s, const std::map<std::size_t, core::StationOverride>& overrides) {
    core::ProcessingSettings p;
    p.run.point.station.estimator = s.estimator;
    p.run.point.station.formula = s.formula;
    p.run.point.overrides = overrides;
    p.run.continuous.outputStep = s.step;
    p.run.continuous.closeOnStations = !s.openEnded;
    p.tieOn = s.tieOn;
    return p;
}

namespace {

std::shared_ptr<const core::ProcessedRun> process(
    const io::RawLogFile& log, const io::ProjectSettings& settings,
    const std::map<std::size_t, core::StationOverride>& overrides,
    const core::ProgressCallback& progress) {
    core::ProcessingSettings p = processingSettings(settings, overrides);
    p.run.progress = progress;
    core::Result<core::ProcessedRun> r = core::processLog(log.log, p);
    if (!r)
        throw std::runtime_error(log.path + ": " + r.error());
    return std::make_shared<const core::ProcessedRun>(std::move(r).value());
}

std::shared_ptr<const io::RawLogFile> readLog(const std::string& path,
                                              const std::optional<double>& latitudeDeg) {
    io::RawLogReadOptions options;
    options.latitudeDeg = latitudeDeg;
    return std::make_shared<const io::RawLogFile>(io::readRawLog(path, options));
}

}  // namespace

RunOutcome loadAndProcess(const QString& path, const core::ProgressCallback& progress) {
    RunOutcome out;
    if (QFileInfo(path).suffix().compare(QStringLiteral("apsida"), Qt::CaseInsensitive) == 0) {
        const io::Project project = io::readProject(path.toStdString());
        out.projectPath = path;
        out.settings = project.settings;
        out.log = readLog(project.logPath, project.settings.latitudeDeg);
        if (!project.logChecksum.empty() &&
            io::fileChecksum(project.logPath) != project.logChecksum)
            out.warning = QObject::tr(
                "The raw log changed since the project was saved; the "
                "station overrides may no longer fit it.");
        for (const auto& [index, o] : project.overrides)
            out.overrides[index] = o.change;
    } else {
        out.log = readLog(path.toStdString(), std::nullopt);
    }
    out.run = process(*out.log, out.settings, out.overrides, progress);
    return out;
}

RunOutcome reprocess(std::shared_ptr<const io::RawLogFile> log, const io::ProjectSettings& settings,
                     const std::map<std::size_t, core::StationOverride>& overrides,
                     const core::ProgressCallback& progress) {
    RunOutcome out;
    out.log = std::move(log);
    out.settings = settings;
    out.overrides = overrides;
    out.run = process(*out.log, settings, overrides, progress);
    return out;
}

RunDocument::RunDocument(QObject* parent) : QObject(parent) {}

core::StationOverride RunDocument::overrideOf(std::size_t station) const {
    const auto it = overrides_.find(station);
    return it == overrides_.end() ? core::StationOverride{} : it->second;
}

void RunDocument::install(RunOutcome outcome) {
    log_ = std::move(outcome.log);
    settings_ = outcome.settings;
    overrides_.clear();
    for (auto& [index, o] : outcome.overrides)
        if (!o.empty())
            overrides_[index] = o;
    run_ = std::move(outcome.run);
    if (!outcome.projectPath.isEmpty())
        projectPath_ = outcome.projectPath;
    emit changed();
}

io::Project RunDocument::project() const {
    io::Project p;
    p.logPath = log_->path;
    p.logSize = static_cast<std::uintmax_t>(QFileInfo(QString::fromStdString(log_->path)).size());
    p.logChecksum = io::fileChecksum(log_->path);
    p.settings = settings_;
    for (const auto& [index, o] : overrides_) {
        io::ProjectOverride po;
        po.change = o;
        if (index < run_->run.point.stations.size())
            po.startTime = run_->run.point.stations[index].segment.startTime;
        p.overrides[index] = po;
    }
    return p;
}

void RunDocument::saveProject(const QString& path) {
    io::writeProject(path.toStdString(), project());
    projectPath_ = path;
}

}  // namespace apsida::app
