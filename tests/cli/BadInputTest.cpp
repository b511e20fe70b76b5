// apsida-cli on bad input and bad arguments. Expected behaviour from shared/spec/cli.md ("Exit
// codes and messages"): exit 2, one line on standard error, "FILE:LINE: what is wrong" (or "FILE:
// what" where no line applies), usage errors mapped to 2, and nothing on standard output. The bad
// tables are tests/data/bench/*.csv; each says in its comment which line is wrong.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "CliRunner.h"

namespace apsida::cli::test {
namespace {

const std::string kPaperTable =
    std::string(APSIDA_RESOURCES_DIR) + "/samples/paper-bench-table.csv";
const std::string kBenchData = std::string(APSIDA_TEST_DATA_DIR) + "/bench";

/// Exit code 2, nothing on stdout, exactly one non-empty line on stderr; returns that line.
std::string expectBadInput(const CliRun& run) {
    EXPECT_TRUE(run.exited) << "did not exit normally (code " << run.exitCode << ")";
    EXPECT_EQ(run.exitCode, 2) << run.err;
    EXPECT_EQ(run.out, "") << "something was written to stdout";
    EXPECT_FALSE(run.err.empty());
    if (run.err.empty())
        return {};
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << "stderr:\n" << run.err;
    EXPECT_EQ(run.err.back(), '\n');
    const std::string line = run.err.substr(0, run.err.find('\n'));
    EXPECT_FALSE(line.empty());
    return line;
}

bool startsWith(const std::string& s, const std::string& prefix) {
    return s.rfind(prefix, 0) == 0;
}

// --- bad files --------------------------------------------------------------------------------

TEST(CliBadInput, MissingFileNamesTheFile) {
    const std::string path = kBenchData + "/does-not-exist.csv";
    const std::string line = expectBadInput(runCli({"bench", path}));
    EXPECT_TRUE(startsWith(line, path + ": ")) << line;
    EXPECT_NE(line.find("cannot open"), std::string::npos) << line;
}

TEST(CliBadInput, EmptyFile) {
    const std::string path = kBenchData + "/empty.csv";
    EXPECT_EQ(expectBadInput(runCli({"bench", path})), path + ": the file is empty");
}

TEST(CliBadInput, DirectoryInsteadOfAFile) {
    const std::string line = expectBadInput(runCli({"bench", kBenchData}));
    EXPECT_TRUE(startsWith(line, kBenchData + ": ")) << line;
}

TEST(CliBadInput, WrongColumnsNamesFileAndLine) {
    const std::string path = kBenchData + "/missing-column.csv";
    const std::string line = expectBadInput(runCli({"bench", path}));
    EXPECT_EQ(line, path + ":4: missing column 'w180'");
}

TEST(CliBadInput, TextInANumberNamesFileAndLine) {
    const std::string path = kBenchData + "/text-in-number.csv";
    const std::string line = expectBadInput(runCli({"bench", path, "--estimator", "paper"}));
    EXPECT_TRUE(startsWith(line, path + ":5: ")) << line;
    EXPECT_NE(line.find("w90"), std::string::npos) << line;
    EXPECT_NE(line.find("abc"), std::string::npos) << line;
}

TEST(CliBadInput, WrongNumberOfValuesNamesFileAndLine) {
    const std::string path = kBenchData + "/wrong-count.csv";
    const std::string line = expectBadInput(runCli({"bench", path}));
    EXPECT_TRUE(startsWith(line, path + ":6: ")) << line;
}

TEST(CliBadInput, HeaderOnly) {
    const std::string path = kBenchData + "/header-only.csv";
    const std::string line = expectBadInput(runCli({"bench", path}));
    EXPECT_TRUE(startsWith(line, path + ": ")) << line;
}

TEST(CliBadInput, InfiniteRate) {
    const std::string path = kBenchData + "/infinite-rate.csv";
    const std::string line = expectBadInput(runCli({"bench", path}));
    EXPECT_TRUE(startsWith(line, path + ":3: ")) << line;
}

TEST(CliBadInput, InfiniteReference) {
    // Else the row prints with empty reference and error fields: a silent partial result.
    const std::string path = kBenchData + "/infinite-reference.csv";
    const std::string line = expectBadInput(runCli({"bench", path}));
    EXPECT_TRUE(startsWith(line, path + ":4: ")) << line;
}

TEST(CliBadInput, NanReference) {
    const std::string path = kBenchData + "/nan-reference.csv";
    const std::string line = expectBadInput(runCli({"bench", path}));
    EXPECT_TRUE(startsWith(line, path + ":3: ")) << line;
}

// --- bad arguments ----------------------------------------------------------------------------

TEST(CliUsage, UnknownOption) {
    expectBadInput(runCli({"bench", kPaperTable, "--frobnicate"}));
}

TEST(CliUsage, UnknownTopLevelOption) {
    expectBadInput(runCli({"--frobnicate"}));
}

TEST(CliUsage, UnknownEstimator) {
    const std::string line =
        expectBadInput(runCli({"bench", kPaperTable, "--estimator", "kalman"}));
    EXPECT_NE(line.find("kalman"), std::string::npos) << line;
}

TEST(CliUsage, EstimatorWithoutValue) {
    expectBadInput(runCli({"bench", kPaperTable, "--estimator"}));
}

TEST(CliUsage, NoSubcommand) {
    expectBadInput(runCli({}));
}

TEST(CliUsage, UnknownSubcommand) {
    expectBadInput(runCli({"frobnicate", kPaperTable}));
}

TEST(CliUsage, MissingTableArgument) {
    expectBadInput(runCli({"bench"}));
}

TEST(CliUsage, MissingTableArgumentWithEstimator) {
    expectBadInput(runCli({"bench", "--estimator", "paper"}));
}

TEST(CliUsage, TwoTables) {
    expectBadInput(runCli({"bench", kPaperTable, kPaperTable}));
}

}  // namespace
}  // namespace apsida::cli::test
