// apsida-cli allan (shared/spec/cli.md): the Allan deviation of a static record. A log of white
// gyro noise with a known angle random walk (0.005 °/√h, 10 Hz) is written here; the command's
// columns, the trailing coefficient lines, the mg unit of the accelerometers and the exit 2 with
// FILE:LINE on gaps, missing samples and bad options are checked.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <string>

#include "CliRunner.h"

namespace apsida::cli::test {
namespace {

namespace fs = std::filesystem;

constexpr double kArw = 0.005;    // °/√h
constexpr double kPeriod = 0.1;   // s
constexpr int kHeaderLines = 19;  // lines before the first data row

struct LogShape {
    int rows = 20000;
    int gapAtRow = -1;     ///< TIME jumps by 5 s before this row
    int missingEvery = 0;  ///< GYRO NULL every this many rows (0: none)
};

std::string writeStaticLog(const std::string& name, const LogShape& shape) {
    const fs::path path = fs::temp_directory_path() / name;
    std::ofstream f(path);
    f << "~VERSION INFORMATION\n"
         " VERS.                 2.0 : CWLS LOG ASCII STANDARD - VERSION 2.0\n"
         " WRAP.                  NO : ONE LINE PER TIME STEP\n"
         "~WELL INFORMATION\n"
         " NULL.             -999.25 : NULL VALUE\n"
         " WELL.         allan-static : WELL\n"
         " LATI.DEG        55.750000 : WELLHEAD LATITUDE\n"
         " LONG.DEG        37.620000 : WELLHEAD LONGITUDE\n"
         "~PARAMETER INFORMATION\n"
         " TOOL.           GI-1AX-42 : TOOL MODEL\n"
         "~CURVE INFORMATION\n"
         " TIME.S                    : ELAPSED TIME\n"
         " DEPT.M                    : CABLE DEPTH\n"
         " GYRO.DEG/H                : ANGULAR RATE ALONG GYRO INPUT AXIS\n"
         " ACCX.G                    : ACCELEROMETER X\n"
         " ACCY.G                    : ACCELEROMETER Y\n"
         " ACCZ.G                    : ACCELEROMETER Z\n"
         " FRAM.DEG                  : FRAME ANGLE TO HOUSING\n"
         "~A  TIME     DEPT      GYRO       ACCX       ACCY       ACCZ    FRAM\n";
    std::mt19937_64 rng(42);
    std::normal_distribution<double> normal(0.0, 1.0);
    const double sigma = kArw * 60.0 / std::sqrt(kPeriod);  // per sample [°/h]
    double t = 0.0;
    char line[200];
    for (int i = 0; i < shape.rows; ++i) {
        if (i == shape.gapAtRow)
            t += 5.0;
        const double gyro = 7.5 + sigma * normal(rng);
        const bool missing = shape.missingEvery > 0 && i % shape.missingEvery == 0;
        std::snprintf(line, sizeof line, "%.3f 50.000 %.6f 0.0010000 -0.0020000 %.7f 90.00\n", t,
                      missing ? -999.25 : gyro, 1.0 + 1e-3 * normal(rng));
        f << line;
        t += kPeriod;
    }
    return path.string();
}

std::map<std::string, std::string> trailer(const std::string& out) {
    std::map<std::string, std::string> m;
    for (const std::string& l : splitLines(out)) {
        const auto comma = l.find(',');
        if (comma != std::string::npos && !std::isdigit(static_cast<unsigned char>(l[0])))
            m[l.substr(0, comma)] = l.substr(comma + 1);
    }
    return m;
}

TEST(AllanCommand, WhiteGyroNoiseGivesItsAngleRandomWalk) {
    const std::string log = writeStaticLog("apsida-allan-white.las", {});
    const CliRun run = runCli({"allan", log});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const auto lines = splitLines(run.out);
    ASSERT_GT(lines.size(), 30U);
    EXPECT_EQ(lines.front(), "tau_s,adev_degph");
    EXPECT_EQ(lines[1].substr(0, 7), "0.1000,");
    // ADEV at τ0 is the per-sample σ.
    EXPECT_NEAR(std::stod(lines[1].substr(7)), kArw * 60.0 / std::sqrt(kPeriod), 0.03);
    const auto t = trailer(run.out);
    ASSERT_EQ(t.count("tau_s"), 1U);
    ASSERT_EQ(t.count("angle_random_walk_degpsqrth"), 1U) << run.out;
    EXPECT_NEAR(std::stod(t.at("angle_random_walk_degpsqrth")) / kArw, 1.0, 0.05);
    ASSERT_EQ(t.count("bias_instability_degph"), 1U);
    ASSERT_EQ(t.count("dwell_s"), 1U);
    ASSERT_EQ(t.count("position_sigma_degph"), 1U);
    // White noise only: the curve falls to the end, so B is an upper bound and stderr says so.
    EXPECT_NE(run.err.find("upper bound"), std::string::npos) << run.err;
    const double dwell = std::stod(t.at("dwell_s"));
    EXPECT_GE(dwell, 10.0);
    EXPECT_LE(dwell, 600.0);
    // The dwell sits at the lowest point with ≥ 50 averages, where the estimate scatters ~12 %.
    EXPECT_NEAR(std::stod(t.at("position_sigma_degph")), kArw * 60.0 / std::sqrt(dwell),
                0.25 * kArw * 60.0 / std::sqrt(dwell));
    // Every row: two fields, τ with 4 decimals.
    for (std::size_t i = 1; i + 4 < lines.size(); ++i) {
        const auto f = splitFields(lines[i]);
        ASSERT_EQ(f.size(), 2U) << lines[i];
        EXPECT_EQ(f[0].size() - f[0].find('.'), 5U) << lines[i];
    }
}

/// The number after `"key":` in a JSON text (NaN when absent).
double jsonNumber(const std::string& text, const std::string& key) {
    const auto at = text.find("\"" + key + "\"");
    if (at == std::string::npos)
        return std::nan("");
    const auto colon = text.find(':', at);
    return std::stod(text.substr(colon + 1));
}

// --save-tool: the record's ARW and bias instability become the tool model's (conventions §8:
// the Gauss–Markov σ = B / 0.62), and the planner reads that model.
TEST(AllanCommand, SaveToolWritesTheRecordsGyroIntoAToolModel) {
    const std::string log = writeStaticLog("apsida-allan-save-tool.las", {});
    const fs::path json = fs::temp_directory_path() / "apsida-allan-tool.json";
    fs::remove(json);
    const CliRun run = runCli({"allan", log, "--save-tool", json.string()});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const auto t = trailer(run.out);
    const std::string text = readText(json.string());
    ASSERT_FALSE(text.empty());
    EXPECT_NEAR(jsonNumber(text, "arw_deg_per_sqrt_h"),
                std::stod(t.at("angle_random_walk_degpsqrth")), 1e-5);
    EXPECT_NEAR(jsonNumber(text, "arw_deg_per_sqrt_h"), kArw, 0.1 * kArw);
    EXPECT_NEAR(jsonNumber(text, "instability_deg_per_h"),
                std::stod(t.at("bias_instability_degph")) / 0.62, 1e-5);
    EXPECT_GT(jsonNumber(text, "instability_tau_s"), 0.0);
    // The rest is the data sheet's.
    EXPECT_NEAR(jsonNumber(text, "bias_deg_per_h"), 0.033, 1e-9);
    // A measured tool is named after its record, not after the data sheet (datasheet-1ax) nor the
    // error model (apsida-1ax); --name names it otherwise.
    EXPECT_NE(text.find("\"name\": \"apsida-allan-save-tool\""), std::string::npos) << text;
    EXPECT_EQ(text.find("1ax"), std::string::npos) << text;
    const CliRun named =
        runCli({"allan", log, "--save-tool", json.string(), "--name", "gyro-b 17 bench"});
    ASSERT_EQ(named.exitCode, 0) << named.err;
    EXPECT_NE(readText(json.string()).find("\"name\": \"gyro-b 17 bench\""), std::string::npos);

    const fs::path out = fs::temp_directory_path() / "apsida-allan-plan";
    fs::remove_all(out);
    const CliRun plan =
        runCli({"plan", std::string(APSIDA_RESOURCES_DIR) + "/plans/bystrinskoye-690.csv",
                "--latitude", "61.1", "--tool", json.string(), "--out", out.string()});
    EXPECT_EQ(plan.exitCode, 0) << plan.err;

    const CliRun accel = runCli({"allan", log, "--curve", "ACCX", "--save-tool", json.string()});
    EXPECT_EQ(accel.exitCode, 2);
}

TEST(AllanCommand, AccelerometerInMilliG) {
    const std::string log = writeStaticLog("apsida-allan-accz.las", {4000, -1, 0});
    const CliRun run = runCli({"allan", log, "--curve", "accz", "--max-dwell", "30"});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_EQ(splitLines(run.out).front(), "tau_s,adev_mg");
    const auto t = trailer(run.out);
    ASSERT_EQ(t.count("velocity_random_walk_mgsqrth"), 1U) << run.out;
    ASSERT_EQ(t.count("bias_instability_mg"), 1U);
    ASSERT_EQ(t.count("position_sigma_mg"), 1U);
    // 1e-3 g = 1 mg per sample at 10 Hz: N = 1 mg · √0.1 s = √0.1/60 mg·√h.
    EXPECT_NEAR(std::stod(t.at("velocity_random_walk_mgsqrth")), std::sqrt(0.1) / 60.0,
                0.05 * std::sqrt(0.1) / 60.0);
    EXPECT_LE(std::stod(t.at("dwell_s")), 30.0);
}

TEST(AllanCommand, AFewMissingSamplesAreInterpolated) {
    const std::string log = writeStaticLog("apsida-allan-few-missing.las", {4000, -1, 100});
    const CliRun run = runCli({"allan", log});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_NE(run.err.find("40 missing GYRO samples interpolated"), std::string::npos) << run.err;
}

void expectRefused(const CliRun& run, const std::string& fragment) {
    EXPECT_TRUE(run.exited);
    EXPECT_EQ(run.exitCode, 2) << run.err;
    EXPECT_EQ(run.out, "");
    EXPECT_NE(run.err.find(fragment), std::string::npos) << run.err;
}

TEST(AllanCommand, BadInputExitsTwo) {
    const std::string gap = writeStaticLog("apsida-allan-gap.las", {4000, 1000, 0});
    expectRefused(runCli({"allan", gap}),
                  gap + ":" + std::to_string(kHeaderLines + 1000 + 1) + ": TIME steps by");
    const std::string many = writeStaticLog("apsida-allan-missing.las", {4000, -1, 20});
    expectRefused(runCli({"allan", many}), many + ": GYRO: 200 of 4000 samples are missing");
    expectRefused(runCli({"allan", "/nonexistent/static.las"}), "/nonexistent/static.las");
    expectRefused(runCli({"allan", gap, "--curve", "FRAM"}), "--curve");
    expectRefused(runCli({"allan"}), "LOG");
}

}  // namespace
}  // namespace apsida::cli::test
