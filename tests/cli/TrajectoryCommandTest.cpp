// apsida-cli trajectory (shared/spec/cli.md): minimum curvature on a survey table. Reference: the
// ISCWSA well #3 check point (shared/reference/iscwsa/README.md: MD 4030 m, N 721.338,
// E −791.284, TVD 2417.428) and the contract's columns; bad tables exit 2 with FILE:LINE.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "CliRunner.h"

namespace apsida::cli::test {
namespace {

const std::string kWell3 =
    std::string(APSIDA_SHARED_DIR) + "/reference/iscwsa/iscwsa3_wellpath_mc.csv";

TEST(TrajectoryCommand, IscwsaWell3CheckPoint) {
    const CliRun run = runCli({"trajectory", kWell3});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const auto rows = readCsvRows(run.out);
    ASSERT_FALSE(rows.empty());
    EXPECT_EQ(splitLines(run.out).front(),
              "md_m,inclination_deg,azimuth_deg,tvd_m,north_m,east_m,dls_deg_per_10m");
    const auto& last = rows.back();
    EXPECT_EQ(last.at("md_m"), "4030.0000");
    EXPECT_NEAR(std::stod(last.at("north_m")), 721.338, 0.001);
    EXPECT_NEAR(std::stod(last.at("east_m")), -791.284, 0.001);
    EXPECT_NEAR(std::stod(last.at("tvd_m")), 2417.428, 0.001);
    EXPECT_EQ(rows.front().at("tvd_m"), "0.0000");
}

TEST(TrajectoryCommand, TieOnMovesTheFirstRowAndWritesAFile) {
    const auto out = std::filesystem::temp_directory_path() / "apsida-trajectory-tie.csv";
    std::filesystem::remove(out);
    const CliRun run =
        runCli({"trajectory", kWell3, "--tie-on", "0,100,10,-20", "--out", out.string()});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_EQ(run.out, "");
    const auto rows = readCsvRows(readText(out.string()));
    ASSERT_FALSE(rows.empty());
    EXPECT_EQ(rows.front().at("tvd_m"), "100.0000");
    EXPECT_EQ(rows.front().at("north_m"), "10.0000");
    EXPECT_NEAR(std::stod(rows.back().at("north_m")), 731.338, 0.001);
    EXPECT_NEAR(std::stod(rows.back().at("east_m")), -811.284, 0.001);
}

TEST(TrajectoryCommand, BadSurveysExitTwoWithTheLine) {
    const std::string data = std::string(APSIDA_TEST_DATA_DIR) + "/survey/";
    for (const auto& [file, line] : {std::pair<std::string, std::string>{"md-decreasing.csv", "5"},
                                     {"text-in-azimuth.csv", "3"}}) {
        const CliRun run = runCli({"trajectory", data + file});
        EXPECT_EQ(run.exitCode, 2) << file;
        EXPECT_EQ(run.err.rfind(data + file + ":" + line + ": ", 0), 0U) << run.err;
        EXPECT_EQ(run.out, "");
    }
}

}  // namespace
}  // namespace apsida::cli::test
