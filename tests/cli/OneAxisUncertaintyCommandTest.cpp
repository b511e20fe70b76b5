// apsida-cli uncertainty --model apsida-1ax: the one-axis tool's own model from a trajectory CSV
// that carries each point's σ (sigma_azimuth_deg, source); refused (exit 2) without the σ column.

#include <gtest/gtest.h>

#include <cmath>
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

TEST(OneAxisUncertaintyCommand, RefusedWithoutTheToolsSigma) {
    const std::string path =
        writeCsv("apsida-1ax-nosigma.csv", "md_m,inclination_deg,azimuth_deg\n0,10,0\n100,10,0\n");
    const CliRun run = runCli({"uncertainty", path, "--model", "apsida-1ax", "--latitude", "60"});
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_NE(run.err.find("sigma_azimuth_deg"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace apsida::cli::test
