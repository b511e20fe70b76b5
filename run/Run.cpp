#include "run/Run.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "core/base/Units.h"
#include "geodesy/GridProjection.h"
#include "geodesy/GridSystem.h"
#include "io/InputError.h"
#include "io/RawLogReader.h"
#include "io/TruthTable.h"
#include "run/Version.h"

namespace apsida::run {

std::shared_ptr<const io::RawLogFile> readLog(const std::string& path,
                                              const io::ProjectSettings& settings,
                                              const ReadOptions& read) {
    io::RawLogReadOptions options;
    options.requireLatitude = !settings.latitudeDeg.has_value() && !read.latitudeLater;
    options.progress = read.progress;
    try {
        return std::make_shared<const io::RawLogFile>(io::readRawLog(path, options));
    } catch (const io::ReadCancelled&) {
        throw Cancelled();
    }
}

core::ProcessingSettings processingSettings(const io::ProjectSettings& s,
                                            const Overrides& overrides) {
    core::ProcessingSettings p;
    p.run.point.station.estimator = s.estimator;
    p.run.point.station.formula = s.formula;
    p.run.point.overrides = overrides;
    p.run.continuous.outputStep = s.step;
    p.run.continuous.closeOnStations = !s.openEnded;
    if (s.latitudeDeg)
        p.run.latitude = core::units::degToRad(*s.latitudeDeg);
    p.tieOn = s.tieOn;
    p.tool = s.tool;
    return p;
}

std::optional<GridTrajectory> gridTrajectory(const std::vector<core::TrajectoryPoint>& trajectory,
                                             const core::WellSite& site, const std::string& text) {
    if (text == "none")
        return std::nullopt;
    const auto system = geodesy::GridSystem::parse(text);
    if (!system)
        throw io::InputError("grid", system.error());
    const auto projection =
        geodesy::GridProjection::create(system.value(), site.latitude, site.longitude);
    if (!projection)
        throw io::InputError("grid", text + ": " + projection.error());
    GridTrajectory out;
    out.values.reserve(trajectory.size());
    for (const core::TrajectoryPoint& p : trajectory) {
        const auto g = projection->toGridExact(p.north, p.east);
        if (!g)
            throw std::runtime_error("grid " + text + ": " + g.error());
        out.values.push_back({g->easting, g->northing, projection->gridAzimuth(p.station.azimuth)});
    }
    out.crsName = projection->crsName();
    out.wellhead = {projection->wellhead().easting, projection->wellhead().northing, 0.0};
    out.convergence = projection->convergence();
    out.scale = projection->scale();
    out.withinAreaOfUse = projection->withinAreaOfUse();
    return out;
}

io::RunDescription describe(const io::RawLogFile& log, const io::ProjectSettings& settings,
                            const core::ProcessedRun& result,
                            const std::optional<GridTrajectory>& grid, const core::WellSite& site) {
    io::RunDescription d;
    d.estimator = settings.estimator;
    d.formula = settings.formula;
    d.outputStep = settings.step;
    d.spansClosed = !settings.openEnded;
    d.doglegPer = settings.doglegPer;
    d.grid = settings.grid;
    d.gridName = grid ? grid->crsName : std::string();
    d.latitudeUsed = site.latitude;
    if (log.hasLatitude())
        d.latitudeOfLog = log.log.site.latitude;
    d.latitudeFromSettings = settings.latitudeDeg.has_value();
    // The project's well data win over the log's (docs/ARCHITECTURE.md, "run").
    const io::WellData& w = settings.well;
    const auto parameter = [&](const char* mnemonic) {
        for (const io::LasHeaderItem& p : log.parameters) {
            std::string m = p.mnemonic;
            for (char& c : m)
                c = static_cast<char>(c >= 'a' && c <= 'z' ? c - 'a' + 'A' : c);
            if (m == mnemonic)
                return p.value;
        }
        return std::string();
    };
    d.padFromProject = !w.pad.empty();
    d.pad = d.padFromProject ? w.pad : log.header.strings.location;
    d.crewFromProject = !w.crew.empty();
    d.crew = d.crewFromProject ? w.crew : parameter("CREW");
    d.calibrationFromProject = !w.calibrationDate.empty();
    d.calibrationDate = d.calibrationFromProject ? w.calibrationDate : parameter("CALD");
    d.elevationFromProject = w.rotaryTableElevation.has_value();
    d.rotaryTableElevation = site.rotaryTableElevation;
    if (w.sectionAzimuthDeg)
        d.sectionAzimuth = core::units::degToRad(*w.sectionAzimuthDeg);
    d.tieSource = result.tieSource;
    d.tieOn = result.tieOn;
    d.logName = std::filesystem::path(log.path).filename().string();
    std::error_code ec;
    const auto size = std::filesystem::file_size(log.path, ec);
    d.logSize = ec ? 0 : size;
    d.softwareVersion = kVersion;
    d.tool = settings.tool;
    return d;
}

std::vector<io::Warning> runWarnings(const io::RawLogFile& log, const core::ProcessedRun& result,
                                     const Overrides& overrides) {
    std::vector<io::Warning> out;
    const std::size_t stations = result.run.point.stations.size();
    for (const auto& [index, change] : overrides)
        if (index >= stations && !change.empty())
            out.push_back(io::Warning::make(log.path, 0, io::WarningKind::OverrideUnknownStation,
                                            {std::to_string(index + 1), std::to_string(stations)}));
    return out;
}

Run process(std::shared_ptr<const io::RawLogFile> log, const io::ProjectSettings& settings,
            const Overrides& overrides, const core::ProgressCallback& progress) {
    Run run;
    run.log = std::move(log);
    run.settings = settings;
    run.overrides = overrides;
    run.site = run.log->log.site;
    if (settings.latitudeDeg) {
        const double lat = *settings.latitudeDeg;
        if (!std::isfinite(lat) || std::abs(lat) > 90.0)
            throw io::InputError("latitude", "the latitude given is out of range [-90, 90]");
        run.site.latitude = core::units::degToRad(lat);
    } else if (!run.log->hasLatitude()) {
        throw io::InputError(run.log->path, "no latitude: ~W LATI is missing; give --latitude");
    }
    if (settings.well.rotaryTableElevation)
        run.site.rotaryTableElevation = *settings.well.rotaryTableElevation;
    core::ProcessingSettings p = processingSettings(settings, overrides);
    p.run.progress = progress;
    core::Result<core::ProcessedRun> r = core::processLog(run.log->log, p);
    if (!r) {
        if (r.error() == core::kCancelled)
            throw Cancelled();
        throw io::InputError(run.log->path, r.error());
    }
    run.result = std::move(r).value();
    run.grid = gridTrajectory(run.result.trajectory, run.site, settings.grid);
    run.description = describe(*run.log, settings, run.result, run.grid, run.site);
    run.warnings = run.log->warnings;
    for (io::Warning& w : runWarnings(*run.log, run.result, overrides))
        run.warnings.push_back(std::move(w));
    // The simulator's truth beside the log (<stem>.truth.csv): the azimuth-error view plots the
    // actual error against it. One that cannot be read is a warning, never a refusal.
    const std::string truthPath = io::truthPathBeside(run.log->path);
    std::error_code ec;
    if (std::filesystem::is_regular_file(truthPath, ec)) {
        try {
            run.truth = io::readTruthTable(truthPath);
        } catch (const io::InputError& e) {
            run.warnings.push_back(
                io::Warning::make(truthPath, 0, io::WarningKind::TruthUnreadable, {e.what()}));
        }
    }
    return run;
}

}  // namespace apsida::run
