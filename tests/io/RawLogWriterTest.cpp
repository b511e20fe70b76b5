// The LAS writer and the raw-log writer: write -> readRawLog gives the samples back within the
// printed precision and the parameters exactly; files are written whole or not at all.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "core/base/Units.h"
#include "io/LasReader.h"
#include "io/LasWriter.h"
#include "io/RawLogReader.h"
#include "io/RawLogWriter.h"

namespace apsida::io {
namespace {

namespace u = core::units;
namespace fs = std::filesystem;

fs::path tempDir() {
    const fs::path dir = fs::path(::testing::TempDir()) / "apsida-rawlog-writer";
    fs::create_directories(dir);
    return dir;
}

core::RawLog syntheticLog(std::size_t n) {
    core::RawLog log;
    std::mt19937 rng(3);
    std::normal_distribution<double> noise(0.0, 1.0);
    core::RawSamples& s = log.samples;
    for (std::size_t i = 0; i < n; ++i) {
        s.time.push_back(0.01 * static_cast<double>(i) + 5.0);
        s.depth.push_back(100.0 + 0.001 * static_cast<double>(i));
        s.gyroRate.push_back((10.0 + noise(rng)) * u::kDegreePerHour);
        s.accelX.push_back(0.01 * noise(rng));
        s.accelY.push_back(0.01 * noise(rng));
        s.accelZ.push_back(1.0 + 1e-4 * noise(rng));
        s.frameAngle.push_back(u::wrapTwoPi(0.05 * static_cast<double>(i)));
        s.temperature.push_back(25.0 + 0.001 * static_cast<double>(i));
    }
    s.gyroRate[3] = std::nan("");
    log.site.latitude = 56.123456789 * u::kDegree;
    log.site.longitude = -3.5 * u::kDegree;
    log.site.rotaryTableElevation = 12.5;
    log.probe.gyro.gSensitivity = {0.02 * u::kDegreePerHour, -0.015 * u::kDegreePerHour,
                                   0.01 * u::kDegreePerHour};
    log.probe.gyro.scaleFactor = 150.0 * u::kPpm;
    log.probe.whipstockOffset = 12.5 * u::kDegree;
    core::TieOn tie;
    tie.measuredDepth = 100.0;
    tie.verticalDepth = 99.0;
    tie.north = 1.5;
    tie.east = -2.5;
    tie.azimuth = 45.0 * u::kDegree;
    log.probe.tieOn = tie;
    return log;
}

void expectNear(const std::vector<double>& a, const std::vector<double>& b, double tol) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (std::isnan(a[i])) {
            EXPECT_TRUE(std::isnan(b[i])) << i;
            continue;
        }
        EXPECT_NEAR(a[i], b[i], tol) << i;
    }
}

TEST(RawLogWriter, RoundTripWithinThePrintedPrecision) {
    const core::RawLog log = syntheticLog(500);
    RawLogHeader header;
    header.strings.well = "W-1";
    header.strings.company = "ACME";
    header.strings.tool = "GI-1";
    header.strings.serialNumber = "42";
    header.strings.date = "2026-12-01 10:30";
    header.otherParameters.push_back({"OPER", "OPER", "", "J. DOE", "ENGINEER", 0});
    header.otherText = "simulated";
    const std::string path = (tempDir() / "round-trip.las").string();
    writeRawLog(path, log, header);
    const RawLogFile f = readRawLog(path);
    const core::RawSamples& a = log.samples;
    const core::RawSamples& b = f.log.samples;
    expectNear(a.time, b.time, 0.5e-3);
    expectNear(a.depth, b.depth, 0.5e-3);
    expectNear(a.gyroRate, b.gyroRate, 0.5e-4 * u::kDegreePerHour);
    expectNear(a.accelX, b.accelX, 0.5e-7);
    expectNear(a.accelY, b.accelY, 0.5e-7);
    expectNear(a.accelZ, b.accelZ, 0.5e-7);
    expectNear(a.frameAngle, b.frameAngle, 0.5e-2 * u::kDegree);
    expectNear(a.temperature, b.temperature, 0.5e-2);
    EXPECT_NEAR(f.log.site.latitude, log.site.latitude, 1e-11);
    EXPECT_NEAR(f.log.site.longitude, log.site.longitude, 1e-11);
    EXPECT_EQ(f.log.site.rotaryTableElevation, 12.5);
    EXPECT_FALSE(f.log.site.groundElevation.has_value());
    for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(f.log.probe.gyro.gSensitivity[k], log.probe.gyro.gSensitivity[k], 1e-18);
    EXPECT_NEAR(f.log.probe.gyro.scaleFactor, 150e-6, 1e-15);
    EXPECT_NEAR(f.log.probe.whipstockOffset, 12.5 * u::kDegree, 1e-12);
    ASSERT_TRUE(f.log.probe.tieOn.has_value());
    EXPECT_EQ(f.log.probe.tieOn->east, -2.5);
    EXPECT_FALSE(f.log.probe.tieOn->inclination.has_value());
    EXPECT_NEAR(*f.log.probe.tieOn->azimuth, 45.0 * u::kDegree, 1e-12);
    EXPECT_EQ(f.header.strings.well, "W-1");
    EXPECT_EQ(f.header.strings.date, "2026-12-01 10:30");
    EXPECT_EQ(f.header.strings.serialNumber, "42");
    ASSERT_EQ(f.header.otherParameters.size(), 1u);
    EXPECT_EQ(f.header.otherParameters[0].value, "J. DOE");
    EXPECT_EQ(f.header.otherText, "simulated");
    EXPECT_TRUE(f.warnings.empty()) << f.warnings.front().text;

    // ... and written again from what was read, the same text.
    const std::string again = (tempDir() / "round-trip-2.las").string();
    writeRawLog(again, f);
    EXPECT_EQ(formatRawLog(readRawLog(again).log, f.header), formatRawLog(f.log, f.header));
}

