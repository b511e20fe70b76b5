#include "BenchTableReader.h"

#include <array>
#include <cmath>

#include "CsvTable.h"
#include "InputError.h"
#include "core/base/Units.h"

namespace apsida::io {

std::vector<BenchTableRow> readBenchTable(const std::string& path) {
    const CsvTable table = CsvTable::read(path);
    const std::array<std::size_t, 5> rateColumns{
        table.requireColumn("w0_1"), table.requireColumn("w90"), table.requireColumn("w180"),
        table.requireColumn("w270"), table.requireColumn("w0_2")};
    const auto referenceColumn = table.findColumn("reference_deg");
    if (table.rows().empty())
        throw InputError(path, "the table has a header but no rows");

    std::vector<BenchTableRow> rows;
    for (const CsvTable::Row& row : table.rows()) {
        if (row.cells.size() != table.header().size()) {
            throw InputError(path, row.line,
                             "expected " + std::to_string(table.header().size()) +
                                 " values, found " + std::to_string(row.cells.size()));
        }
        std::array<double, 5> rates{};
        for (std::size_t k = 0; k < rates.size(); ++k) {
            rates[k] = table.number(row, rateColumns[k]);
            if (!std::isfinite(rates[k])) {
                throw InputError(path, row.line,
                                 "column '" + table.header()[rateColumns[k]] + "' is not finite");
            }
            rates[k] = core::units::degphToRadps(rates[k]);
        }
        BenchTableRow out;
        out.line = row.line;
        out.row = core::BenchRow{rates[0], rates[1], rates[2], rates[3], rates[4], std::nullopt};
        if (referenceColumn) {
            if (auto ref = table.optionalNumber(row, *referenceColumn)) {
                if (!std::isfinite(*ref)) {
                    throw InputError(path, row.line, "column 'reference_deg' is not finite");
                }
                out.row.referenceAzimuth = core::units::degToRad(*ref);
            }
        }
        rows.push_back(out);
    }
    return rows;
}

}  // namespace apsida::io
