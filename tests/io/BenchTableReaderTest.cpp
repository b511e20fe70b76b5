// readBenchTable (io/BenchTableReader.h). The good table is the seed paper's bench table as shipped
// in resources/samples/paper-bench-table.csv (a copy of shared/reference/paper-bench-table.csv):
// its rates are in deg/h and must come back in rad/s (5.468 deg/h = 5.468 * pi / 180 / 3600 rad/s),
// its reference azimuths 0, 10, ..., 90 deg in rad. The bad tables are tests/data/bench/*.csv, each
// of which says in its comment which line is wrong; the messages follow shared/spec/cli.md.

#include "io/BenchTableReader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "TestSupport.h"

namespace apsida::io {
namespace {

using test::inputErrorLineOf;
using test::inputErrorOf;

const std::string kPaperTable =
    std::string(APSIDA_RESOURCES_DIR) + "/samples/paper-bench-table.csv";
const std::string kBenchData = std::string(APSIDA_TEST_DATA_DIR) + "/bench";

// Written out independently of core/base/Units.h.
constexpr double kRadpsPerDegph = std::numbers::pi / 180.0 / 3600.0;
constexpr double kRadPerDeg = std::numbers::pi / 180.0;

void expectRelNear(double actual, double expected) {
    EXPECT_NEAR(actual, expected, 1e-14 * std::abs(expected)) << "expected " << expected;
}

TEST(BenchTableReader, PaperTableRowsAndLines) {
    const auto rows = readBenchTable(kPaperTable);
    ASSERT_EQ(rows.size(), 10u);
    for (std::size_t i = 0; i < rows.size(); ++i) {
        EXPECT_EQ(rows[i].line, 7 + i);  // header on line 6
        ASSERT_TRUE(rows[i].row.referenceAzimuth.has_value());
        EXPECT_NEAR(*rows[i].row.referenceAzimuth, 10.0 * static_cast<double>(i) * kRadPerDeg,
                    1e-15);
    }
}

TEST(BenchTableReader, PaperTableRatesInRadPerSecond) {
    const auto rows = readBenchTable(kPaperTable);
    ASSERT_EQ(rows.size(), 10u);
    // First row: 0,5.468,13.165,5.414,-2.033,5.548
    const auto& first = rows.front().row;
    expectRelNear(first.w0First, 5.468 * kRadpsPerDegph);
    expectRelNear(first.w90, 13.165 * kRadpsPerDegph);
    expectRelNear(first.w180, 5.414 * kRadpsPerDegph);
    expectRelNear(first.w270, -2.033 * kRadpsPerDegph);
    expectRelNear(first.w0Second, 5.548 * kRadpsPerDegph);
    EXPECT_EQ(*first.referenceAzimuth, 0.0);
    // Last row: 90,13.165,5.414,-2.033,5.548,13.262
    const auto& last = rows.back().row;
    expectRelNear(last.w0First, 13.165 * kRadpsPerDegph);
    expectRelNear(last.w90, 5.414 * kRadpsPerDegph);
    expectRelNear(last.w180, -2.033 * kRadpsPerDegph);
    expectRelNear(last.w270, 5.548 * kRadpsPerDegph);
    expectRelNear(last.w0Second, 13.262 * kRadpsPerDegph);
    expectRelNear(*last.referenceAzimuth, std::numbers::pi / 2.0);
    // Row 5 (line 11): 40,10.287,11.553,0.879,-0.07,10.298
    const auto& fifth = rows[4].row;
    expectRelNear(fifth.w180, 0.879 * kRadpsPerDegph);
    expectRelNear(fifth.w270, -0.07 * kRadpsPerDegph);
    expectRelNear(*fifth.referenceAzimuth, 40.0 * kRadPerDeg);
}

TEST(BenchTableReader, WithoutReferenceColumn) {
    const auto rows = readBenchTable(kBenchData + "/no-reference.csv");
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_EQ(rows[0].line, 4u);
    for (const auto& r : rows)
        EXPECT_FALSE(r.row.referenceAzimuth.has_value());
    expectRelNear(rows[2].row.w0Second, 8.272 * kRadpsPerDegph);
}

TEST(BenchTableReader, EmptyReferenceCellMeansNoReference) {
    const auto rows = readBenchTable(kBenchData + "/partial-reference.csv");
    ASSERT_EQ(rows.size(), 3u);
    ASSERT_TRUE(rows[0].row.referenceAzimuth.has_value());
    EXPECT_FALSE(rows[1].row.referenceAzimuth.has_value());
    ASSERT_TRUE(rows[2].row.referenceAzimuth.has_value());
    expectRelNear(*rows[2].row.referenceAzimuth, 20.0 * kRadPerDeg);
}

TEST(BenchTableReader, MissingFile) {
    const std::string path = kBenchData + "/does-not-exist.csv";
    const std::string msg = inputErrorOf([&] { readBenchTable(path); });
    EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << msg;
    EXPECT_NE(msg.find("cannot open"), std::string::npos) << msg;
}

TEST(BenchTableReader, EmptyFile) {
    const std::string path = kBenchData + "/empty.csv";
    EXPECT_EQ(inputErrorOf([&] { readBenchTable(path); }), path + ": the file is empty");
}

TEST(BenchTableReader, MissingColumnAtHeaderLine) {
    const std::string path = kBenchData + "/missing-column.csv";
    EXPECT_EQ(inputErrorOf([&] { readBenchTable(path); }), path + ":4: missing column 'w180'");
    EXPECT_EQ(inputErrorLineOf([&] { readBenchTable(path); }), 4);
}

TEST(BenchTableReader, TextInANumber) {
    const std::string path = kBenchData + "/text-in-number.csv";
    const std::string msg = inputErrorOf([&] { readBenchTable(path); });
    EXPECT_EQ(msg.rfind(path + ":5: ", 0), 0u) << msg;
    EXPECT_NE(msg.find("'w90'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("abc"), std::string::npos) << msg;
    EXPECT_EQ(inputErrorLineOf([&] { readBenchTable(path); }), 5);
}

TEST(BenchTableReader, WrongNumberOfValues) {
    const std::string path = kBenchData + "/wrong-count.csv";
    EXPECT_EQ(inputErrorOf([&] { readBenchTable(path); }), path + ":6: expected 6 values, found 5");
}

TEST(BenchTableReader, HeaderOnly) {
    // No line applies: spec/cli.md's "FILE: what is wrong" form.
    const std::string path = kBenchData + "/header-only.csv";
    const std::string msg = inputErrorOf([&] { readBenchTable(path); });
    EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << msg;
    EXPECT_NE(msg.find("no rows"), std::string::npos) << msg;
    EXPECT_EQ(inputErrorLineOf([&] { readBenchTable(path); }), 0);
}

TEST(BenchTableReader, InfiniteRate) {
    const std::string path = kBenchData + "/infinite-rate.csv";
    EXPECT_EQ(inputErrorOf([&] { readBenchTable(path); }),
              path + ":3: column 'w270' is not finite");
}

TEST(BenchTableReader, InfiniteReferenceRefused) {
    // An infinite reference azimuth has no meaning; accepting it yields NaN errors downstream.
    const std::string path = kBenchData + "/infinite-reference.csv";
    const std::string msg = inputErrorOf([&] { readBenchTable(path); });
    EXPECT_EQ(msg.rfind(path + ":4: ", 0), 0u) << msg;
}

TEST(BenchTableReader, NanReferenceRefused) {
    const std::string path = kBenchData + "/nan-reference.csv";
    const std::string msg = inputErrorOf([&] { readBenchTable(path); });
    EXPECT_EQ(msg.rfind(path + ":3: ", 0), 0u) << msg;
}

}  // namespace
}  // namespace apsida::io
