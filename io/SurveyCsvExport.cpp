#include "SurveyCsvExport.h"

#include <algorithm>
#include <vector>

#include "CsvFormat.h"
#include "core/base/Units.h"

namespace apsida::io {

namespace {

struct Column {
    const char* english;
    const char* russian;
};

}  // namespace

std::string surveyCsv(const core::ProcessedRun& run, const ExportContext& context,
                      const SurveyCsvOptions& options) {
    const bool comma = options.locale == CsvLocale::Comma;
    const char separator = comma ? ';' : ',';
    const bool withGrid = !context.grid.empty();
    const bool withAbsolute = context.site.rotaryTableElevation.has_value();

    std::vector<Column> columns = {{"md_m", "Глубина по стволу, м"},
                                   {"inclination_deg", "Зенитный угол, °"},
                                   {"azimuth_deg", "Азимут истинный, °"}};
    if (withGrid)
        columns.push_back({"grid_azimuth_deg", "Азимут дирекционный, °"});
    columns.push_back({"tvd_m", "Глубина по вертикали, м"});
    columns.push_back({"md_minus_tvd_m", "Удлинение, м"});
    if (withAbsolute)
        columns.push_back({"absolute_depth_m", "Абсолютная отметка, м"});
    columns.insert(columns.end(), {{"north_m", "Север, м"},
                                   {"east_m", "Восток, м"},
                                   {"displacement_m", "Смещение, м"},
                                   {"displacement_azimuth_deg", "Азимут смещения, °"},
                                   {"dls_deg_per_10m", "Интенсивность, °/10 м"}});

    std::string out = comma ? "\xEF\xBB\xBF" : "";
    for (std::size_t k = 0; k < columns.size(); ++k) {
        if (k > 0)
            out += separator;
        out += csvField(comma ? columns[k].russian : columns[k].english, separator);
    }
    out += '\n';

    const auto decimalMark = [&](std::string s) {
        if (comma)
            std::replace(s.begin(), s.end(), '.', ',');
        return s;
    };
    const auto number = [&](double value, int decimals) {
        return decimalMark(formatFixed(value, decimals));
    };
    const auto degrees = [&](double radians, int decimals) {
        return decimalMark(formatDegrees(radians, decimals));
    };
    for (std::size_t i = 0; i < run.trajectory.size(); ++i) {
        const core::TrajectoryPoint& p = run.trajectory[i];
        std::vector<std::string> cells = {number(p.station.measuredDepth, 2),
                                          degrees(p.station.inclination, 2),
                                          degrees(p.station.azimuth, 2)};
        if (withGrid) {
            const GridValues* g = context.gridAt(i);
            cells.push_back(g ? degrees(core::units::wrapTwoPi(g->gridAzimuth), 2) : std::string{});
        }
        cells.push_back(number(p.verticalDepth, 2));
        cells.push_back(number(p.station.measuredDepth - p.verticalDepth, 2));
        if (withAbsolute)
            cells.push_back(number(*context.site.rotaryTableElevation - p.verticalDepth, 2));
        cells.push_back(number(p.north, 2));
        cells.push_back(number(p.east, 2));
        cells.push_back(number(p.displacement(), 2));
        cells.push_back(degrees(p.displacementAzimuth(), 2));
        cells.push_back(degrees(p.doglegPer(10.0), 3));
        for (std::size_t k = 0; k < cells.size(); ++k) {
            if (k > 0)
                out += separator;
            out += cells[k];
        }
        out += '\n';
    }
    return out;
}

}  // namespace apsida::io
