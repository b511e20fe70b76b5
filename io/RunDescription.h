#pragma once
// The processing parameters of a run, described once (run::describe builds it) for everyone who
// states them: the passport's table, result.json's "settings", the CLI's summary. Values and
// kinds only, never sentences: each front end words them in its user's language.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "core/base/RawLog.h"
#include "core/processing/Processing.h"
#include "core/sensor/ToolModel.h"
#include "core/station/RateSolver.h"
#include "core/station/StationSettings.h"

namespace apsida::io {

struct RunDescription {
    core::RateEstimator estimator = core::RateEstimator::LeastSquares;
    core::FormulaPolicy formula = core::FormulaPolicy::Auto;
    double outputStep = 10.0;  ///< MD between continuous output points [m]
    bool spansClosed = true;   ///< continuous spans closed on the station after them
    int doglegPer = 10;        ///< dogleg severity stated per 10 or 30 m
    /// The grid as the setting names it ("utm", "EPSG:28413", "none") and the CRS it resolved to
    /// (empty without a grid).
    std::string grid;
    std::string gridName;
    double latitudeUsed = 0.0;            ///< [rad], what the processing took
    std::optional<double> latitudeOfLog;  ///< the log's ~W LATI [rad], when it has one
    bool latitudeFromSettings =
        false;  ///< the settings' latitude overrides (or stands in for) LATI
    core::TieSource tieSource = core::TieSource::VerticalAbove;
    std::optional<core::TieOn> tieOn;  ///< the tie-on used, when there is one
    /// The well data as the passport states them: the project's (io::WellData) where entered, else
    /// the log's (~W LOC, ~P CREW, ~P CALD, ~W EKB); each with where it came from.
    std::string pad, crew, calibrationDate;
    bool padFromProject = false, crewFromProject = false, calibrationFromProject = false;
    std::optional<double> rotaryTableElevation;  ///< [m]
    bool elevationFromProject = false;
    /// The vertical section's azimuth the project gives [rad]; none: the direction of the bottom
    /// point's displacement (the trade's default).
    std::optional<double> sectionAzimuth;
    std::string logName;         ///< the raw log's file name, never its path
    std::uintmax_t logSize = 0;  ///< [bytes]
    std::string logSha256;       ///< the raw log's SHA-256, 64 hex digits; empty if unreadable
                                 ///< or not yet taken (the passport takes it: run/PassportModule)
    std::string softwareVersion;
    core::ToolModel tool;  ///< the tool model the budget propagated (named with its magnitudes)
};

/// A stable code of where the trajectory starts: "user", "log", "vertical-above" (result.json).
std::string_view tieSourceCode(core::TieSource source);
/// The same as an English sentence, for the comments of exchange files (LAS ~O, WITSML), which
/// are not translated.
std::string_view tieSourceSentence(core::TieSource source);

}  // namespace apsida::io
