#pragma once
// The trajectory tables of shared/spec/cli.md: trajectory.csv of `process` (with its `source`
// column) and the output of `trajectory`; and the survey CSV that `trajectory` and `uncertainty`
// read (first three columns MD [m], inclination and true azimuth [deg]).

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/MinimumCurvature.h"

namespace apsida::io {

/// `md_m,inclination_deg,azimuth_deg,tvd_m,north_m,east_m,dls_deg_per_10m` (`trajectory`).
std::string trajectoryCsv(std::span<const core::TrajectoryPoint> points);

/// The same with the `source` column of `process`: one per point, "station" or "continuous".
std::string trajectoryCsv(std::span<const core::TrajectoryPoint> points,
                          std::span<const std::string_view> sources);

struct SurveyTable {
    std::vector<core::SurveyStation> stations;  ///< SI units
    std::vector<std::size_t> lines;             ///< the source line of each
};

/// Reads a survey CSV: one header row, '#' comments, at least three numeric columns. Throws
/// InputError "FILE:LINE: what" on a bad cell, an inclination outside 0…180°, or MD that does
/// not increase.
SurveyTable readSurveyTable(const std::string& path);

}  // namespace apsida::io
