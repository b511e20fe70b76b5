// io::analyseStaticRecord, the one computation behind `apsida-cli allan` and the desktop's Tools ▸
// Allan deviation, on the static record of tests/support/StaticRecord.h
// (core/simulation/NoiseProcesses.h: ARW 0.005 °/√h, B 0.15 °/h, a rate random walk): the series is
// the logged curve in °/h or mg, the curve, coefficients and advice are core's on it, the ARW comes
// back within 10 %, and the bad records are refused with FILE:LINE.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/base/Units.h"
#include "core/simulation/NoiseProcesses.h"
#include "io/InputError.h"
#include "io/RawLogReader.h"
#include "io/StaticRecordAnalysis.h"
#include "tests/support/StaticRecord.h"

namespace apsida::io {
namespace {

TEST(StaticRecordAnalysis, CurveNames) {
    EXPECT_EQ(staticCurveFromString("gyro"), StaticCurve::Gyro);
    EXPECT_EQ(staticCurveFromString("AccY"), StaticCurve::AccY);
    EXPECT_EQ(staticCurveFromString("ACCZ"), StaticCurve::AccZ);
    EXPECT_FALSE(staticCurveFromString("FRAM"));
    for (StaticCurve c :
         {StaticCurve::Gyro, StaticCurve::AccX, StaticCurve::AccY, StaticCurve::AccZ})
        EXPECT_EQ(staticCurveFromString(toString(c)), c);
}

TEST(StaticRecordAnalysis, GyroInDegreesPerHourIsCoresAnalysis) {
    const std::string path = test::writeStaticRecord("apsida-io-static-gyro.las");
    const RawLogFile file = readRawLog(path);
    const StaticRecordAnalysis a = analyseStaticRecord(path);
    EXPECT_EQ(a.path, path);
    EXPECT_TRUE(a.gyro());
    EXPECT_EQ(a.unitToken(), "degph");
    ASSERT_EQ(a.values.size(), file.log.samples.size());
    EXPECT_NEAR(a.values[5], file.log.samples.gyroRate[5] / core::units::kDegreePerHour, 1e-9);

    // The very calls of core on the scaled series.
    const auto curve = core::allanDeviation(file.log.samples.time, a.values);
    ASSERT_TRUE(curve.ok()) << curve.error();
    ASSERT_EQ(a.allan.points.size(), curve->points.size());
    for (std::size_t i = 0; i < curve->points.size(); ++i)
        EXPECT_DOUBLE_EQ(a.allan.points[i].deviation, curve->points[i].deviation) << i;
    const core::NoiseCoefficients c = core::readNoiseCoefficients(*curve);
    EXPECT_DOUBLE_EQ(a.coefficients.whiteNoise, c.whiteNoise);
    EXPECT_DOUBLE_EQ(a.coefficients.biasInstability, c.biasInstability);
    const core::DwellAdvice advice = core::adviseDwell(*curve, 10.0, 600.0, 5);
    EXPECT_DOUBLE_EQ(a.advice.dwell, advice.dwell);
    EXPECT_DOUBLE_EQ(a.advice.positionSigma, advice.positionSigma);
    EXPECT_DOUBLE_EQ(a.advice.stationTime, 5.0 * advice.dwell);

    // What the record was made with. B against the process's own curve: the exact σ_A of the
    // sampled process (core/simulation/NoiseProcesses.h) at its minimum over the trusted τ,
    // / 0.664; the rate random walk lifts it above the injected 0.15 °/h. 4000 s scatter more
    // than core's 24 h.
    EXPECT_NEAR(a.randomWalk() / 0.005, 1.0, 0.10);
    std::vector<std::size_t> trusted;
    for (const core::AllanPoint& p : a.allan.points)
        if (static_cast<double>(p.cluster) * core::kMinAveragesForMinimum <=
            static_cast<double>(a.allan.samples))
            trusted.push_back(p.cluster);
    const auto theory = core::theoreticalAllanDeviation(test::staticGyroModel(0.1), trusted);
    const double theoryB =
        *std::min_element(theory.begin(), theory.end()) / core::kFlickerFloorFactor;
    EXPECT_NEAR(a.coefficients.biasInstability / theoryB, 1.0, 0.15) << theoryB;
    // The minimum lies inside the trusted τ and inside the default dwell bounds.
    EXPECT_FALSE(a.coefficients.minimumAtEnd);
    EXPECT_FALSE(a.advice.clamped);
    EXPECT_GT(a.coefficients.whitePoints, 3U);
    EXPECT_LT(a.coefficients.whiteTauFirst, a.coefficients.whiteTauLast);
    EXPECT_EQ(a.allan.interpolated, 0U);
}

TEST(StaticRecordAnalysis, AccelerometerInMilliGWithItsDwellBounds) {
    const std::string path = test::writeStaticRecord("apsida-io-static-accz.las", {1000.0});
    StaticRecordOptions options;
    options.curve = StaticCurve::AccZ;
    options.minDwell = 5.0;
    options.maxDwell = 30.0;
    options.positions = 4;
    const StaticRecordAnalysis a = analyseStaticRecord(path, options);
    EXPECT_FALSE(a.gyro());
    EXPECT_EQ(a.unitToken(), "mg");
    EXPECT_NEAR(a.values[0], 1000.0, 5.0);  // 1 g with 1 mg of noise
    // 1 mg per sample at 10 Hz (white): N = 1 mg·√0.1 s, the random walk N/60 mg·√h.
    EXPECT_NEAR(a.randomWalk() / (std::sqrt(0.1) / 60.0), 1.0, 0.05);
    EXPECT_LE(a.advice.dwell, 30.0);
    EXPECT_GE(a.advice.dwell, 5.0);
    EXPECT_DOUBLE_EQ(a.advice.stationTime, 4.0 * a.advice.dwell);
    EXPECT_DOUBLE_EQ(a.minDwell, 5.0);
    EXPECT_DOUBLE_EQ(a.maxDwell, 30.0);
}

TEST(StaticRecordAnalysis, BadRecordsAreRefusedWithTheirLine) {
    test::StaticRecordShape gap;
    gap.seconds = 300.0;
    gap.gapAtSample = 1000;
    const std::string path = test::writeStaticRecord("apsida-io-static-gap.las", gap);
    const RawLogFile file = readRawLog(path);
    try {
        analyseStaticRecord(file);
        FAIL() << "a gap in time was accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), path);
        EXPECT_EQ(e.line(), file.lineOf(1000));  // the first sample after the gap
        EXPECT_NE(std::string(e.what()).find("TIME steps by 5.1000 s"), std::string::npos)
            << e.what();
    }
    EXPECT_THROW(analyseStaticRecord("/nonexistent/static.las"), InputError);
    test::StaticRecordShape tiny;
    tiny.seconds = 1.0;
    try {
        analyseStaticRecord(test::writeStaticRecord("apsida-io-static-tiny.las", tiny));
        FAIL() << "10 samples were accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(": GYRO: the record has 10 samples"),
                  std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace apsida::io
