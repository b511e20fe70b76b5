#pragma once
// The project file (`.apsida`, JSON): which raw log (its path and checksum), the user's settings
// and the overrides made in the station review, so that a project reopens exactly. Written
// atomically; a raw log is never modified. Refused with "FILE:LINE: what" when it does not parse.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "core/base/RawLog.h"
#include "core/processing/PointSurvey.h"
#include "core/sensor/ToolModel.h"
#include "core/station/RateSolver.h"
#include "core/station/StationSettings.h"

namespace apsida::io {

/// What a passport needs of the well that a raw log may lack or carry wrongly: entered by the user,
/// kept in the project, and winning over the log's own values (run::describe says which came from
/// where). Empty strings and absent values: the log's, if it has one.
struct WellData {
    std::optional<double> rotaryTableElevation;  ///< rotary table / KB above sea level [m]
    std::optional<double> sectionAzimuthDeg;     ///< of the vertical section [°, 0…360)
    std::string pad;                             ///< куст (the log's ~W LOC otherwise)
    std::string crew;                            ///< the log's ~P CREW otherwise
    /// ISO 8601 yyyy-mm-dd (a real date: readProject refuses any other); empty: the log's ~P CALD,
    /// as the log writes it.
    std::string calibrationDate;

    bool operator==(const WellData&) const = default;
};

struct ProjectSettings {
    std::optional<double> latitudeDeg;  ///< overrides the log's LATI
    core::RateEstimator estimator = core::RateEstimator::LeastSquares;
    core::FormulaPolicy formula = core::FormulaPolicy::Auto;
    double step = 10.0;        ///< MD between continuous output points [m]
    int doglegPer = 10;        ///< dogleg severity shown per 10 or 30 m
    std::string grid = "utm";  ///< geodesy::GridSystem text, or "none"
    bool openEnded = false;    ///< continuous spans not closed on stations
    std::optional<core::TieOn> tieOn;
    WellData well;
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
/// Version 2 adds "well" (WellData); version 1 files are read as they are (no well data).
/// Throws InputError (FILE:LINE: what) on a file that is not a project of a known version.
Project readProject(const std::string& path);
/// Whether `text` is a calendar date written yyyy-mm-dd (ISO 8601, years 1000–9999, the month's
/// own number of days, 29 February in leap years only).
bool isIsoDate(std::string_view text);

/// Writes atomically; the log's path is stored relative to the project's folder where it can be.
void writeProject(const std::string& path, const Project& project);

/// The JSON text of a project as written to `path` (for tests).
std::string formatProject(const std::string& path, const Project& project);

}  // namespace apsida::io
