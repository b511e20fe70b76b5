// RawLogView under Xvfb. The `stations` scenario at 10 Hz draws its curves and the shaded
// stations; a synthetic 6-hour 100 Hz log (2.16 M samples) with two spikes renders within a
// generous bound (a sanity check of the decimation, not a benchmark), keeps the spikes, shows at
// most two points per pixel bucket, and a zoom re-decimates for the range shown. What each
// frame shows is the scan's decimation of the range shown (brute force, every curve, the whole
// log, zoomed and panned); the log shown before its run and the run after it draw what setRun
// draws; a view left alone draws no more frames. Images: <build>/view-images/raw-log-*.png.

#include <gtest/gtest.h>

#include <vtkChartXY.h>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <algorithm>
#include <cmath>
#include <memory>
#include <span>
#include <utility>

#include "ViewTestSupport.h"
#include "core/base/Decimation.h"
#include "core/base/Units.h"
#include "views/RawLogView.h"
#include "views/VtkWidget.h"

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

/// Every curve on display against the scan of the range shown (RawLogScene::update's range: a
/// bucket's width beyond each side, a bucket per pixel of the plot's width plus the two), in the
/// display's units: the same points, bit for bit.
void expectTheScanOfTheRangeShown(const RawLogView& view, const core::RawLog& log) {
    const RawLogScene& scene = view.scene();
    const int width = scene.chart(0)->GetPoint2()[0] - scene.chart(0)->GetPoint1()[0];
    const std::size_t buckets = width > 50 ? static_cast<std::size_t>(width) : 1000;
    const auto [t0, t1] = view.timeRange();
    const auto& s = log.samples;
    const double margin = (t1 - t0) / static_cast<double>(buckets);
    const auto i0 = static_cast<std::size_t>(
        std::lower_bound(s.time.begin(), s.time.end(), t0 - margin) - s.time.begin());
    const auto i1 = static_cast<std::size_t>(
        std::upper_bound(s.time.begin(), s.time.end(), t1 + margin) - s.time.begin());
    const std::pair<RawCurve, const std::vector<double>*> curves[] = {
        {RawCurve::Gyro, &s.gyroRate},
        {RawCurve::FrameAngle, &s.frameAngle},
        {RawCurve::Depth, &s.depth},
        {RawCurve::AccelX, &s.accelX},
        {RawCurve::AccelY, &s.accelY},
        {RawCurve::AccelZ, &s.accelZ},
        {RawCurve::Temperature, &s.temperature}};
    const double scale[] = {
        1.0 / core::units::kDegreePerHour, 1.0 / core::units::kDegree, -1.0, 1.0, 1.0, 1.0, 1.0};
    for (const auto& [curve, values] : curves) {
        const std::span<const double> time(s.time.data() + i0, i1 - i0);
        const std::span<const double> v(values->data() + i0, i1 - i0);
        core::DecimatedSeries scan = core::decimateMinMax(time, v, buckets + 2);
        for (double& x : scan.value)
            x *= scale[static_cast<std::size_t>(curve)];
        const core::DecimatedSeries& shown = scene.displayed(curve);
        ASSERT_EQ(shown.time.size(), scan.time.size()) << static_cast<int>(curve);
        for (std::size_t k = 0; k < scan.time.size(); ++k) {
            ASSERT_EQ(shown.time[k], scan.time[k]) << static_cast<int>(curve) << " point " << k;
            ASSERT_EQ(shown.value[k], scan.value[k]) << static_cast<int>(curve) << " point " << k;
        }
    }
}

TEST(RawLogView, EveryFrameShowsTheScanOfItsRange) {
    core::RawLog log = longLog();
    log.samples.accelX[777777] = std::nan("");  // a gap the scan skips
    for (std::size_t i = 1500000; i < 1500100; ++i)
        log.samples.frameAngle[i] = std::nan("");
    core::ProcessedRun run;
    RawLogView view;
    view.setRun(run, log);
    view.renderImage(QSize(1000, 900));
    expectTheScanOfTheRangeShown(view, log);  // the whole log
    for (const auto& [t0, t1] :
         {std::pair{10000.0, 10600.0}, std::pair{10003.7, 10603.7}, std::pair{0.0, 7200.0},
          std::pair{21000.0, 21600.5}, std::pair{-500.0, 30000.0}, std::pair{12345.0, 12347.0}}) {
        view.setTimeRange(t0, t1);
        view.renderImage(QSize(1000, 900));
        expectTheScanOfTheRangeShown(view, log);
    }
}

