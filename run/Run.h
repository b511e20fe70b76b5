#pragma once
// One run, as both front ends make it: the raw log read as it is (the log's own values kept),
// the user's settings and station overrides mapped once onto core's, core::processLog, and the
// trajectory on the map grid. apsida-cli process and the desktop call these and nothing else to
// process; run/Outputs.h writes what a run produces.

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/processing/Processing.h"
#include "io/ProjectFile.h"
#include "io/RawLogFile.h"
#include "io/RunDescription.h"
#include "io/TrajectoryTable.h"
#include "io/TruthTable.h"

namespace apsida::run {

using Overrides = std::map<std::size_t, core::StationOverride>;

/// The trajectory on the map grid the settings name: one value per trajectory point, the CRS, the
/// wellhead on it, the meridian convergence γ [rad] and the scale factor there.
struct GridTrajectory {
    std::vector<io::GridValues> values;
    std::string crsName;
    io::GridValues wellhead;
    double convergence = 0.0;
    double scale = 1.0;
    bool withinAreaOfUse = true;
};

/// A processed run with everything its outputs need.
struct Run {
    std::shared_ptr<const io::RawLogFile> log;
    io::ProjectSettings settings;
    Overrides overrides;
    core::ProcessedRun result;
    std::optional<GridTrajectory> grid;  ///< none when the settings' grid is "none"
    core::WellSite site;                 ///< the log's, with the settings' latitude
    io::RunDescription description;
    /// Everything the user must hear of, in order: the log's (the LAS reader's and the raw-log
    /// profile's, each with its file, line, kind, values and, where one applies, the sample's
    /// time), then the run's own (an override for a station the log does not have). The CLI
    /// prints them, result.json lists them, the passport's QC section and the desktop word them
    /// (text/Wording.h).
    std::vector<io::Warning> warnings;
    /// The simulator's truth file beside the log (<stem>.truth.csv), empty when there is none.
    std::vector<io::TruthPoint> truth;
};

/// The run's own warnings: each override for a station the processed log does not have.
std::vector<io::Warning> runWarnings(const io::RawLogFile& log, const core::ProcessedRun& result,
                                     const Overrides& overrides);

/// How a log is read beside the settings.
struct ReadOptions {
    /// The share of the file read (0…1); false stops the read with Cancelled. Optional.
    core::ProgressCallback progress;
    /// Read a log without LATI even though the settings give no latitude yet (the desktop asks
    /// for one before it processes); process() still refuses a run without a latitude.
    bool latitudeLater = false;
};

/// Reads a raw log for a run with these settings: a log without LATI is read when the settings
/// give a latitude (the log's values are never replaced: the settings override them in the
/// processing). Throws io::InputError on a bad file, Cancelled when the progress said stop.
std::shared_ptr<const io::RawLogFile> readLog(const std::string& path,
                                              const io::ProjectSettings& settings,
                                              const ReadOptions& options = {});

/// core's settings for the user's settings and overrides: the one mapping of both front ends.
core::ProcessingSettings processingSettings(const io::ProjectSettings& settings,
                                            const Overrides& overrides);

/// The trajectory's points on the grid `system` names (geodesy::GridSystem::parse), from the
/// wellhead at `site`; none for "none". Throws io::InputError naming the setting when the grid is
/// not known or cannot hold the wellhead, std::runtime_error when a point cannot be projected.
std::optional<GridTrajectory> gridTrajectory(const std::vector<core::TrajectoryPoint>& trajectory,
                                             const core::WellSite& site, const std::string& system);

/// The cancelled run's exception (the progress callback returned false).
struct Cancelled : std::runtime_error {
    Cancelled() : std::runtime_error("cancelled") {}
};

/// Processes the log with the settings and overrides: core::processLog, then the grid, then the
/// description. Throws io::InputError when the log and settings cannot make a run (no latitude
/// anywhere, a bad grid), Cancelled, or std::runtime_error when the processing fails.
Run process(std::shared_ptr<const io::RawLogFile> log, const io::ProjectSettings& settings,
            const Overrides& overrides, const core::ProgressCallback& progress = {});

/// The description of a run's processing parameters (Run::description is this).
io::RunDescription describe(const io::RawLogFile& log, const io::ProjectSettings& settings,
                            const core::ProcessedRun& result,
                            const std::optional<GridTrajectory>& grid, const core::WellSite& site);

}  // namespace apsida::run
