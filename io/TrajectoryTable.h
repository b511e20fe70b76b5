#pragma once
// The trajectory tables of shared/spec/cli.md: trajectory.csv of `process` (with its `source`
// column) and the output of `trajectory`; and the survey CSV that `trajectory` and `uncertainty`
// read (first three columns MD [m], inclination and true azimuth [deg]).

#include <Eigen/Core>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/processing/RunComparison.h"
#include "core/processing/RunSurvey.h"
#include "core/trajectory/MinimumCurvature.h"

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
/// grid columns of the overload below) from the position covariance (1σ NEV per point,
/// ProcessedRun::positionCovariance; empty cells where it is empty)
/// `ellipse95_major_m,ellipse95_minor_m,ellipse95_major_azimuth_deg,sigma_tvd_m`: the horizontal
/// 95 % ellipse's semi-axes and the azimuth of its major axis (empty where it has none), and the
/// 1σ of TVD; last `sigma_inclination_deg` (SurveyPoint::inclinationSigma, 6 decimals), which
/// `uncertainty --model apsida-1ax` reads back.
std::string trajectoryCsv(std::span<const core::TrajectoryPoint> points,
                          std::span<const core::SurveyPoint> survey,
                          std::span<const Eigen::Matrix3d> covariance);

/// The same with `grid_azimuth_deg,grid_easting_m,grid_northing_m` (one GridValues per point)
/// before the covariance columns.
std::string trajectoryCsv(std::span<const core::TrajectoryPoint> points,
                          std::span<const core::SurveyPoint> survey,
                          std::span<const Eigen::Matrix3d> covariance,
                          std::span<const GridValues> grid);

/// The in-run / out-run comparison: md_m, kind, the two inclinations and azimuths, their
/// differences, the azimuth tolerance applied and `accepted` (yes/no).
std::string comparisonCsv(std::span<const core::ComparisonRow> rows);

struct SurveyTable {
    std::vector<core::SurveyStation> stations;  ///< SI units
    std::vector<std::size_t> lines;             ///< the source line of each
};

/// Reads a survey CSV: one header row, '#' comments, at least three numeric columns. Throws
/// InputError "FILE:LINE: what" on a bad cell, an inclination outside 0…180°, or MD that does
/// not increase.
SurveyTable readSurveyTable(const std::string& path);

}  // namespace apsida::io
