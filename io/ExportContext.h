#pragma once
// What every export of a processed run needs beside the run itself: the log's descriptive strings,
// where the well is, the map-grid values of the trajectory points (when a grid was chosen) and
// the software that made the file. The exports (SurveyCsvExport, ProcessedLasWriter,
// WitsmlTrajectoryWriter, ResultJson) are pure functions of a core::ProcessedRun and this.

#include <string>
#include <vector>

#include "RawLogFile.h"
#include "RunDescription.h"
#include "TrajectoryTable.h"
#include "core/base/RawLog.h"

namespace apsida::io {

struct ExportContext {
    RawLogStrings strings;  ///< WELL, FLD, COMP, DATE, ... as read from the raw log
    core::WellSite site;    ///< latitude, longitude, ELEV, EKB
    /// One per trajectory point (geodesy/GridProjection), or empty when no grid was chosen.
    std::vector<GridValues> grid;
    std::string softwareVersion;  ///< e.g. "0.1.0" (apsida::kVersion)
    std::string sourceFile;       ///< the raw log's file name, for the headers; may be empty
    /// Start and end of the survey as xsd:dateTime with a zone ("2024-05-14T09:30:00+05:00");
    /// empty when not known (a raw log carries only elapsed time).
    std::string timeStart, timeEnd;
    /// The processing parameters as run::describe states them (latitude of the log and used, the
    /// tie-on's source, the grid's name, ...).
    RunDescription description;
    /// The run's warnings (run::Run::warnings): result.json lists them all.
    std::vector<Warning> warnings;

    /// The grid values of trajectory point i, if the grid is given for it.
    [[nodiscard]] const GridValues* gridAt(std::size_t i) const {
        return i < grid.size() ? &grid[i] : nullptr;
    }
};

}  // namespace apsida::io
