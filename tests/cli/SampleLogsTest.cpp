// apsida-cli process on the independent sample logs of shared/reference/sample-logs/ (another
// simulator, another author; README there). Expected: every station found; azimuth, toolface and
// heading within 3 of the σ the program states; and at least the accuracy of that README's plain
// reference processing: rms azimuth error 0.50° at 3°–70° inclination, whipstock housing
// headings within 0.4°.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "CliRunner.h"

namespace apsida::cli::test {
namespace {

namespace fs = std::filesystem;
using Row = std::map<std::string, std::string>;

const std::string kSamples = std::string(APSIDA_SHARED_DIR) + "/reference/sample-logs";

double angleDiffDeg(double a, double b) {
    return std::remainder(a - b, 360.0);
}

double num(const Row& row, const std::string& column) {
    const auto it = row.find(column);
    if (it == row.end() || it->second.empty()) {
        ADD_FAILURE() << "column " << column << " missing or empty";
        return std::nan("");
    }
    return std::stod(it->second);
}

struct Processed {
    std::vector<Row> stations;
    std::vector<Row> truth;
    std::string summary;
};

/// Gunzips the named log into the build tree, processes it and reads stations.csv and the truth.
Processed process(const std::string& name) {
    const fs::path work = fs::temp_directory_path() / ("apsida-sample-" + name);
    fs::create_directories(work);
    const fs::path log = work / (name + ".las");
    const std::string gunzip =
        "gunzip -c '" + kSamples + "/" + name + ".las.gz' > '" + log.string() + "'";
    EXPECT_EQ(std::system(gunzip.c_str()), 0) << gunzip;
    const fs::path out = work / "out";
    fs::remove_all(out);
    const CliRun run = runCli({"process", log.string(), "--out", out.string()}, 120);
    EXPECT_EQ(run.exitCode, 0) << run.err;
    Processed p;
    p.summary = run.out;
    p.stations = readCsvRows(readText((out / "stations.csv").string()));
    p.truth = readCsvRows(readText(kSamples + "/" + name + ".truth.csv"));
    return p;
}

/// Each station matches its truth row by depth, and azimuth (where defined), toolface and heading
/// are within 3σ of the truth.
void expectWithinStatedSigma(const Processed& p) {
    ASSERT_EQ(p.stations.size(), p.truth.size()) << p.summary;
    for (std::size_t i = 0; i < p.truth.size(); ++i) {
        const Row& s = p.stations[i];
        const Row& t = p.truth[i];
        SCOPED_TRACE("station " + std::to_string(i + 1) + " at " + t.at("md_m") + " m");
        EXPECT_EQ(s.at("status"), "ok") << s.at("reason");
        EXPECT_EQ(s.at("positions"), "5");
        EXPECT_NEAR(num(s, "md_m"), num(t, "md_m"), 0.05);
        EXPECT_NEAR(num(s, "t_start_s"), num(t, "t_start_s"), 10.0);
        EXPECT_NEAR(num(s, "inclination_deg"), num(t, "inclination_deg"), 0.05);
        if (!s.at("azimuth_deg").empty()) {
            EXPECT_LE(std::abs(angleDiffDeg(num(s, "azimuth_deg"), num(t, "azimuth_deg"))),
                      3.0 * num(s, "sigma_azimuth_deg"));
        }
        if (!s.at("housing_toolface_deg").empty()) {
            EXPECT_LE(std::abs(angleDiffDeg(num(s, "housing_toolface_deg"),
                                            num(t, "housing_toolface_deg"))),
                      3.0 * num(s, "sigma_toolface_deg"));
        }
        EXPECT_LE(
            std::abs(angleDiffDeg(num(s, "housing_heading_deg"), num(t, "housing_heading_deg"))),
            3.0 * num(s, "sigma_heading_deg"));
        EXPECT_GT(num(s, "sigma_heading_deg"), 0.0);
    }
}

TEST(SampleLogs, PointSurveyOfADeviatedWell) {
    const Processed p = process("ref-stations-1");
    expectWithinStatedSigma(p);
    if (p.stations.size() != p.truth.size())
        return;
    double sumSq = 0.0;
    int count = 0;
    for (std::size_t i = 0; i < p.truth.size(); ++i) {
        const double inc = num(p.truth[i], "inclination_deg");
        if (inc < 3.0 || inc > 70.0)
            continue;
        const double e =
            angleDiffDeg(num(p.stations[i], "azimuth_deg"), num(p.truth[i], "azimuth_deg"));
        sumSq += e * e;
        ++count;
    }
    ASSERT_GT(count, 5);
    const double rms = std::sqrt(sumSq / count);
    RecordProperty("rms_azimuth_error_3_70_deg", std::to_string(rms));
    EXPECT_LE(rms, 0.50) << "the README's reference processing reaches 0.50 deg";
}

TEST(SampleLogs, WhipstockHeadingsNearVertical) {
    const Processed p = process("ref-whipstock-1");
    expectWithinStatedSigma(p);
    for (std::size_t i = 0; i < p.stations.size() && i < p.truth.size(); ++i)
        EXPECT_LE(std::abs(angleDiffDeg(num(p.stations[i], "housing_heading_deg"),
                                        num(p.truth[i], "housing_heading_deg"))),
                  0.4)
            << "station " << i + 1 << ": the README's reference processing is within 0.4 deg";
}

TEST(SampleLogs, ContinuousRunHasItsInitialAndClosingStations) {
    const Processed p = process("ref-continuous-1");
    ASSERT_EQ(p.stations.size(), 2U) << p.summary;
    // The truth lists the path every 10 m from 10 m to 680 m: its first and last rows are the
    // initial and the closing station.
    const Row* ends[2] = {&p.truth.front(), &p.truth.back()};
    for (int k = 0; k < 2; ++k) {
        const Row& s = p.stations[static_cast<std::size_t>(k)];
        EXPECT_EQ(s.at("status"), "ok") << s.at("reason");
        EXPECT_NEAR(num(s, "md_m"), num(*ends[k], "md_m"), 0.05);
        EXPECT_NEAR(num(s, "inclination_deg"), num(*ends[k], "inclination_deg"), 0.05);
        EXPECT_LE(std::abs(angleDiffDeg(num(s, "azimuth_deg"), num(*ends[k], "azimuth_deg"))),
                  3.0 * num(s, "sigma_azimuth_deg"));
    }
}

}  // namespace
}  // namespace apsida::cli::test
