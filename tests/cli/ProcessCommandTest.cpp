// apsida-cli process and simulate as a user runs them (shared/spec/cli.md): the bundled sample
// (resources/samples/sample-stations.las, made by `simulate stations --rate 5 --seed 2026`) is
// solved within the σ it states; the stations.csv columns are the contract's, in order; the
// result does not depend on the order of options; simulate is deterministic for a seed and its
// log goes straight back through process.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "CliRunner.h"

namespace apsida::cli::test {
namespace {

namespace fs = std::filesystem;

const std::string kSample = std::string(APSIDA_RESOURCES_DIR) + "/samples/sample-stations";

fs::path freshDir(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

/// The summary's "%.2f" of a length [m].
std::string formatMajor(double metres) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", metres);
    return buf;
}

double angleDiffDeg(double a, double b) {
    return std::remainder(a - b, 360.0);
}

TEST(ProcessCommand, StationsCsvHasTheContractColumnsInOrder) {
    const fs::path out = freshDir("apsida-process-columns");
    const CliRun run = runCli({"process", kSample + ".las", "--out", out.string()});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const std::vector<std::string> header =
        splitFields(splitLines(readText((out / "stations.csv").string())).front());
    const std::vector<std::string> contract = {"station",
                                               "status",
                                               "reason",
                                               "md_m",
                                               "t_start_s",
                                               "t_end_s",
                                               "positions",
                                               "inclination_deg",
                                               "azimuth_deg",
                                               "sigma_azimuth_deg",
                                               "formula",
                                               "azimuth_ml_deg",
                                               "housing_toolface_deg",
                                               "sigma_toolface_deg",
                                               "housing_heading_deg",
                                               "sigma_heading_deg",
                                               "omega1_degph",
                                               "omega2_degph",
                                               "bias_degph",
                                               "earth_rate_check_degph"};
    ASSERT_GE(header.size(), contract.size());
    for (std::size_t i = 0; i < contract.size(); ++i)
        EXPECT_EQ(header[i], contract[i]) << "column " << i + 1;
    const std::string trajectory = readText((out / "trajectory.csv").string());
    EXPECT_EQ(
        splitLines(trajectory)
            .front()
            .rfind("md_m,inclination_deg,azimuth_deg,tvd_m,north_m,east_m,dls_deg_per_10m,source",
                   0),
        0U)
        << splitLines(trajectory).front();
}

TEST(ProcessCommand, BundledSampleWithinItsStatedSigma) {
    const fs::path out = freshDir("apsida-process-sample");
    const CliRun run = runCli({"process", kSample + ".las", "--out", out.string()});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_NE(run.out.find("stations: 14 found, 14 solved, 0 rejected"), std::string::npos)
        << run.out;
    const auto rows = readCsvRows(readText((out / "stations.csv").string()));
    const auto truth = readCsvRows(readText(kSample + ".truth.csv"));
    ASSERT_EQ(rows.size(), truth.size());
    double chi2 = 0.0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        SCOPED_TRACE("station " + std::to_string(i + 1));
        EXPECT_EQ(rows[i].at("status"), "ok");
        EXPECT_EQ(
            rows[i].at("#fields"),
            std::to_string(
                splitFields(splitLines(readText((out / "stations.csv").string()))[0]).size()));
        EXPECT_NEAR(std::stod(rows[i].at("inclination_deg")),
                    std::stod(truth[i].at("inclination_deg")), 0.05);
        const double e = angleDiffDeg(std::stod(rows[i].at("azimuth_deg")),
                                      std::stod(truth[i].at("azimuth_deg")));
        const double sigma = std::stod(rows[i].at("sigma_azimuth_deg"));
        EXPECT_LE(std::abs(e), 3.0 * sigma);
        chi2 += (e / sigma) * (e / sigma);
        EXPECT_LE(std::abs(angleDiffDeg(std::stod(rows[i].at("housing_toolface_deg")),
                                        std::stod(truth[i].at("housing_toolface_deg")))),
                  3.0 * std::stod(rows[i].at("sigma_toolface_deg")));
    }
    // 14 stations: the normalised rms lies within 0.5…1.5 with a probability above 99 %.
    const double rms = std::sqrt(chi2 / static_cast<double>(rows.size()));
    EXPECT_GT(rms, 0.5);
    EXPECT_LT(rms, 1.5);
}

// The tool's own position uncertainty (apsida-1ax) in trajectory.csv and the summary: the 95 %
// horizontal ellipse grows down the hole and the summary states the deepest point's.
TEST(ProcessCommand, TrajectoryCarriesTheOneAxisEllipses) {
    const fs::path out = freshDir("apsida-process-ellipses");
    const CliRun run = runCli({"process", kSample + ".las", "--out", out.string()});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const auto rows = readCsvRows(readText((out / "trajectory.csv").string()));
    ASSERT_EQ(rows.size(), 14U);
    EXPECT_DOUBLE_EQ(std::stod(rows.front().at("ellipse95_major_m")), 0.0);
    double previous = 0.0;
    for (const auto& row : rows) {
        const double major = std::stod(row.at("ellipse95_major_m"));
        EXPECT_GE(major + 1e-4, previous) << row.at("md_m");
        EXPECT_LE(std::stod(row.at("ellipse95_minor_m")), major + 1e-12);
        EXPECT_GE(std::stod(row.at("sigma_tvd_m")), 0.0);
        previous = major;
    }
    EXPECT_GT(previous, 1.0);
    const std::string last = formatMajor(previous);
    EXPECT_NE(
        run.out.find("uncertainty apsida-1ax at MD 2600.0 m: 95 % horizontal ellipse " + last),
        std::string::npos)
        << run.out;
}

// result.json records the budget the processing used: the --tool file's magnitudes (every one
// unlike the data sheet's), not the run settings' budget before the tool model was applied; it
// names the tool model, and says what the stated accuracy leaves out.
TEST(ProcessCommand, ResultJsonRecordsTheToolModelsBudget) {
    const fs::path out = freshDir("apsida-process-tool-budget");
    const fs::path tool = out / "tool-x.json";
    std::ofstream(tool) << R"({"format": "apsida-tool-model", "version": 1, "name": "tool-x",
  "gyro": {"instability_deg_per_h": 0.07, "instability_tau_s": 450,
           "g_sensitivity_deg_per_h_per_g": 0.009, "scale_factor_ppm": 350,
           "misalignment_y_deg": 0.12},
  "accelerometers": {"bias_g": 0.0004, "scale_factor_ppm": 650},
  "frame": {"quantum_deg": 0.1},
  "latitude_sigma_deg": 0.002})";
    const CliRun run = runCli(
        {"process", kSample + ".las", "--tool", tool.string(), "--out", (out / "run").string()});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const nlohmann::json doc =
        nlohmann::json::parse(readText((out / "run" / "result.json").string()));
    const nlohmann::json& b = doc["settings"]["errorBudget"];
    EXPECT_NEAR(b["instability_deg_per_h"].get<double>(), 0.07, 1e-9);
    EXPECT_NEAR(b["instabilityTime_s"].get<double>(), 450.0, 1e-9);
    EXPECT_NEAR(b["gSensitivity_deg_per_h_per_g"].get<double>(), 0.009, 1e-9);
    EXPECT_NEAR(b["gyroScaleSigma"].get<double>(), 350e-6, 1e-12);
    EXPECT_NEAR(b["misalignmentY_deg"].get<double>(), 0.12, 1e-9);
    EXPECT_NEAR(b["accelBiasSigma_g"].get<double>(), 0.0004, 1e-12);
    EXPECT_NEAR(b["accelScaleSigma"].get<double>(), 650e-6, 1e-12);
    EXPECT_NEAR(b["latitudeSigma_deg"].get<double>(), 0.002, 1e-12);
    EXPECT_NEAR(b["frameAngleSigma_deg"].get<double>(), 0.1 / std::sqrt(12.0), 1e-9);
    EXPECT_EQ(doc["settings"]["toolModel"]["name"], "tool-x");
    EXPECT_EQ(doc["uncertainty"]["model"], "apsida-1ax");
    EXPECT_EQ(doc["uncertainty"]["excludes"],
              nlohmann::json::array({"interpolation-between-survey-points"}));

    // Without --tool: the data sheet, named apart from the error model.
    const CliRun plain = runCli({"process", kSample + ".las", "--out", (out / "plain").string()});
    ASSERT_EQ(plain.exitCode, 0) << plain.err;
    const nlohmann::json d =
        nlohmann::json::parse(readText((out / "plain" / "result.json").string()));
    EXPECT_EQ(d["settings"]["toolModel"]["name"], "datasheet-1ax");
    EXPECT_NEAR(d["settings"]["errorBudget"]["instability_deg_per_h"].get<double>(), 0.05, 1e-9);
    EXPECT_NEAR(d["settings"]["errorBudget"]["misalignmentY_deg"].get<double>(), 0.05, 1e-9);
}

