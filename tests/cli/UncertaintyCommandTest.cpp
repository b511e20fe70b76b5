// apsida-cli uncertainty (shared/spec/cli.md): the columns and one row per survey row; ISCWSA well
// #1 under SPE 90408 model 3 at 5100 m against Appendix E (NN 45445, EE 3408 m², ±1 %); exit 2 for
// bad input, exit 1 where a term cannot be evaluated (model 1's 1/cos I at 90°).

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "CliRunner.h"

namespace apsida::cli::test {
namespace {

const std::string kWell1 =
    std::string(APSIDA_SHARED_DIR) + "/reference/iscwsa/iscwsa1_wellpath.csv";
const std::string kWell3 =
    std::string(APSIDA_SHARED_DIR) + "/reference/iscwsa/iscwsa3_wellpath_mc.csv";

TEST(UncertaintyCommand, Well1Model3AtAppendixECheckpoint) {
    const CliRun run = runCli({"uncertainty", kWell1, "--model", "spe90408-3", "--latitude", "60"});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_EQ(splitLines(run.out).front(), "md_m,nn_m2,ne_m2,nv_m2,ee_m2,ev_m2,vv_m2");
    const auto rows = readCsvRows(run.out);
    EXPECT_EQ(rows.size(), 268u);
    bool found = false;
    for (const auto& r : rows) {
        if (r.at("md_m") != "5100.0000")
            continue;
        found = true;
        EXPECT_NEAR(std::stod(r.at("nn_m2")), 45445.0, 454.0);
        EXPECT_NEAR(std::stod(r.at("ee_m2")), 3408.0, 34.0);
    }
    EXPECT_TRUE(found);
}

TEST(UncertaintyCommand, OwsgContinuousGyroOnWell3ToAFile) {
    const std::string out = ::testing::TempDir() + "apsida-uncertainty.csv";
    const CliRun run =
        runCli({"uncertainty", kWell3, "--model", "GYRO-NS-CT", "--latitude", "-40", "--out", out});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_NE(run.err.find("assumed"), std::string::npos);  // the parameters the JSON lacks
    const auto rows = readCsvRows(readText(out));
    ASSERT_EQ(rows.size(), 142u);
    EXPECT_GT(std::stod(rows.back().at("nn_m2")), 0.0);
    EXPECT_GT(std::stod(rows.back().at("vv_m2")), 0.0);
}

TEST(UncertaintyCommand, ExitCodes) {
    EXPECT_EQ(runCli({"uncertainty", kWell1, "--model", "nope", "--latitude", "60"}).exitCode, 2);
    EXPECT_EQ(runCli({"uncertainty", kWell1, "--model", "spe90408-3"}).exitCode, 2);
    EXPECT_EQ(
        runCli({"uncertainty", "/nonexistent.csv", "--model", "spe90408-3", "--latitude", "60"})
            .exitCode,
        2);
    const CliRun singular =
        runCli({"uncertainty", kWell1, "--model", "spe90408-1", "--latitude", "60"});
    EXPECT_EQ(singular.exitCode, 1);
    EXPECT_NE(singular.err.find("cannot be evaluated"), std::string::npos) << singular.err;
    const CliRun range = runCli({"uncertainty", kWell1, "--model", "GYRO-NS", "--latitude", "60"});
    EXPECT_EQ(range.exitCode, 1);
    EXPECT_NE(range.err.find("range"), std::string::npos) << range.err;
}

}  // namespace
}  // namespace apsida::cli::test
