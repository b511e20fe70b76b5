// apsida-cli uncertainty --model apsida-1ax: the one-axis tool's own model from a trajectory CSV
// that carries each point's σ (sigma_azimuth_deg, sigma_inclination_deg, source) — process's own
// read back agrees with what process computed; refused (exit 2) without the σ column.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "CliRunner.h"

namespace apsida::cli::test {
namespace {

std::string writeCsv(const std::string& name, const std::string& text) {
    const std::string path = ::testing::TempDir() + name;
    std::ofstream(path) << text;
    return path;
}

TEST(OneAxisUncertaintyCommand, FromTheTrajectoryCsvSigma) {
    // Horizontal due north; a continuous span of 0.1° between two stations of 0.1°: one common
    // error over the 300 m, so the east variance at the end is (300 m · 0.1°)².
    const std::string path =
        writeCsv("apsida-1ax.csv",
                 "md_m,inclination_deg,azimuth_deg,source,sigma_azimuth_deg\n"
                 "0,90,0,station,0.1\n100,90,0,continuous,0.1\n200,90,0,continuous,0.1\n"
                 "300,90,0,station,0.1\n");
    const CliRun run = runCli({"uncertainty", path, "--model", "apsida-1ax", "--latitude", "60"});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const auto rows = readCsvRows(run.out);
    ASSERT_EQ(rows.size(), 4u);
    const double expected = std::pow(300.0 * 0.1 * 3.14159265358979 / 180.0, 2);
    EXPECT_NEAR(std::stod(rows.back().at("ee_m2")), expected, 1e-4 * expected);
    EXPECT_NEAR(std::stod(rows.front().at("ee_m2")), 0.0, 1e-12);
}

// process's own trajectory.csv read back by `uncertainty --model apsida-1ax`: with its
// sigma_inclination_deg and the tool's part of each σ (sigma_*_tool_deg) the file path gives
// nearly the vertical variance process computed (sigma_tvd_m) and nearly its plan trace. Not
// exactly: the file holds the tool's part of a point's σ as one error common to the run, where
// process keeps its twelve tool terms apart (each with its own sensitivity along the well); on
// this well that is 2 % of σ_TVD, within the 3 % allowed.
TEST(OneAxisUncertaintyCommand, ProcessTrajectoryReadBackAgrees) {
    const std::string dir = ::testing::TempDir() + "apsida-1ax-readback";
    std::filesystem::remove_all(dir);
    const CliRun processed =
        runCli({"process", std::string(APSIDA_RESOURCES_DIR) + "/samples/sample-stations.las",
                "--out", dir});
    ASSERT_EQ(processed.exitCode, 0) << processed.err;
    const std::string trajectory = dir + "/trajectory.csv";
    const auto own = readCsvRows(readText(trajectory));
    const CliRun run =
        runCli({"uncertainty", trajectory, "--model", "apsida-1ax", "--latitude", "55"});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_EQ(run.err.find("inclination errors 0"), std::string::npos) << run.err;
    const auto rows = readCsvRows(run.out);
    ASSERT_EQ(rows.size(), own.size());
    const double sigmaTvd = std::stod(own.back().at("sigma_tvd_m"));
    ASSERT_GT(sigmaTvd, 0.01);
    EXPECT_NEAR(std::sqrt(std::stod(rows.back().at("vv_m2"))), sigmaTvd, 0.03 * sigmaTvd + 1e-4);
    const double major = std::stod(own.back().at("ellipse95_major_m"));
    const double minor = std::stod(own.back().at("ellipse95_minor_m"));
    const double k2 = 2.4477468306808166 * 2.4477468306808166;
    const double trace = (major * major + minor * minor) / k2;
    const double fileTrace =
        std::stod(rows.back().at("nn_m2")) + std::stod(rows.back().at("ee_m2"));
    EXPECT_NEAR(fileTrace, trace, 0.02 * trace);
}

TEST(OneAxisUncertaintyCommand, RefusedWithoutTheToolsSigma) {
    const std::string path =
        writeCsv("apsida-1ax-nosigma.csv", "md_m,inclination_deg,azimuth_deg\n0,10,0\n100,10,0\n");
    const CliRun run = runCli({"uncertainty", path, "--model", "apsida-1ax", "--latitude", "60"});
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_NE(run.err.find("sigma_azimuth_deg"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace apsida::cli::test
