#pragma once
// The survey table for spreadsheets (инклинограмма): one row per trajectory point with MD,
// inclination, true azimuth, the grid azimuth where a grid was chosen, TVD, MD − TVD (удлинение),
// the absolute depth EKB − TVD where the rotary-table elevation is known, north, east, the
// horizontal displacement and its direction, and the dogleg severity per 10 m.

#include <string>

#include "ExportContext.h"
#include "core/processing/Processing.h"

namespace apsida::io {

enum class CsvLocale {
    Point,  ///< ',' between fields, '.' decimal mark, English column names (machine-readable)
    /// ';' between fields, ',' decimal mark, Russian column names and a UTF-8 byte order mark:
    /// what a spreadsheet in a Russian locale opens directly (Excel reads UTF-8 Cyrillic only
    /// with the mark).
    Comma,
};

struct SurveyCsvOptions {
    CsvLocale locale = CsvLocale::Point;
};

/// The table as text, '\n' line ends, one header row. Columns (Point locale): md_m,
/// inclination_deg, azimuth_deg, grid_azimuth_deg (only with context.grid), tvd_m,
/// md_minus_tvd_m, absolute_depth_m (only with the site's EKB), north_m, east_m, displacement_m,
/// displacement_azimuth_deg, dls_deg_per_10m. A grid value missing for a point is an empty cell.
std::string surveyCsv(const core::ProcessedRun& run, const ExportContext& context,
                      const SurveyCsvOptions& options = {});

}  // namespace apsida::io