TEST(RawLogView, TheLogShownBeforeItsRunDrawsWhatSetRunDraws) {
    const auto& sample = test::sampleRun("stations", 10.0);
    RawLogView once;
    once.setRun(sample.processed, sample.simulation.log);
    const QImage whole = once.renderImage(QSize(1000, 900));

    RawLogView early;
    early.showLog(std::make_shared<const core::RawLog>(sample.simulation.log));
    const QImage curves = early.renderImage(QSize(1000, 900));
    EXPECT_TRUE(early.stationSpans().empty());
    EXPECT_EQ(test::countPixels(curves, shadedBlue), 0) << "shaded before the run";
    EXPECT_GT(test::countPixels(curves, gyroRed), 300) << "the curves not drawn before the run";
    early.showRun(sample.processed);
    const QImage after = early.renderImage(QSize(1000, 900));
    test::savePng(after, "raw-log-shown-early");
    EXPECT_EQ(early.stationSpans().size(), sample.processed.run.point.stations.size());
    EXPECT_GT(test::countPixels(after, shadedBlue), 5000) << "stations not shaded";
    EXPECT_TRUE(after == whole) << "showLog + showRun differs from setRun";
    // Processed again (an edit): the stations replaced, not added; the zoom kept.
    early.setTimeRange(100.0, 400.0);
    early.showRun(sample.processed);
    early.renderImage(QSize(1000, 900));
    EXPECT_EQ(early.timeRange()[0], 100.0);
    EXPECT_EQ(early.stationSpans().size(), sample.processed.run.point.stations.size());
}

// The boxes of the text a view drew (textBoxes: the readability tests' evidence) are measured once
// per string and text style: after frames at other zooms and sizes, a view reports for its frame
// what a view drawing that frame first reports.
TEST(RawLogView, TextBoxesAfterManyFramesAreThoseOfAFirstFrame) {
    const auto& sample = test::sampleRun("stations", 10.0);
    RawLogView seasoned;
    seasoned.setRun(sample.processed, sample.simulation.log);
    for (const auto& [t0, t1] : {std::pair{0.0, 900.0}, std::pair{100.0, 160.0},
                                 std::pair{50.0, 5000.0}, std::pair{300.0, 301.0}}) {
        seasoned.setTimeRange(t0, t1);
        seasoned.renderImage(QSize(700, 500));
    }
    seasoned.setTimeRange(120.0, 480.0);
    seasoned.renderImage(QSize(1000, 900));
    const auto seen = seasoned.textBoxes();

    RawLogView fresh;
    fresh.setRun(sample.processed, sample.simulation.log);
    fresh.setTimeRange(120.0, 480.0);
    fresh.renderImage(QSize(1000, 900));
    const auto first = fresh.textBoxes();
    ASSERT_GT(first.size(), 10u);
    ASSERT_EQ(seen.size(), first.size());
    for (std::size_t i = 0; i < first.size(); ++i) {
        EXPECT_EQ(seen[i].text, first[i].text) << i;
        EXPECT_EQ(seen[i].rect, first[i].rect) << seen[i].text.toStdString();
    }
    // Each box is its own string's: of two labels of one height, the one of more characters is
    // the wider (a measure kept under another string's name would break this).
    std::size_t pairs = 0;
    for (const auto& a : seen) {
        for (const auto& b : seen) {
            if (a.rect.height() == b.rect.height() && a.text.size() > b.text.size() + 1 &&
                a.rect.width() > a.rect.height() && b.rect.width() > b.rect.height()) {
                EXPECT_GT(a.rect.width(), b.rect.width())
                    << a.text.toStdString() << " / " << b.text.toStdString();
                ++pairs;
            }
        }
    }
    EXPECT_GT(pairs, 5u);
}

TEST(RawLogView, LeftAloneItDrawsNoMoreFrames) {
    const auto& sample = test::sampleRun("stations", 10.0);
    RawLogView view;
    view.setRun(sample.processed, sample.simulation.log);
    view.renderImage(QSize(800, 600));
    int frames = 0;
    QObject::connect(view.vtkWidget(), &VtkWidget::frameSwapped, [&frames] { ++frames; });
    const auto wait = [](int ms) {
        QElapsedTimer t;
        t.start();
        while (t.elapsed() < ms)
            QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    };
    wait(400);  // the frame after a new layout, if any
    frames = 0;
    wait(600);
    // The frame's own end asked for the next one: ~40 frames a second, for ever.
    EXPECT_LE(frames, 1) << "frames drawn with nothing changed";
}

}  // namespace
}  // namespace apsida::views