TEST(ProcessCommand, ResultDoesNotDependOnTheOrderOfOptions) {
    const fs::path a = freshDir("apsida-process-order-a");
    const fs::path b = freshDir("apsida-process-order-b");
    const CliRun ra = runCli({"process", kSample + ".las", "--formula", "rule", "--estimator",
                              "corrected", "--out", a.string()});
    const CliRun rb = runCli({"process", "--out", b.string(), "--estimator", "corrected",
                              kSample + ".las", "--formula", "rule"});
    ASSERT_EQ(ra.exitCode, 0) << ra.err;
    ASSERT_EQ(rb.exitCode, 0) << rb.err;
    EXPECT_EQ(readText((a / "stations.csv").string()), readText((b / "stations.csv").string()));
    EXPECT_EQ(readText((a / "trajectory.csv").string()), readText((b / "trajectory.csv").string()));
    EXPECT_NE(readText((a / "stations.csv").string()).find("rule: |tan A|"), std::string::npos);
}

TEST(ProcessCommand, DefaultFolderIsBesideTheLog) {
    const fs::path dir = freshDir("apsida-process-default");
    fs::copy_file(kSample + ".las", dir / "run 1.las");
    const CliRun run = runCli({"process", (dir / "run 1.las").string()});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_TRUE(fs::exists(dir / "run 1-apsida" / "stations.csv"));
    EXPECT_TRUE(fs::exists(dir / "run 1-apsida" / "trajectory.csv"));
    // The raw log is never modified.
    EXPECT_EQ(readText((dir / "run 1.las").string()), readText(kSample + ".las"));
}

