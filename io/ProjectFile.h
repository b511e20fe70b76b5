#pragma once
// The project file (`.apsida`, JSON): which raw log (its path and checksum), the user's settings
// and the overrides made in the station review, so that a project reopens exactly. Written
// atomically; a raw log is never modified. Refused with "FILE:LINE: what" when it does not parse.

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "core/base/RawLog.h"
#include "core/processing/PointSurvey.h"
#include "core/sensor/ToolModel.h"
#include "core/station/RateSolver.h"
#include "core/station/StationSettings.h"

namespace apsida::io {

struct ProjectSettings {
    std::optional<double> latitudeDeg;  ///< overrides the log's LATI
    core::RateEstimator estimator = core::RateEstimator::LeastSquares;
    core::FormulaPolicy formula = core::FormulaPolicy::Auto;
    double step = 10.0;        ///< MD between continuous output points [m]
    int doglegPer = 10;        ///< dogleg severity shown per 10 or 30 m
    std::string grid = "utm";  ///< geodesy::GridSystem text, or "none"
    bool openEnded = false;    ///< continuous spans not closed on stations
    std::optional<core::TieOn> tieOn;
    /// The tool model the budget propagates (`--tool FILE.json`, the project's "tool"): the
    /// data sheet's defaults unless the user gives one.
    core::ToolModel tool = core::defaultToolModel();

    bool operator==(const ProjectSettings&) const;
};

/// An override as stored, with the station's start time to check it still points at the same
/// station when the project is reopened.
struct ProjectOverride {
    core::StationOverride change;
    double startTime = 0.0;  ///< [s]
};

struct Project {
    std::string logPath;  ///< absolute path of the raw log
    std::uintmax_t logSize = 0;
    std::string logChecksum;  ///< "fnv1a64:<16 hex digits>" of the log's bytes
    ProjectSettings settings;
    std::map<std::size_t, ProjectOverride> overrides;  ///< by 0-based station index
};

/// FNV-1a 64 of the file's bytes, as "fnv1a64:<hex>"; throws InputError if it cannot be read.
std::string fileChecksum(const std::string& path);

/// Reads a project; the log's path is resolved against the project's folder when relative.
/// Throws InputError (FILE:LINE: what) on a file that is not a project of this version.
Project readProject(const std::string& path);

/// Writes atomically; the log's path is stored relative to the project's folder where it can be.
void writeProject(const std::string& path, const Project& project);

/// The JSON text of a project as written to `path` (for tests).
std::string formatProject(const std::string& path, const Project& project);

}  // namespace apsida::io
