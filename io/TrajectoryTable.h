#pragma once
// The trajectory tables of shared/spec/cli.md: trajectory.csv of `process` (with its `source`
// column) and the output of `trajectory`; and, beside their writer, the reader of the survey CSV
// that `trajectory` and `uncertainty` read (first three columns MD [m], inclination and true
// azimuth [deg]; trajectory.csv's σ and source columns where the file has them).

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/processing/RunComparison.h"
#include "core/processing/RunSurvey.h"
#include "core/trajectory/MinimumCurvature.h"
#include "core/uncertainty/ErrorEllipse.h"

namespace apsida::io {

/// `md_m,inclination_deg,azimuth_deg,tvd_m,north_m,east_m,dls_deg_per_10m` (`trajectory`).
std::string trajectoryCsv(std::span<const core::TrajectoryPoint> points);

/// A trajectory point on the map grid (geodesy/GridProjection): easting and northing [m] (on
/// Gauss–Krüger grids Y and X) and the grid azimuth [rad].
struct GridValues {
    double easting = 0.0;
    double northing = 0.0;
    double gridAzimuth = 0.0;
};

/// trajectory.csv of `process`: the same columns, then `source` ("station" or "continuous") and,
/// beyond the contract, `dls_deg_per_30m,displacement_m,displacement_azimuth_deg,
/// sigma_azimuth_deg,quality` (quality: "ok", "bridged" for a point held across a singular
/// stretch, "vertical" for a station whose azimuth was taken from a neighbour), then (after the
/// grid columns of the overload below) from each point's accuracy (ProcessedRun::accuracy,
/// core::pointAccuracy of its 1σ NEV covariance, stated once per run; empty cells where it is
/// empty)
/// `ellipse95_major_m,ellipse95_minor_m,ellipse95_major_azimuth_deg,sigma_tvd_m`: the horizontal
/// 95 % ellipse's semi-axes and the azimuth of its major axis (empty where it has none), and the
/// 1σ of TVD; last `sigma_inclination_deg` (SurveyPoint::inclinationSigma, 6 decimals) and the
/// parts of the two σ that are the tool's errors, common to the run,
/// `sigma_azimuth_tool_deg,sigma_inclination_tool_deg`, which `uncertainty --model apsida-1ax`
/// reads back.
std::string trajectoryCsv(std::span<const core::TrajectoryPoint> points,
                          std::span<const core::SurveyPoint> survey,
                          std::span<const core::PointAccuracy> accuracy);

/// The same with `grid_azimuth_deg,grid_easting_m,grid_northing_m` (one GridValues per point)
/// before the covariance columns.
std::string trajectoryCsv(std::span<const core::TrajectoryPoint> points,
                          std::span<const core::SurveyPoint> survey,
                          std::span<const core::PointAccuracy> accuracy,
                          std::span<const GridValues> grid);

/// The in-run / out-run comparison: md_m, kind, the two inclinations and azimuths, their
/// differences, the azimuth tolerance applied and `accepted` (yes/no); then the expected 1σ of
/// the two differences (sigma_daz_deg, sigma_dinc_deg: core::expectComparison, the two passes'
/// budget with the sources they share counted once) and `within_expected` (yes/no: both within
/// ±2σ); the three empty where the budget states none.
std::string comparisonCsv(std::span<const core::ComparisonRow> rows);

/// One row of a survey CSV, in SI units.
struct SurveyRow {
    core::SurveyStation station;
    std::size_t line = 0;  ///< its line in the file
    /// 1σ of the azimuth and of the inclination [rad] (sigma_azimuth_deg, sigma_inclination_deg);
    /// none without the column or where its cell is empty (not defined: a vertical station).
    std::optional<double> sigmaAzimuth;
    std::optional<double> sigmaInclination;
    /// Their parts that are the tool's own errors, common to the run (sigma_azimuth_tool_deg,
    /// sigma_inclination_tool_deg), likewise.
    std::optional<double> sigmaAzimuthTool;
    std::optional<double> sigmaInclinationTool;
    /// The `source` column (station or continuous); Station without the column.
    core::SurveySource source = core::SurveySource::Station;
};

struct SurveyTable {
    std::vector<SurveyRow> rows;
    std::size_t headerLine = 0;  ///< the header's line in the file
    /// Which of the optional columns, found by their header names, the file has.
    bool hasSigmaAzimuth = false;
    bool hasSigmaInclination = false;
    bool hasSource = false;

    /// The rows' stations, for minimum curvature.
    [[nodiscard]] std::vector<core::SurveyStation> stations() const;
};

/// Reads a survey CSV: one header row, '#' comments, at least three columns, the first three MD
/// [m], inclination and true azimuth [deg]; and, where the header names them (the trajectory.csv
/// of `process`), `sigma_azimuth_deg` and `sigma_inclination_deg` (1σ [deg], empty cells: not
/// defined) and `source` (`station` or `continuous`). Throws InputError "FILE:LINE: what" on a bad
/// or missing cell, an inclination outside 0…180°, a negative σ, a source of another name, or MD
/// that does not increase.
SurveyTable readSurveyTable(const std::string& path);

}  // namespace apsida::io
