#include "TruthTable.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "CsvFormat.h"
#include "InputError.h"
#include "NumberParsing.h"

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

namespace {

std::vector<std::string_view> fields(std::string_view line) {
    std::vector<std::string_view> out;
    std::size_t start = 0;
    for (;;) {
        const std::size_t comma = line.find(',', start);
        out.push_back(line.substr(start, comma == std::string_view::npos ? comma : comma - start));
        if (comma == std::string_view::npos)
            return out;
        start = comma + 1;
    }
}

}  // namespace

std::vector<TruthPoint> readTruthTable(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError(path, "cannot be read");
    std::string line;
    std::size_t number = 0;
    std::size_t md = 0, inc = 0, az = 0;
    bool header = false;
    std::vector<TruthPoint> out;
    constexpr double kDeg = 3.14159265358979323846 / 180.0;
    while (std::getline(in, line)) {
        ++number;
        if (!line.empty() && line.back() == '\r')
            line.pop_back();
        if (line.empty())
            continue;
        const std::vector<std::string_view> f = fields(line);
        if (!header) {
            std::size_t found = 0;
            for (std::size_t i = 0; i < f.size(); ++i) {
                if (f[i] == "md_m") {
                    md = i;
                    found |= 1;
                } else if (f[i] == "inclination_deg") {
                    inc = i;
                    found |= 2;
                } else if (f[i] == "azimuth_deg") {
                    az = i;
                    found |= 4;
                }
            }
            if (found != 7)
                throw InputError(path, number,
                                 "a truth file needs the columns md_m, inclination_deg and "
                                 "azimuth_deg");
            header = true;
            continue;
        }
        const std::size_t need = std::max({md, inc, az});
        if (f.size() <= need)
            throw InputError(path, number,
                             "expected at least " + std::to_string(need + 1) + " values, found " +
                                 std::to_string(f.size()));
        const auto m = parseDouble(f[md]), i = parseDouble(f[inc]), a = parseDouble(f[az]);
        if (!m || !i || !a || !std::isfinite(*m) || !std::isfinite(*i) || !std::isfinite(*a))
            throw InputError(path, number, "a value is not a finite number");
        if (!out.empty() && *m < out.back().measuredDepth)
            throw InputError(path, number, "MD goes back");
        out.push_back({*m, *i * kDeg, *a * kDeg});
    }
    if (!header)
        throw InputError(path, "empty: no header row");
    return out;
}

std::string truthPathBeside(const std::string& logPath) {
    const std::filesystem::path p(logPath);
    return (p.parent_path() / (p.stem().string() + ".truth.csv")).string();
}

}  // namespace apsida::io
