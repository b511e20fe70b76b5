// apsida-cli process on broken raw logs: tests/data/rawlog/bad/ (EXPECTED.csv says, per file, the
// line the message must name and a fragment of it). shared/spec/cli.md: exit 2, one line on
// standard error, "FILE:LINE: what" ("FILE: what" where no line applies), nothing on standard
// output and no output file written.

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

#include "CliRunner.h"

namespace apsida::cli::test {
namespace {

namespace fs = std::filesystem;

const std::string kBad = std::string(APSIDA_TEST_DATA_DIR) + "/rawlog/bad";

/// Runs process into a fresh folder; checks exit 2, one stderr line and no output; returns it.
std::string refused(const std::string& log) {
    const fs::path out = fs::temp_directory_path() / "apsida-bad-rawlog-out";
    fs::remove_all(out);
    const CliRun run = runCli({"process", log, "--out", out.string()});
    EXPECT_TRUE(run.exited) << "did not exit normally (code " << run.exitCode << ")";
    EXPECT_EQ(run.exitCode, 2) << run.err;
    EXPECT_EQ(run.out, "");
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
    EXPECT_FALSE(fs::exists(out / "stations.csv"));
    EXPECT_FALSE(fs::exists(out / "trajectory.csv"));
    return run.err.substr(0, run.err.find('\n'));
}

TEST(ProcessBadInput, EveryBrokenLogIsRefusedWithFileAndLine) {
    const auto rows = readCsvRows(readText(kBad + "/EXPECTED.csv"));
    ASSERT_GE(rows.size(), 20U);
    for (const auto& row : rows) {
        const std::string path = kBad + "/" + row.at("file");
        SCOPED_TRACE(row.at("file"));
        const std::string line = refused(path);
        const std::string prefix =
            row.at("line") == "0" ? path + ": " : path + ":" + row.at("line") + ": ";
        EXPECT_EQ(line.rfind(prefix, 0), 0U) << line;
        EXPECT_NE(line.find(row.at("message_contains")), std::string::npos) << line;
    }
}

TEST(ProcessBadInput, DirectoryAndMissingFile) {
    const fs::path dir = fs::temp_directory_path() / "apsida-a-directory.las";
    fs::create_directories(dir);
    EXPECT_EQ(refused(dir.string()).rfind(dir.string() + ": ", 0), 0U);
    const std::string missing = (fs::temp_directory_path() / "apsida-no-such-log.las").string();
    EXPECT_EQ(refused(missing).rfind(missing + ": ", 0), 0U);
}

TEST(ProcessBadInput, LatitudeOptionStandsInForAMissingLati) {
    const fs::path out = fs::temp_directory_path() / "apsida-latitude-option";
    fs::remove_all(out);
    const CliRun run =
        runCli({"process", kBad + "/no-latitude.las", "--latitude", "61.5", "--out", out.string()});
    EXPECT_EQ(run.exitCode, 0) << run.err;
    EXPECT_NE(run.out.find("(--latitude)"), std::string::npos) << run.out;
    EXPECT_TRUE(fs::exists(out / "stations.csv"));
}

TEST(ProcessBadInput, UsageErrors) {
    const std::string good = std::string(APSIDA_TEST_DATA_DIR) + "/rawlog/good-small.las";
    for (const std::vector<std::string>& args : {std::vector<std::string>{"process"},
                                                 {"process", good, "--estimator", "magic"},
                                                 {"process", good, "--formula", "cos"},
                                                 {"process", good, "--latitude", "91"},
                                                 {"process", good, "--step", "-1"},
                                                 {"process", good, "--tie-on", "1,2,3"},
                                                 {"process", good, "--tie-on", "a,b,c,d"},
                                                 {"process", good, "--no-such-option"}}) {
        const CliRun run = runCli(args);
        EXPECT_EQ(run.exitCode, 2) << args.back() << ": " << run.err;
        EXPECT_EQ(run.out, "");
    }
}

}  // namespace
}  // namespace apsida::cli::test
