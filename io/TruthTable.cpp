#include "TruthTable.h"

#include <sstream>

#include "CsvFormat.h"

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

}  // namespace apsida::io
