#include "TrajectoryTable.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "CsvFormat.h"
#include "CsvTable.h"
#include "InputError.h"
#include "core/base/Units.h"
#include "core/uncertainty/ErrorEllipse.h"

namespace apsida::io {

namespace {

/// The horizontal 95 % ellipse and σ_TVD of one point (core::pointAccuracy), or four empty cells
/// without a covariance; the major axis's azimuth empty where it has none (a circle).
std::string uncertaintyCells(const std::span<const core::PointAccuracy>& accuracy, std::size_t i) {
    if (i >= accuracy.size())
        return ",,,,";
    const core::PointAccuracy& a = accuracy[i];
    return ',' + formatFixed(a.horizontal.semiMajor, 4) + ',' +
           formatFixed(a.horizontal.semiMinor, 4) + ',' +
           (a.orientationDefined ? formatDegrees(a.horizontal.orientation, 4) : "") + ',' +
           formatFixed(a.sigmaVertical, 4);
}

std::string table(std::span<const core::TrajectoryPoint> points,
                  const std::span<const core::SurveyPoint>* survey,
                  const std::span<const core::PointAccuracy>* covariance,
                  const std::span<const GridValues>* grid) {
    std::ostringstream csv;
    csv << "md_m,inclination_deg,azimuth_deg,tvd_m,north_m,east_m,dls_deg_per_10m"
        << (survey ? ",source,dls_deg_per_30m,displacement_m,displacement_azimuth_deg,"
                     "sigma_azimuth_deg,quality"
                   : "")
        << (grid ? ",grid_azimuth_deg,grid_easting_m,grid_northing_m" : "")
        << (covariance ? ",ellipse95_major_m,ellipse95_minor_m,ellipse95_major_azimuth_deg,"
                         "sigma_tvd_m"
                       : "")
        << (survey ? ",sigma_inclination_deg,sigma_azimuth_tool_deg,sigma_inclination_tool_deg"
                   : "")
        << '\n';
    for (std::size_t i = 0; i < points.size(); ++i) {
        const core::TrajectoryPoint& p = points[i];
        csv << formatFixed(p.station.measuredDepth, 4) << ','
            << formatDegrees(p.station.inclination, 4) << ',' << formatDegrees(p.station.azimuth, 4)
            << ',' << formatFixed(p.verticalDepth, 4) << ',' << formatFixed(p.north, 4) << ','
            << formatFixed(p.east, 4) << ',' << formatDegrees(p.doglegPer(10.0), 4);
        if (survey && i < survey->size()) {
            const core::SurveyPoint& sp = (*survey)[i];
            csv << ',' << (sp.source == core::SurveySource::Station ? "station" : "continuous")
                << ',' << formatDegrees(p.doglegPer(30.0), 4) << ','
                << formatFixed(p.displacement(), 4) << ','
                << formatDegrees(p.displacementAzimuth(), 4) << ','
                << (sp.azimuthDefined ? formatDegrees(sp.azimuthSigma, 4) : std::string{}) << ','
                << (sp.bridged          ? "bridged"
                    : sp.azimuthDefined ? "ok"
                                        : "vertical");
        }
        if (grid && i < grid->size()) {
            const GridValues& g = (*grid)[i];
            csv << ',' << formatDegrees(g.gridAzimuth, 4) << ',' << formatFixed(g.easting, 3) << ','
                << formatFixed(g.northing, 3);
        }
        if (covariance)
            csv << uncertaintyCells(*covariance, i);
        if (survey && i < survey->size())
            csv << ',' << formatDegrees((*survey)[i].inclinationSigma, 6) << ','
                << ((*survey)[i].azimuthDefined ? formatDegrees((*survey)[i].azimuthSigmaTool, 6)
                                                : std::string{})
                << ',' << formatDegrees((*survey)[i].inclinationSigmaTool, 6);
        csv << '\n';
    }
    return csv.str();
}

}  // namespace

std::string trajectoryCsv(std::span<const core::TrajectoryPoint> points) {
    return table(points, nullptr, nullptr, nullptr);
}

std::string trajectoryCsv(std::span<const core::TrajectoryPoint> points,
                          std::span<const core::SurveyPoint> survey,
                          std::span<const core::PointAccuracy> covariance) {
    return table(points, &survey, &covariance, nullptr);
}

std::string trajectoryCsv(std::span<const core::TrajectoryPoint> points,
                          std::span<const core::SurveyPoint> survey,
                          std::span<const core::PointAccuracy> covariance,
                          std::span<const GridValues> grid) {
    return table(points, &survey, &covariance, &grid);
}

std::string comparisonCsv(std::span<const core::ComparisonRow> rows) {
    std::ostringstream csv;
    csv << "md_m,kind,inclination_in_deg,inclination_out_deg,azimuth_in_deg,azimuth_out_deg,"
           "inclination_difference_deg,azimuth_difference_deg,azimuth_tolerance_deg,accepted,"
           "sigma_daz_deg,sigma_dinc_deg,within_expected\n";
    for (const core::ComparisonRow& r : rows) {
        csv << formatFixed(r.measuredDepth, 3) << ','
            << (r.kind == core::ComparisonRow::Kind::Continuous ? "continuous" : "station") << ','
            << formatDegrees(r.inclinationIn) << ',' << formatDegrees(r.inclinationOut) << ','
            << formatDegrees(r.azimuthIn) << ',' << formatDegrees(r.azimuthOut) << ','
            << formatDegrees(r.inclinationDifference) << ',' << formatDegrees(r.azimuthDifference)
            << ',' << formatDegrees(r.azimuthTolerance) << ',' << (r.accepted ? "yes" : "no");
        // The expected band's σ; empty where the budget states none.
        if (r.expectedStated)
            csv << ',' << formatDegrees(r.azimuthDifferenceSigma) << ','
                << formatDegrees(r.inclinationDifferenceSigma) << ','
                << (r.withinExpected ? "yes" : "no");
        else
            csv << ",,,";
        csv << '\n';
    }
    return csv.str();
}

std::vector<core::SurveyStation> SurveyTable::stations() const {
    std::vector<core::SurveyStation> out;
    out.reserve(rows.size());
    for (const SurveyRow& row : rows)
        out.push_back(row.station);
    return out;
}

namespace {

/// A σ cell [deg] as radians; empty: not defined. Refused when negative.
std::optional<double> sigmaCell(const CsvTable& table, const CsvTable::Row& row,
                                std::size_t column) {
    const std::optional<double> deg = table.optionalNumber(row, column);
    if (deg && *deg < 0.0)
        throw InputError(table.path(), row.line,
                         "column '" + table.header()[column] + "': " + formatFixed(*deg) +
                             " deg is negative (a 1 sigma)");
    return deg ? std::optional<double>(core::units::degToRad(*deg)) : std::nullopt;
}

core::SurveySource sourceCell(const CsvTable& table, const CsvTable::Row& row, std::size_t column) {
    if (column >= row.cells.size())
        throw InputError(table.path(), row.line,
                         "expected " + std::to_string(table.header().size()) + " values, found " +
                             std::to_string(row.cells.size()));
    const std::string& cell = row.cells[column];
    if (cell == "station")
        return core::SurveySource::Station;
    if (cell == "continuous")
        return core::SurveySource::Continuous;
    throw InputError(table.path(), row.line,
                     "column 'source': '" + cell + "' is neither station nor continuous");
}

}  // namespace

SurveyTable readSurveyTable(const std::string& path) {
    const CsvTable table = CsvTable::read(path);
    if (table.header().size() < 3)
        throw InputError(path, table.headerLine(),
                         "a survey needs three columns: MD [m], inclination and azimuth [deg]");
    const auto sigmaAzimuth = table.findColumn("sigma_azimuth_deg");
    const auto sigmaInclination = table.findColumn("sigma_inclination_deg");
    const auto sigmaAzimuthTool = table.findColumn("sigma_azimuth_tool_deg");
    const auto sigmaInclinationTool = table.findColumn("sigma_inclination_tool_deg");
    const auto source = table.findColumn("source");
    SurveyTable out;
    out.headerLine = table.headerLine();
    out.hasSigmaAzimuth = sigmaAzimuth.has_value();
    out.hasSigmaInclination = sigmaInclination.has_value();
    out.hasSource = source.has_value();
    for (const CsvTable::Row& row : table.rows()) {
        const double md = table.number(row, 0);
        const double inc = table.number(row, 1);
        const double az = table.number(row, 2);
        if (inc < 0.0 || inc > 180.0)
            throw InputError(path, row.line,
                             "inclination " + formatFixed(inc) + " deg outside 0...180");
        if (!out.rows.empty() && !(md > out.rows.back().station.measuredDepth))
            throw InputError(path, row.line,
                             "measured depth " + formatFixed(md) + " m does not increase");
        SurveyRow r;
        r.station = {md, core::units::degToRad(inc),
                     core::units::wrapTwoPi(core::units::degToRad(az))};
        r.line = row.line;
        if (sigmaAzimuth)
            r.sigmaAzimuth = sigmaCell(table, row, *sigmaAzimuth);
        if (sigmaInclination)
            r.sigmaInclination = sigmaCell(table, row, *sigmaInclination);
        if (sigmaAzimuthTool)
            r.sigmaAzimuthTool = sigmaCell(table, row, *sigmaAzimuthTool);
        if (sigmaInclinationTool)
            r.sigmaInclinationTool = sigmaCell(table, row, *sigmaInclinationTool);
        if (source)
            r.source = sourceCell(table, row, *source);
        out.rows.push_back(r);
    }
    if (out.rows.empty())
        throw InputError(path, "no survey rows");
    return out;
}

}  // namespace apsida::io
