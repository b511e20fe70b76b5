// AzimuthErrorView under Xvfb. `bystrinskoye` at 25 Hz (a continuous run between two stations)
// draws the orange σ envelope and the station markers; `stations` at 10 Hz with two comparison
// rows added by hand (one inside its expected band, one outside) draws the green band and a red
// point; an in-run / out-run pair (scenario `inout`) draws every row's expected band.
// Images: <build>/view-images/azimuth-error-*.png.

#include <gtest/gtest.h>

#include <QApplication>
#include <QMouseEvent>
#include <QSignalSpy>

#include "ViewTestSupport.h"
#include "core/base/Units.h"
#include "io/TruthTable.h"
#include "tests/support/MouseClick.h"
#include "views/AzimuthErrorView.h"
#include "views/VtkWidget.h"

#include <cmath>
#include <filesystem>
#include <fstream>

namespace apsida::views {
namespace {

bool orange(QRgb c) {
    return qRed(c) > 200 && qGreen(c) > 150 && qGreen(c) < 225 && qBlue(c) < 180 &&
           qRed(c) > qBlue(c) + 50;
}
bool markerBlueOrPurpleOrGreen(QRgb c) {
    const int hi = std::max({qRed(c), qGreen(c), qBlue(c)});
    const int lo = std::min({qRed(c), qGreen(c), qBlue(c)});
    return hi - lo > 90 && qRed(c) < 170;
}
bool red(QRgb c) {
    return qRed(c) > 180 && qGreen(c) < 80 && qBlue(c) < 80;
}

TEST(AzimuthErrorView, ContinuousEnvelopeAndStations) {
    const auto& sample = test::sampleRun("bystrinskoye", 25.0);
    AzimuthErrorView view;
    view.setRun(sample.processed, sample.simulation.log);
    EXPECT_GT(view.counts().continuousPoints, 10);
    EXPECT_GE(view.counts().sin + view.counts().tg + view.counts().ml + view.counts().vertical, 2);
    const QImage image = view.renderImage(QSize(900, 650));
    test::savePng(image, "azimuth-error-continuous");
    EXPECT_GT(test::countPixels(image, orange), 500) << "no sigma envelope";
    EXPECT_GT(test::countPixels(image, markerBlueOrPurpleOrGreen), 30) << "no station markers";
}

TEST(AzimuthErrorView, DifferencesWithTheirExpectedBand) {
    core::ProcessedRun run = test::sampleRun("stations", 10.0).processed;
    core::ComparisonRow inside, outside;
    inside.measuredDepth = 800.0;
    inside.azimuthTolerance = core::units::degToRad(1.0);
    inside.azimuthDifference = core::units::degToRad(0.4);
    inside.accepted = true;
    inside.expectedStated = true;
    inside.azimuthDifferenceSigma = core::units::degToRad(0.5);  // band ±1°
    outside = inside;
    outside.measuredDepth = 1600.0;
    outside.azimuthDifference = core::units::degToRad(-1.6);
    outside.accepted = false;
    run.comparison = {inside, outside};
    AzimuthErrorView view;
    view.setRun(run, test::sampleRun("stations", 10.0).simulation.log);
    EXPECT_EQ(view.counts().comparisonRows, 2);
    EXPECT_EQ(view.counts().expectedRows, 2);
    EXPECT_EQ(view.counts().insideExpected, 1);
    const QImage image = view.renderImage(QSize(900, 650));
    test::savePng(image, "azimuth-error-comparison");
    EXPECT_GT(test::countPixels(image, red), 20) << "no out-of-band point";
    const auto bandGreen = [](QRgb c) {
        return qGreen(c) > 200 && qRed(c) > 170 && qRed(c) < 215 && qBlue(c) < qGreen(c) - 15;
    };
    EXPECT_GT(test::countPixels(image, bandGreen), 5000) << "no expected band";
    EXPECT_GT(test::countPixels(image, markerBlueOrPurpleOrGreen), 30);
}

// With the simulator's truth (written as `simulate` writes it beside its log, read back as the
// desktop reads it): every survey point with an azimuth has its actual error, inside a few σ of
// zero, drawn as blue diamonds in the blue ±σ band; without it the bottom chart is not shown.
TEST(AzimuthErrorView, ErrorsAgainstTheTruthInTheirSigmaBand) {
    const auto& sample = test::sampleRun("stations", 10.0);
    const std::filesystem::path path =
        std::filesystem::temp_directory_path() / "apsida-view-truth.truth.csv";
    std::ofstream(path) << io::truthCsv(sample.simulation.truth);
    const std::vector<io::TruthPoint> truth = io::readTruthTable(path.string());
    ASSERT_GE(truth.size(), 10U);
    int expected = 0;
    for (const core::SurveyPoint& p : sample.processed.run.survey) {
        if (!p.azimuthDefined || p.station.measuredDepth < truth.front().measuredDepth - 0.5 ||
            p.station.measuredDepth > truth.back().measuredDepth + 0.5)
            continue;
        // The nearest truth row (the stations' truth is at the stations' depths).
        const io::TruthPoint* t = &truth.front();
        for (const io::TruthPoint& q : truth)
            if (std::abs(q.measuredDepth - p.station.measuredDepth) <
                std::abs(t->measuredDepth - p.station.measuredDepth))
                t = &q;
        if (t->inclination < core::units::degToRad(0.5))
            continue;
        ++expected;
        const double error = core::units::wrapPi(p.station.azimuth - t->azimuth);
        EXPECT_LT(std::abs(error), 4.0 * p.azimuthSigma + 1e-9) << p.station.measuredDepth;
    }
    ASSERT_GT(expected, 5);
    AzimuthErrorView view;
    view.setTruth(truth);
    view.setRun(sample.processed, sample.simulation.log);
    EXPECT_EQ(view.counts().truthRows, expected);
    const QImage image = view.renderImage(QSize(900, 650));
    test::savePng(image, "azimuth-error-truth");
    const auto diamondBlue = [](QRgb c) {
        return qBlue(c) > 130 && qRed(c) < 60 && qGreen(c) < 90;
    };
    EXPECT_GT(test::countPixels(image, diamondBlue), 30) << "no error markers";
    const auto bandBlue = [](QRgb c) {
        return qBlue(c) > 220 && qRed(c) > 150 && qRed(c) < 225 && qGreen(c) > 180 &&
               qGreen(c) < 235;
    };
    EXPECT_GT(test::countPixels(image, bandBlue), 500) << "no sigma band";

    AzimuthErrorView without;
    without.setRun(sample.processed, sample.simulation.log);
    EXPECT_EQ(without.counts().truthRows, 0);
}

TEST(AzimuthErrorView, InRunOutRunPairHasItsExpectedBand) {
    const auto& pair = test::sampleRun("inout", 10.0);
    AzimuthErrorView view;
    view.setRun(pair.processed, pair.simulation.log);
    int inside = 0;
    for (const core::ComparisonRow& r : pair.processed.comparison)
        inside += std::abs(r.azimuthDifference) <= 2.0 * r.azimuthDifferenceSigma ? 1 : 0;
    EXPECT_GT(view.counts().comparisonRows, 60);
    EXPECT_EQ(view.counts().expectedRows, view.counts().comparisonRows);
    EXPECT_EQ(view.counts().insideExpected, inside);
    const QImage image = view.renderImage(QSize(900, 650));
    test::savePng(image, "azimuth-error-inout");
    const auto bandGreen = [](QRgb c) {
        return qGreen(c) > 200 && qRed(c) > 170 && qRed(c) < 215 && qBlue(c) < qGreen(c) - 15;
    };
    EXPECT_GT(test::countPixels(image, bandGreen), 3000) << "no expected band";
}

/// The selection's amber (255, 191, 0), nothing else the view draws.
bool selectedAmber(QRgb c) {
    return qRed(c) > 235 && qGreen(c) > 165 && qGreen(c) < 215 && qBlue(c) < 60;
}

using apsida::test::click;

// A station selected is drawn as an amber diamond on its own σ marker (and nowhere else); the
// tooltip there names it with its MD and σ; a click on it picks it; the selection outlives a new
// run and moves no axis; a continuous point selected by its MD is drawn too.
TEST(AzimuthErrorView, TheSelectionIsDrawnToldAndPicked) {
    const auto& sample = test::sampleRun("stations", 10.0);
    AzimuthErrorView view;
    view.setRun(sample.processed, sample.simulation.log);
    const auto points = view.scene().stationPoints();
    ASSERT_GE(points.size(), 4U);
    const AzimuthErrorScene::StationPoint p = points[2];
    const QSize size(900, 650);
    EXPECT_EQ(test::countPixels(view.renderImage(size), selectedAmber), 0);
    const QPointF at = view.stationPosition(p.station);
    ASSERT_GE(at.x(), 0.0);

    Highlight h;
    h.station = p.station;
    view.setHighlight(h);
    EXPECT_TRUE(view.highlightShown());
    const QImage image = view.renderImage(size).convertToFormat(QImage::Format_RGB32);
    test::savePng(image, "azimuth-error-selected");
    EXPECT_LT(QLineF(view.stationPosition(p.station), at).length(), 0.5) << "an axis moved";
    int near = 0, far = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            if (selectedAmber(image.pixel(x, y)))
                ++(QLineF(QPointF(x, y), at).length() < 14.0 ? near : far);
    EXPECT_GT(near, 40) << "no diamond on the station's marker";
    EXPECT_EQ(far, 0) << "amber elsewhere";

    const QString tip = view.toolTipAt(at.toPoint());
    EXPECT_TRUE(tip.startsWith(QStringLiteral("Station %1\n").arg(p.station + 1)))
        << tip.toStdString();
    EXPECT_TRUE(tip.contains(QStringLiteral("MD %1 m").arg(p.measuredDepth, 0, 'f', 2)))
        << tip.toStdString();
    EXPECT_TRUE(tip.contains(QStringLiteral("azimuth σ %1°").arg(p.sigma, 0, 'f', 3)))
        << tip.toStdString();
    EXPECT_TRUE(view.toolTipAt(QPoint(3, 3)).isEmpty()) << "nothing in the corner";

    QSignalSpy picked(&view, &RunView::stationPicked);
    const AzimuthErrorScene::StationPoint other = points[3];
    click(view.vtkWidget(), view.stationPosition(other.station));
    ASSERT_EQ(picked.count(), 1);
    EXPECT_EQ(picked.takeFirst().at(0).toInt(), other.station);
    click(view.vtkWidget(), QPointF(3, 3));
    EXPECT_EQ(picked.count(), 0) << "a click on nothing picks nothing";

    view.setRun(sample.processed, sample.simulation.log);
    EXPECT_TRUE(view.highlightShown()) << "the selection outlives the rebuild";
    view.setHighlight(Highlight{});
    EXPECT_FALSE(view.highlightShown());
    EXPECT_EQ(test::countPixels(view.renderImage(size), selectedAmber), 0);

    // A continuous point by its MD: the diamond on the envelope's edge there.
    const auto& continuous = test::sampleRun("bystrinskoye", 25.0);
    AzimuthErrorView envelope;
    envelope.setRun(continuous.processed, continuous.simulation.log);
    const auto& cps = envelope.scene().continuousPoints();
    ASSERT_GT(cps.size(), 10U);
    Highlight point;
    point.measuredDepth = cps[cps.size() / 2].measuredDepth;
    envelope.setHighlight(point);
    EXPECT_TRUE(envelope.highlightShown());
    EXPECT_GT(test::countPixels(envelope.renderImage(size), selectedAmber), 40);
    EXPECT_TRUE(envelope.toolTipAt(QPoint(3, 3)).isEmpty());
}

// A zoom changes nothing of what a range shows: after forty zooms back and forth the bands (the σ
// envelope between spans, the comparisons' expected bands) draw what they drew first, no darker
// (vtkPlotArea 9.1 drew each masked segment once more after every axis move).
TEST(AzimuthErrorView, ZoomingBackAndForthDrawsTheSameBands) {
    const auto& sample = test::sampleRun("inout", 10.0);
    AzimuthErrorView view;
    view.setRun(sample.processed, sample.simulation.log);
    const double top = sample.processed.trajectory.front().station.measuredDepth;
    const double td = sample.processed.trajectory.back().station.measuredDepth;
    view.setMdRange(top, td);
    const QImage first = view.renderImage(QSize(900, 650));
    for (int i = 0; i < 40; ++i) {
        view.setMdRange(top + (td - top) * 0.3, top + (td - top) * (0.5 + 0.01 * i));
        view.renderImage(QSize(900, 650));
        view.setMdRange(top, td);
        view.renderImage(QSize(900, 650));
    }
    const QImage again = view.renderImage(QSize(900, 650));
    test::savePng(again, "azimuth-error-after-zooms");
    EXPECT_GT(test::countPixels(first, orange), 500);
    EXPECT_TRUE(again == first) << "the bands changed with the zooms";
}

}  // namespace
}  // namespace apsida::views