TEST(RawLogWriter, TimeGetsMoreDecimalsWhenTheStepNeedsThem) {
    core::RawLog log = syntheticLog(10);
    for (std::size_t i = 0; i < 10; ++i)
        log.samples.time[i] = 1e-4 * static_cast<double>(i);
    const std::string text = formatRawLog(log);
    EXPECT_NE(text.find("0.00090"), std::string::npos);
    const RawLogFile f = parseRawLog(text, "t.las");
    EXPECT_NEAR(f.log.samples.time[9], 9e-4, 1e-12);
}

TEST(LasWriter, AlignedColumnsAndNullForNaN) {
    const std::vector<double> depth{1.0, 2.0, 3.0};
    const std::vector<double> gr{10.25, std::nan(""), -1234.5};
    LasDocument doc;
    doc.well = {{"WELL", "WELL", "", "X", "WELL", 0}};
    doc.curves = {{"DEPT", "M", "DEPTH", &depth, 1, 1.0}, {"GR", "GAPI", "GAMMA", &gr, 2, 1.0}};
    const std::string text = formatLas(doc);
    EXPECT_NE(text.find(" STEP.M  1.0     : STEP\n"), std::string::npos) << text;
    EXPECT_NE(text.find("~A DEPT       GR\n    1.0    10.25\n    2.0  -999.25\n    3.0 -1234.50\n"),
              std::string::npos)
        << text;
    const LasFile f = parseLas(text, "t.las");
    EXPECT_TRUE(std::isnan(f.curves[1].values[1]));
    EXPECT_EQ(f.curves[1].values[2], -1234.5);
    EXPECT_TRUE(f.warnings.empty());
}

TEST(LasWriter, AFailedWriteLeavesNothingBehind) {
    const fs::path dir = tempDir() / "atomic";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::vector<double> a{1.0, 2.0};
    const std::vector<double> shorter{1.0};
    LasDocument doc;
    doc.curves = {{"DEPT", "M", "", &a, 1, 1.0}, {"X", "", "", &shorter, 1, 1.0}};
    const fs::path target = dir / "x.las";
    {
        std::ofstream old(target);
        old << "old";
    }
    EXPECT_THROW(writeLas(target.string(), doc), std::invalid_argument);
    // a directory where the file should go: the rename fails
    doc.curves.pop_back();
    fs::create_directories(dir / "sub.las" / "inner");
    EXPECT_THROW(writeLas((dir / "sub.las").string(), doc), std::runtime_error);
    EXPECT_THROW(writeLas((dir / "missing" / "x.las").string(), doc), std::runtime_error);
    std::size_t files = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir))
        ++files;
    EXPECT_EQ(files, 2u);  // x.las unchanged and sub.las/: no temporary file left
    std::ifstream in(target);
    std::string content;
    in >> content;
    EXPECT_EQ(content, "old");
    writeLas(target.string(), doc);
    EXPECT_EQ(parseLas(formatLas(doc), "t").rowCount(), readLas(target.string()).rowCount());
}

}  // namespace
}  // namespace apsida::io
