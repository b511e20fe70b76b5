// RawLogView under Xvfb. The `stations` scenario at 10 Hz draws its curves and the shaded
// stations; a synthetic 6-hour 100 Hz log (2.16 M samples) with two spikes renders within a
// generous bound (a sanity check of the decimation, not a benchmark), keeps the spikes, shows at
// most two points per pixel bucket, and a zoom re-decimates for the range shown.
// Images: <build>/view-images/raw-log-*.png.

#include <gtest/gtest.h>

#include <QElapsedTimer>
#include <algorithm>
#include <cmath>

#include "ViewTestSupport.h"
#include "core/base/Decimation.h"
#include "core/base/Units.h"
#include "views/RawLogView.h"

namespace apsida::views {
namespace {

bool shadedBlue(QRgb c) {
    return qBlue(c) > qRed(c) + 15 && qBlue(c) > 200 && qRed(c) > 150;
}
bool gyroRed(QRgb c) {
    return qRed(c) > 160 && qGreen(c) < 90 && qBlue(c) < 90;
}

TEST(RawLogView, DrawsCurvesAndShadedStations) {
    const auto& sample = test::sampleRun("stations", 10.0);
    RawLogView view;
    view.setRun(sample.processed, sample.simulation.log);
    const QImage image = view.renderImage(QSize(1000, 900));
    test::savePng(image, "raw-log-stations");
    EXPECT_GT(test::countPixels(image, shadedBlue), 5000) << "stations not shaded";
    EXPECT_GT(test::countPixels(image, gyroRed), 300) << "gyro curve missing";
}

core::RawLog longLog() {
    core::RawLog log;
    const std::size_t n = 6 * 3600 * 100;
    auto& s = log.samples;
    s.reserve(n);
    s.temperature.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double t = 0.01 * static_cast<double>(i);
        s.time.push_back(t);
        s.depth.push_back(0.1 * t);
        s.gyroRate.push_back(core::units::degphToRadps(10.0 * std::sin(t / 30.0)));
        s.accelX.push_back(0.01 * std::sin(t));
        s.accelY.push_back(0.01 * std::cos(t));
        s.accelZ.push_back(1.0);
        s.frameAngle.push_back(std::fmod(t / 100.0, 6.28));
        s.temperature.push_back(20.0 + t / 1000.0);
    }
    s.gyroRate[1234567] = core::units::degphToRadps(500.0);  // spikes one sample wide
    s.gyroRate[2000001] = core::units::degphToRadps(-400.0);
    return log;
}

TEST(RawLogView, TwoMillionSamplesAreDecimatedAndKeepTheirExtremes) {
    const core::RawLog log = longLog();
    core::ProcessedRun run;  // no stations: the curves alone
    RawLogView view;
    QElapsedTimer clock;
    clock.start();
    view.setRun(run, log);
    const QImage image = view.renderImage(QSize(1000, 900));
    const qint64 ms = clock.elapsed();
    test::savePng(image, "raw-log-2M");
    // The time is printed, not asserted (timed unit tests fail on a loaded machine; the brief
    // keeps performance in benchmarks): that the decimation does its job is the bound on the
    // points plotted below.
    std::printf("2.16 M samples: setRun + first frame in %lld ms\n", static_cast<long long>(ms));

    const auto& gyro = view.scene().displayed(RawCurve::Gyro);
    ASSERT_FALSE(gyro.value.empty());
    EXPECT_NEAR(*std::max_element(gyro.value.begin(), gyro.value.end()), 500.0, 1e-6);
    EXPECT_NEAR(*std::min_element(gyro.value.begin(), gyro.value.end()), -400.0, 1e-6);
    EXPECT_LE(gyro.value.size(), 2U * 1002U);  // ≤ 2 per bucket (≤ 1000 px + the margins)
    EXPECT_GT(gyro.value.size(), 400U);

    // Zoom to ten minutes: re-decimated inside the range, the finer curve still ≤ 2 per bucket.
    view.setTimeRange(10000.0, 10600.0);
    view.renderImage(QSize(1000, 900));
    const auto& zoomed = view.scene().displayed(RawCurve::Gyro);
    EXPECT_GE(zoomed.time.front(), 10000.0 - 2.0);
    EXPECT_LE(zoomed.time.back(), 10600.0 + 2.0);
    EXPECT_LE(zoomed.value.size(), 2U * 1002U);
    EXPECT_EQ(view.timeRange()[0], 10000.0);
}

}  // namespace
}  // namespace apsida::views
