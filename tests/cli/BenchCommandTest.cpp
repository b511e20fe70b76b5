// `apsida-cli bench` on the seed paper's bench table ("Results of compassing mode test",
// shared/reference/paper-bench-table.csv, shipped as resources/samples/paper-bench-table.csv).
// Expected numbers: the paper's own omega_x1, omega_x2 (deg/h) and dA_deg columns of that file.
// Tolerances from the acceptance issue: with --estimator paper, omega within 0.002 deg/h, the
// error within 0.01 deg and max |error| = 1.09 +- 0.01 deg; with --estimator corrected
// max |error| <= 1.01 deg; with --estimator lsq (the default) rms <= 0.58 deg. Output format from
// shared/spec/cli.md: header reference_deg,omega1_degph,omega2_degph,azimuth_deg,error_deg, 4
// decimals, error_deg (and reference_deg) empty without a reference.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "CliRunner.h"

namespace apsida::cli::test {
namespace {

const std::string kPaperTable =
    std::string(APSIDA_RESOURCES_DIR) + "/samples/paper-bench-table.csv";
const std::string kSharedPaperTable =
    std::string(APSIDA_SHARED_DIR) + "/reference/paper-bench-table.csv";
const std::string kBenchData = std::string(APSIDA_TEST_DATA_DIR) + "/bench";
const std::string kHeader = "reference_deg,omega1_degph,omega2_degph,azimuth_deg,error_deg";

/// One row of the paper's table, read by the test itself (not by apsida_io).
struct PaperRow {
    double reference = 0.0, omega1 = 0.0, omega2 = 0.0, errorDeg = 0.0;
};

std::vector<PaperRow> readPaperRows(const std::string& path) {
    std::ifstream in(path);
    EXPECT_TRUE(in) << "cannot open " << path;
    std::vector<PaperRow> rows;
    std::string line;
    bool header = true;
    std::vector<std::string> names;
    while (std::getline(in, line)) {
        if (line.empty() || line.front() == '#')
            continue;
        const auto fields = splitFields(line);
        if (header) {
            names = fields;
            header = false;
            continue;
        }
        auto column = [&](const std::string& name) {
            const auto it = std::find(names.begin(), names.end(), name);
            EXPECT_NE(it, names.end()) << "no column " << name;
            return std::stod(fields.at(static_cast<std::size_t>(it - names.begin())));
        };
        rows.push_back(
            {column("reference_deg"), column("omega_x1"), column("omega_x2"), column("dA_deg")});
    }
    return rows;
}

/// One data row of the CLI's output; empty fields are nothing.
struct OutRow {
    std::vector<std::string> text;
    std::optional<double> reference, omega1, omega2, azimuth, error;
};

std::optional<double> numberOrNothing(const std::string& field) {
    if (field.empty())
        return std::nullopt;
    return std::stod(field);
}

const std::regex kFourDecimals(R"(-?[0-9]+\.[0-9]{4})");

/// Checks the whole of stdout (header, 5 fields a row, 4 decimals) and returns the data rows.
std::vector<OutRow> parseBenchOutput(const std::string& out) {
    std::vector<OutRow> rows;
    EXPECT_FALSE(out.empty());
    if (out.empty())
        return rows;
    EXPECT_EQ(out.back(), '\n') << "output does not end with a newline";
    const auto lines = splitLines(out);
    EXPECT_EQ(lines.at(0), kHeader);
    for (std::size_t i = 1; i < lines.size(); ++i) {
        OutRow r;
        r.text = splitFields(lines[i]);
        EXPECT_EQ(r.text.size(), 5u) << "line " << i + 1 << ": " << lines[i];
        if (r.text.size() != 5u)
            continue;
        for (const auto& f : r.text) {
            EXPECT_TRUE(f.empty() || std::regex_match(f, kFourDecimals))
                << "line " << i + 1 << ": '" << f << "' is not a number with 4 decimals";
        }
        r.reference = numberOrNothing(r.text[0]);
        r.omega1 = numberOrNothing(r.text[1]);
        r.omega2 = numberOrNothing(r.text[2]);
        r.azimuth = numberOrNothing(r.text[3]);
        r.error = numberOrNothing(r.text[4]);
        rows.push_back(r);
    }
    return rows;
}

struct Summary {
    double maxAbsError = 0.0, rms = 0.0;
};

Summary summarize(const std::vector<OutRow>& rows) {
    Summary s;
    double sumSq = 0.0;
    int n = 0;
    for (const auto& r : rows) {
        if (!r.error)
            continue;
        s.maxAbsError = std::max(s.maxAbsError, std::abs(*r.error));
        sumSq += *r.error * *r.error;
        ++n;
    }
    s.rms = n > 0 ? std::sqrt(sumSq / n) : std::nan("");
    return s;
}

/// Runs bench on the paper's table and checks the run ended well; the rows of its output.
std::vector<OutRow> benchPaperTable(const std::vector<std::string>& extra) {
    std::vector<std::string> args{"bench", kPaperTable};
    args.insert(args.end(), extra.begin(), extra.end());
    const CliRun run = runCli(args);
    EXPECT_TRUE(run.exited);
    EXPECT_EQ(run.exitCode, 0) << run.err;
    return parseBenchOutput(run.out);
}

double wrap180(double deg) {
    double r = std::fmod(deg + 180.0, 360.0);
    if (r < 0.0)
        r += 360.0;
    return r - 180.0;
}

TEST(CliBench, ShippedSampleIsTheSharedReference) {
    if (!std::filesystem::exists(kSharedPaperTable)) {
        GTEST_SKIP() << kSharedPaperTable << " is not beside the repository";
    }
    std::ifstream a(kPaperTable, std::ios::binary), b(kSharedPaperTable, std::ios::binary);
    std::stringstream sa, sb;
    sa << a.rdbuf();
    sb << b.rdbuf();
    EXPECT_FALSE(sa.str().empty());
    EXPECT_EQ(sa.str(), sb.str());
}

TEST(CliBench, PaperEstimatorReproducesThePapersTable) {
    const auto expected = readPaperRows(kPaperTable);
    ASSERT_EQ(expected.size(), 10u);
    const auto rows = benchPaperTable({"--estimator", "paper"});
    ASSERT_EQ(rows.size(), expected.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
        SCOPED_TRACE("row " + std::to_string(i + 1) + " (reference " +
                     std::to_string(expected[i].reference) + " deg)");
        ASSERT_TRUE(rows[i].reference && rows[i].omega1 && rows[i].omega2 && rows[i].error);
        EXPECT_NEAR(*rows[i].reference, expected[i].reference, 1e-9);
        EXPECT_NEAR(*rows[i].omega1, expected[i].omega1, 0.002);
        EXPECT_NEAR(*rows[i].omega2, expected[i].omega2, 0.002);
        EXPECT_NEAR(*rows[i].error, expected[i].errorDeg, 0.01);
    }
    EXPECT_NEAR(summarize(rows).maxAbsError, 1.09, 0.01);
}

TEST(CliBench, CorrectedEstimatorMaxError) {
    const auto rows = benchPaperTable({"--estimator", "corrected"});
    ASSERT_EQ(rows.size(), 10u);
    for (const auto& r : rows)
        ASSERT_TRUE(r.error.has_value());
    EXPECT_LE(summarize(rows).maxAbsError, 1.01);
}

TEST(CliBench, LeastSquaresRms) {
    const auto rows = benchPaperTable({"--estimator", "lsq"});
    ASSERT_EQ(rows.size(), 10u);
    for (const auto& r : rows)
        ASSERT_TRUE(r.error.has_value());
    EXPECT_LE(summarize(rows).rms, 0.58);
}

TEST(CliBench, DefaultEstimatorIsLeastSquares) {
    const CliRun byDefault = runCli({"bench", kPaperTable});
    const CliRun lsq = runCli({"bench", kPaperTable, "--estimator", "lsq"});
    const CliRun paper = runCli({"bench", kPaperTable, "--estimator", "paper"});
    EXPECT_EQ(byDefault.exitCode, 0) << byDefault.err;
    EXPECT_FALSE(byDefault.out.empty());
    EXPECT_EQ(byDefault.out, lsq.out);
    EXPECT_NE(byDefault.out, paper.out);  // the estimators do differ on this table
}

TEST(CliBench, ColumnsAgreeWithEachOther) {
    // azimuth = atan2(omega1, omega2) in [0, 360), error = azimuth - reference in (-180, 180]
    // (core/station/BenchTest.h); the slack covers the 4-decimal rounding of omega (~7 deg/h).
    for (const char* estimator : {"paper", "corrected", "lsq"}) {
        SCOPED_TRACE(estimator);
        const auto rows = benchPaperTable({"--estimator", estimator});
        ASSERT_EQ(rows.size(), 10u);
        for (const auto& r : rows) {
            ASSERT_TRUE(r.omega1 && r.omega2 && r.azimuth && r.reference && r.error);
            double az = std::atan2(*r.omega1, *r.omega2) * 180.0 / std::numbers::pi;
            if (az < 0.0)
                az += 360.0;
            EXPECT_GE(*r.azimuth, 0.0);
            EXPECT_LT(*r.azimuth, 360.0);
            EXPECT_NEAR(wrap180(*r.azimuth - az), 0.0, 0.002);
            EXPECT_NEAR(wrap180(*r.azimuth - *r.reference - *r.error), 0.0, 0.0002);
        }
    }
}

TEST(CliBench, WithoutReferenceErrorIsEmpty) {
    const CliRun run = runCli({"bench", kBenchData + "/no-reference.csv"});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const auto rows = parseBenchOutput(run.out);
    ASSERT_EQ(rows.size(), 3u);
    for (const auto& r : rows) {
        ASSERT_EQ(r.text.size(), 5u);
        EXPECT_EQ(r.text[0], "");  // reference_deg
        EXPECT_EQ(r.text[4], "");  // error_deg
        EXPECT_TRUE(r.omega1 && r.omega2 && r.azimuth);
    }
}

TEST(CliBench, EmptyReferenceCellGivesEmptyErrorOnThatRowOnly) {
    const CliRun run = runCli({"bench", kBenchData + "/partial-reference.csv"});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const auto rows = parseBenchOutput(run.out);
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_EQ(rows[0].text[0], "0.0000");
    EXPECT_TRUE(rows[0].error.has_value());
    EXPECT_EQ(rows[1].text[0], "");
    EXPECT_EQ(rows[1].text[4], "");
    EXPECT_EQ(rows[2].text[0], "20.0000");
    EXPECT_TRUE(rows[2].error.has_value());
}

TEST(CliBench, SameRatesSameNumbersWithOrWithoutReference) {
    // no-reference.csv holds the first three rows of the paper's table: omega and azimuth must
    // not depend on whether a reference is given.
    const CliRun with = runCli({"bench", kPaperTable});
    const CliRun without = runCli({"bench", kBenchData + "/no-reference.csv"});
    const auto a = parseBenchOutput(with.out);
    const auto b = parseBenchOutput(without.out);
    ASSERT_GE(a.size(), 3u);
    ASSERT_EQ(b.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(a[i].text[1], b[i].text[1]);
        EXPECT_EQ(a[i].text[2], b[i].text[2]);
        EXPECT_EQ(a[i].text[3], b[i].text[3]);
    }
}

}  // namespace
}  // namespace apsida::cli::test