TEST(ProcessCommand, GridCoordinatesAndGridAzimuth) {
    // The sample's wellhead (60 N, 72.4 E by the simulator) on Gauss-Krüger zone 13 of SK-42:
    // easting Y starts with the zone number, grid azimuth = true azimuth − γ everywhere.
    const fs::path out = freshDir("apsida-process-grid");
    const CliRun run =
        runCli({"process", kSample + ".las", "--out", out.string(), "--grid", "gk-sk42"});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_NE(run.out.find("Pulkovo 1942 / Gauss-Kruger zone"), std::string::npos) << run.out;
    const auto rows = readCsvRows(readText((out / "trajectory.csv").string()));
    ASSERT_FALSE(rows.empty());
    const double gamma =
        std::stod(rows[0].at("azimuth_deg")) - std::stod(rows[0].at("grid_azimuth_deg"));
    for (const auto& r : rows) {
        EXPECT_NEAR(std::remainder(std::stod(r.at("azimuth_deg")) -
                                       std::stod(r.at("grid_azimuth_deg")) - gamma,
                                   360.0),
                    0.0, 1e-3);
        EXPECT_GT(std::stod(r.at("grid_easting_m")), 1e7);  // zone prefix
    }
    const CliRun none =
        runCli({"process", kSample + ".las", "--out", out.string(), "--grid", "none"});
    ASSERT_EQ(none.exitCode, 0) << none.err;
    EXPECT_EQ(readText((out / "trajectory.csv").string()).find("grid_"), std::string::npos);
    const CliRun bad =
        runCli({"process", kSample + ".las", "--out", out.string(), "--grid", "mercator"});
    EXPECT_EQ(bad.exitCode, 2);
}

