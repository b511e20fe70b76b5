// The raw-log profile (shared/spec/raw-log.md) on tests/data/rawlog/good-small.las and on small
// texts: SI values, unit synonyms, the latitude option, NULLs, the frame-angle wrap, gaps in time
// and the line of every sample. Expected numbers are the file's, converted by hand.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "TestSupport.h"
#include "core/base/Units.h"
#include "io/RawLogReader.h"

namespace apsida::io {
namespace {

namespace u = core::units;
const std::filesystem::path kDir = std::filesystem::path(APSIDA_TEST_DATA_DIR) / "rawlog";

/// A raw log with the given ~W extra lines, ~P lines, ~C lines and rows.
std::string rawLog(const std::string& well, const std::string& params, const std::string& curves,
                   const std::string& rows) {
    return "~V\n VERS. 2.0 :\n WRAP. NO :\n~W\n STRT.S 0 :\n STOP.S 0 :\n STEP.S 0 :\n"
           " NULL. -999.25 :\n" +
           well + "~P\n" + params + "~C\n" + curves + "~A\n" + rows;
}
const std::string kWell = " LATI.DEG 60.0 :\n LONG.DEG 30.0 :\n";
const std::string kCurves =
    " TIME.S :\n DEPT.M :\n GYRO.DEG/H :\n ACCX.G :\n ACCY.G :\n ACCZ.G :\n FRAM.DEG :\n";
const std::string kRows = "0 10 15 0 0 1 0\n1 10 15 0 0 1 90\n2 10 15 0 0 1 180\n";

TEST(RawLogReader, GoodSmallInSiUnits) {
    const std::string path = (kDir / "good-small.las").string();
    const RawLogFile f = readRawLog(path);
    const core::RawSamples& s = f.log.samples;
    ASSERT_EQ(s.size(), 20u);
    EXPECT_EQ(s.temperature.size(), 20u);
    EXPECT_DOUBLE_EQ(s.time[19], 0.38);
    EXPECT_DOUBLE_EQ(s.depth[0], 50.0);
    EXPECT_DOUBLE_EQ(s.gyroRate[0], -8.5118 * u::kDegreePerHour);
    EXPECT_DOUBLE_EQ(s.accelZ[0], 1.0015370);
    EXPECT_DOUBLE_EQ(s.frameAngle[0], 271.25 * u::kDegree);
    EXPECT_DOUBLE_EQ(s.temperature[0], 25.5);
    EXPECT_DOUBLE_EQ(f.log.site.latitude, 55.75 * u::kDegree);
    EXPECT_DOUBLE_EQ(f.log.site.longitude, 37.62 * u::kDegree);
    EXPECT_EQ(f.log.site.groundElevation, 150.0);
    EXPECT_EQ(f.log.site.rotaryTableElevation, 155.5);
    const core::ProbeParameters& p = f.log.probe;
    EXPECT_DOUBLE_EQ(p.gyro.gSensitivity.x(), 0.02 * u::kDegreePerHour);
    EXPECT_DOUBLE_EQ(p.gyro.gSensitivity.y(), -0.015 * u::kDegreePerHour);
    EXPECT_DOUBLE_EQ(p.gyro.scaleFactor, 120e-6);
    EXPECT_DOUBLE_EQ(p.whipstockOffset, 12.5 * u::kDegree);
    ASSERT_TRUE(p.tieOn.has_value());
    EXPECT_EQ(p.tieOn->measuredDepth, 100.0);
    EXPECT_EQ(p.tieOn->east, -1.1);
    EXPECT_DOUBLE_EQ(*p.tieOn->azimuth, 123.4 * u::kDegree);
    const RawLogStrings& str = f.header.strings;
    EXPECT_EQ(str.company, "TEST OPERATOR");
    EXPECT_EQ(str.well, "good-small");
    EXPECT_EQ(str.location, "PAD 7");
    EXPECT_EQ(str.date, "2026-12-01");
    EXPECT_EQ(str.tool, "GI-1AX-42");
    EXPECT_EQ(str.serialNumber, "0017");
    ASSERT_EQ(f.header.otherParameters.size(), 1u);
    EXPECT_EQ(f.header.otherParameters[0].mnemonic, "OPER");
    EXPECT_EQ(f.parameters.size(), 14u);
    EXPECT_NE(f.header.otherText.find("tiny raw log"), std::string::npos);
    EXPECT_TRUE(f.header.extraCurves.empty());
    EXPECT_TRUE(f.timeGaps.empty());
    EXPECT_EQ(f.lineOf(0), 47u);
    EXPECT_EQ(f.lineOf(19), 66u);
}

TEST(RawLogReader, UnitSynonymsAndConversions) {
    const std::string curves =
        " time.sec :\n DEPT.FT :\n GYRO.°/h :\n ACCX.M/S2 :\n"
        " ACCY.gn :\n ACCZ.m/s^2 :\n FRAM.RAD :\n TEMP.C :\n";
    const RawLogFile f =
        parseRawLog(rawLog(" LATI.RAD 1.0 :\n LONG. 30 :\n", " GKX.DEG/HR/G 1 :\n FOFS.RAD 0.5 :\n",
                           curves, "0 100 15 9.80665 1 9.80665 7 20\n1 100 15 0 0 0 -1 20\n"),
                    "t.las");
    const core::RawSamples& s = f.log.samples;
    EXPECT_DOUBLE_EQ(s.depth[0], 30.48);
    EXPECT_DOUBLE_EQ(s.gyroRate[0], 15 * u::kDegreePerHour);
    EXPECT_DOUBLE_EQ(s.accelX[0], 1.0);
    EXPECT_DOUBLE_EQ(s.accelZ[0], 1.0);
    EXPECT_DOUBLE_EQ(s.frameAngle[0], 7.0 - 2 * u::kPi);  // wrapped to [0, 2π)
    EXPECT_DOUBLE_EQ(s.frameAngle[1], 2 * u::kPi - 1.0);
    EXPECT_DOUBLE_EQ(f.log.site.latitude, 1.0);
    EXPECT_DOUBLE_EQ(f.log.site.longitude, 30 * u::kDegree);
    EXPECT_DOUBLE_EQ(f.log.probe.gyro.gSensitivity.x(), u::kDegreePerHour);
    EXPECT_DOUBLE_EQ(f.log.probe.whipstockOffset, 0.5);
    EXPECT_FALSE(f.log.probe.tieOn.has_value());
}

TEST(RawLogReader, TheLogKeepsItsOwnLatitudeAndMayLackOne) {
    // The reader never takes an override: the log's LATI is kept as read, and a log without one
    // is read when the caller will give the processing a latitude.
    RawLogReadOptions options;
    options.requireLatitude = false;
    const RawLogFile f = parseRawLog(rawLog(kWell, "", kCurves, kRows), "t.las", options);
    EXPECT_TRUE(f.hasLatitude());
    EXPECT_DOUBLE_EQ(f.log.site.latitude, 60.0 * u::kDegree);
    const RawLogFile none =
        parseRawLog(rawLog(" LONG.DEG 1 :\n", "", kCurves, kRows), "t.las", options);
    EXPECT_FALSE(none.hasLatitude());
    EXPECT_EQ(test::inputErrorOf([] {
                  (void)parseRawLog(rawLog(" LONG.DEG 1 :\n", "", kCurves, kRows), "t.las");
              }),
              "t.las: no latitude: ~W LATI is missing; give --latitude");
}

TEST(RawLogReader, NullSamplesAreNaNAndExtraCurvesKept) {
    const RawLogFile f = parseRawLog(
        rawLog(kWell, " ZZZ.X 1 : unknown\n", kCurves + " GR.GAPI : gamma\n",
               "0 10 -999.25 0 0 1 0 5\n1 10 15 0 0 1 90 -999.25\n2 10 15 0 0 1 180 7\n"),
        "t.las");
    EXPECT_TRUE(std::isnan(f.log.samples.gyroRate[0]));
    EXPECT_TRUE(f.log.samples.temperature.empty());
    ASSERT_EQ(f.header.extraCurves.size(), 1u);
    EXPECT_EQ(f.header.extraCurves[0].mnemonic, "GR");
    EXPECT_EQ(f.header.extraCurves[0].unit, "GAPI");
    EXPECT_TRUE(std::isnan(f.header.extraCurves[0].values[1]));
    EXPECT_EQ(f.header.otherParameters.at(0).mnemonic, "ZZZ");
}

TEST(RawLogReader, GapsInTimeAreReportedWithTheirLine) {
    std::string rows;
    for (int i = 0; i < 20; ++i)
        rows += std::to_string(i < 10 ? i : i + 30) + " 10 15 0 0 1 0\n# comment\n";
    const RawLogFile f = parseRawLog(rawLog(kWell, "", kCurves, rows), "t.las");
    ASSERT_EQ(f.timeGaps.size(), 1u);
    EXPECT_EQ(f.timeGaps[0].sample, 10u);
    EXPECT_DOUBLE_EQ(f.timeGaps[0].seconds, 31.0);
    // 20 header lines; rows on every other line after the ~A line (20)
    EXPECT_EQ(f.timeGaps[0].line, 21u + 2 * 10);
    EXPECT_EQ(f.lineOf(10), 41u);
    bool warned = false;
    for (const Warning& w : f.warnings)
        warned = warned || (w.line == 41 && w.kind == WarningKind::TimeGap &&
                            w.text.find("gap in time") != std::string::npos && w.time == 40.0);
    EXPECT_TRUE(warned);
}

// Time going back is refused; a row repeating the previous row's time is dropped with a warning
// naming its line, the time and the line of the row kept, every curve losing that row.
TEST(RawLogReader, TimeMustIncreaseEverywhere) {
    EXPECT_EQ(test::inputErrorOf([] {
                  (void)parseRawLog(rawLog(kWell, "", kCurves,
                                           "0 10 15 0 0 1 0\n2 10 15 0 0 1 0\n\n1 10 15 0 0 1 0\n"),
                                    "t.las");
              }),
              "t.las:24: TIME 1 s does not increase (2 s on line 22)");
    // Going back after a repeat is measured against the row kept.
    EXPECT_EQ(test::inputErrorOf([] {
                  (void)parseRawLog(rawLog(kWell, "", kCurves,
                                           "0 10 15 0 0 1 0\n2 10 15 0 0 1 0\n2 10 15 0 0 1 0\n"
                                           "1.5 10 15 0 0 1 0\n"),
                                    "t.las");
              }),
              "t.las:24: TIME 1.5 s does not increase (2 s on line 22)");
}

TEST(RawLogReader, ARepeatedTimeDropsTheRowWithAWarning) {
    const RawLogFile f =
        parseRawLog(rawLog(kWell, "", kCurves,
                           "0 10 15 0 0 1 0\n1 11 15 0 0 1 0\n\n1 12 16 0 0 1 0\n1 13 17 0 0 1 0\n"
                           "2 14 18 0 0 1 0\n"),
                    "t.las");
    ASSERT_EQ(f.log.samples.size(), 3u);
    EXPECT_EQ(f.log.samples.time, (std::vector<double>{0, 1, 2}));
    EXPECT_EQ(f.log.samples.depth, (std::vector<double>{10, 11, 14}));
    EXPECT_EQ(f.lineOf(2), 26u);  // the rows' lines follow the drop
    std::vector<std::size_t> lines;
    for (const Warning& w : f.warnings) {
        if (w.kind != WarningKind::TimeRepeated)
            continue;
        lines.push_back(w.line);
        EXPECT_EQ(w.file, "t.las");
        EXPECT_EQ(w.time, 1.0);
        EXPECT_EQ(w.text, "TIME 1 s repeats the previous row (line 22); this row is dropped");
    }
    EXPECT_EQ(lines, (std::vector<std::size_t>{24, 25}));
}

TEST(RawLogReader, AParameterWithoutAValueIsAbsent) {
    const RawLogFile f = parseRawLog(rawLog(kWell, " GSF.PPM : none\n", kCurves, kRows), "t.las");
    EXPECT_EQ(f.log.probe.gyro.scaleFactor, 0.0);
}

}  // namespace
}  // namespace apsida::io
