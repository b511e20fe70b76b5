#include "TruthTable.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "CsvFormat.h"
#include "CsvTable.h"
#include "InputError.h"
#include "core/base/Units.h"

namespace apsida::io {

namespace {

template <class Row>
void writeRows(std::ostringstream& csv, const std::vector<Row>& rows, const int* decimals) {
    for (std::size_t c = 0; c < Row::kColumns.size(); ++c)
        csv << (c ? "," : "") << Row::kColumns[c];
    csv << '\n';
    for (const Row& row : rows) {
        const auto values = row.values();
        for (std::size_t c = 0; c < values.size(); ++c)
            csv << (c ? "," : "") << formatFixed(values[c], decimals[c]);
        csv << '\n';
    }
}

}  // namespace

std::string truthCsv(const core::SimulationTruth& truth) {
    std::ostringstream csv;
    if (truth.path.empty()) {
        static constexpr int kDecimals[] = {3, 5, 5, 4, 5, 2, 2};
        writeRows(csv, truth.stations, kDecimals);
    } else {
        static constexpr int kDecimals[] = {3, 5, 5, 4, 4, 4};
        writeRows(csv, truth.path, kDecimals);
    }
    return csv.str();
}

std::vector<TruthPoint> readTruthTable(const std::string& path) {
    const CsvTable table = CsvTable::read(path);
    const std::size_t md = table.requireColumn("md_m"),
                      inc = table.requireColumn("inclination_deg"),
                      az = table.requireColumn("azimuth_deg");
    std::vector<TruthPoint> out;
    out.reserve(table.rows().size());
    for (const CsvTable::Row& row : table.rows()) {
        const double m = table.number(row, md), i = table.number(row, inc),
                     a = table.number(row, az);
        if (!std::isfinite(m) || !std::isfinite(i) || !std::isfinite(a))
            throw InputError(path, row.line, "a value is not a finite number");
        if (!out.empty() && m < out.back().measuredDepth)
            throw InputError(path, row.line, "MD goes back");
        out.push_back({m, core::units::degToRad(i), core::units::degToRad(a)});
    }
    return out;
}

std::string truthPathBeside(const std::string& logPath) {
    const std::filesystem::path p(logPath);
    return (p.parent_path() / (p.stem().string() + ".truth.csv")).string();
}

}  // namespace apsida::io