TEST(ProcessCommand, ExportsLandWithTheTables) {
    // The formats themselves are checked in tests/io (read back, schema order, xmllint); here:
    // the CLI writes each into the output folder, and the Russian-spreadsheet CSV uses ';'.
    const fs::path out = freshDir("apsida-process-exports");
    const CliRun run = runCli({"process", kSample + ".las", "--out", out.string(), "--export",
                               "csv,las,witsml,json", "--csv-locale", "comma"});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    for (const char* name : {"survey.csv", "survey.las", "trajectory.xml", "result.json"})
        EXPECT_TRUE(fs::exists(out / name)) << name;
    const std::string csv = readText((out / "survey.csv").string());
    EXPECT_NE(csv.find(';'), std::string::npos);
    EXPECT_NE(readText((out / "trajectory.xml").string()).find("trajectoryStation"),
              std::string::npos);
    EXPECT_EQ(readText((out / "survey.las").string()).rfind("~V", 0), 0U);
    const CliRun bad =
        runCli({"process", kSample + ".las", "--out", out.string(), "--export", "pdf"});
    EXPECT_EQ(bad.exitCode, 2);
}

TEST(SimulateCommand, DeterministicForASeedAndProcessable) {
    const fs::path dir = freshDir("apsida-simulate");
    const std::string a = (dir / "a.las").string(), b = (dir / "b.las").string(),
                      c = (dir / "c.las").string();
    ASSERT_EQ(runCli({"simulate", "whipstock", "--seed", "7", "--rate", "10", "--out", a}).exitCode,
              0);
    ASSERT_EQ(runCli({"simulate", "whipstock", "--rate", "10", "--out", b, "--seed", "7"}).exitCode,
              0);
    ASSERT_EQ(runCli({"simulate", "whipstock", "--seed", "8", "--rate", "10", "--out", c}).exitCode,
              0);
    EXPECT_EQ(readText(a), readText(b));
    EXPECT_NE(readText(a), readText(c));
    const auto truth = readCsvRows(readText((dir / "a.truth.csv").string()));
    ASSERT_EQ(truth.size(), 4U);
    EXPECT_EQ(splitLines(readText((dir / "a.truth.csv").string())).front(),
              "md_m,inclination_deg,azimuth_deg,housing_toolface_deg,housing_heading_deg,"
              "t_start_s,t_end_s");

    const CliRun run = runCli({"process", a, "--out", (dir / "out").string()});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const auto rows = readCsvRows(readText((dir / "out" / "stations.csv").string()));
    ASSERT_EQ(rows.size(), 4U);
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const double e = angleDiffDeg(std::stod(rows[i].at("housing_heading_deg")),
                                      std::stod(truth[i].at("housing_heading_deg")));
        EXPECT_LE(std::abs(e), 3.0 * std::stod(rows[i].at("sigma_heading_deg")));
    }
}

TEST(SimulateCommand, ContinuousScenarioWritesThePathTruth) {
    const fs::path dir = freshDir("apsida-simulate-continuous");
    const std::string log = (dir / "b.las").string();
    ASSERT_EQ(runCli({"simulate", "bystrinskoye", "--rate", "20", "--out", log}).exitCode, 0);
    const std::string truth = readText((dir / "b.truth.csv").string());
    EXPECT_EQ(splitLines(truth).front(), "md_m,inclination_deg,azimuth_deg,tvd_m,north_m,east_m");
    EXPECT_EQ(readCsvRows(truth).size(), 68U);  // 10 m to 680 m every 10 m
}

TEST(SimulateCommand, UnknownScenarioIsAUsageError) {
    const CliRun run = runCli({"simulate", "no-such-well"});
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_NE(run.err.find("no-such-well"), std::string::npos) << run.err;
}

// `simulate --help` names every scenario the simulator knows (it once left out `inout`, the
// in-run / out-run sample's).
TEST(SimulateCommand, TheHelpNamesEveryScenario) {
    const CliRun run = runCli({"simulate", "--help"});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    for (const char* name : {"stations", "whipstock", "bystrinskoye", "inout"})
        EXPECT_NE(run.out.find(name), std::string::npos) << name << " not in\n" << run.out;
    EXPECT_NE(run.out.find("bystrinskoye or inout"), std::string::npos) << run.out;
}

}  // namespace
}  // namespace apsida::cli::test
