// The in-run / out-run comparison's expected band (core::expectComparison, RunComparison.h) on a
// pair the simulator surveyed in and out with one tool (scenario `inout`): every compared depth
// gets its σ of out − in, most differences lie inside ±2σ, and the sources both passes share (the
// tool's constants, the bottom station) are counted once — the band is narrower than the two
// points' σ added as if independent. The coverage over many tools is apsida_coverage inout
// (tests/accuracy; docs/ACCURACY.md).

#include <gtest/gtest.h>

#include <random>

#include <cmath>

#include "core/processing/Processing.h"
#include "core/processing/RunUncertainty.h"
#include "core/simulation/SimulationScenarios.h"

namespace apsida::core {
namespace {

const ProcessedRun& inOutRun() {
    static const ProcessedRun run = [] {
        ScenarioSettings s = scenarioSettings("inout").value();
        s.seed = 11;
        const Simulation sim = makeScenario("inout", s).value().simulate().value();
        return processLog(sim.log, ProcessingSettings()).value();
    }();
    return run;
}

TEST(ComparisonBudget, EveryDepthOfAnInOutPairHasItsBand) {
    const ProcessedRun& r = inOutRun();
    ASSERT_GE(r.comparison.size(), 60U);
    std::size_t inside = 0, continuous = 0;
    for (const ComparisonRow& row : r.comparison) {
        ASSERT_TRUE(row.expectedStated) << row.measuredDepth;
        EXPECT_GT(row.azimuthDifferenceSigma, 0.0) << row.measuredDepth;
        EXPECT_GT(row.inclinationDifferenceSigma, 0.0) << row.measuredDepth;
        EXPECT_LT(row.azimuthDifferenceSigma, 2.0 * units::kDegree) << row.measuredDepth;
        EXPECT_EQ(row.withinExpected,
                  std::abs(row.azimuthDifference) <= 2.0 * row.azimuthDifferenceSigma &&
                      std::abs(row.inclinationDifference) <= 2.0 * row.inclinationDifferenceSigma);
        EXPECT_NE(row.timeIn, row.timeOut);
        inside += std::abs(row.azimuthDifference) <= 2.0 * row.azimuthDifferenceSigma ? 1 : 0;
        continuous += row.kind == ComparisonRow::Kind::Continuous ? 1 : 0;
    }
    EXPECT_GE(continuous, 60U);
    // One pair's rows are strongly correlated (one tool, the same stations): loosely most inside.
    EXPECT_GE(static_cast<double>(inside), 0.6 * static_cast<double>(r.comparison.size()));
}

TEST(ComparisonBudget, SharedSourcesCountOnce) {
    const ProcessedRun& r = inOutRun();
    // The two points of each row in the budget, and each point's whole σ.
    std::vector<SurveyPoint> points;
    for (const ComparisonRow& row : r.comparison)
        for (int pass = 0; pass < 2; ++pass) {
            SurveyPoint p;
            p.station = {row.measuredDepth, pass == 0 ? row.inclinationIn : row.inclinationOut,
                         pass == 0 ? row.azimuthIn : row.azimuthOut};
            p.time = pass == 0 ? row.timeIn : row.timeOut;
            p.source = row.kind == ComparisonRow::Kind::Continuous ? SurveySource::Continuous
                                                                   : SurveySource::Station;
            points.push_back(p);
        }
    const auto budget = oneAxisBudgetAtPoints(r.run, defaultToolModel(), points);
    ASSERT_TRUE(budget.ok()) << budget.error();
    const std::vector<PointSigma> sigma = pointSigmas(*budget);
    std::size_t narrower = 0, n = 0;
    for (std::size_t k = 0; k < r.comparison.size(); ++k) {
        const ComparisonRow& row = r.comparison[k];
        if (row.kind != ComparisonRow::Kind::Continuous)
            continue;
        const double in = sigma[2 * k].azimuth, out = sigma[2 * k + 1].azimuth;
        const double independent = std::hypot(in, out);
        ++n;
        narrower += row.azimuthDifferenceSigma < independent ? 1 : 0;
        // Never wider than the two σ added with full anticorrelation.
        EXPECT_LE(row.azimuthDifferenceSigma, in + out + 1e-12) << row.measuredDepth;
    }
    ASSERT_GT(n, 0U);
    EXPECT_GE(static_cast<double>(narrower), 0.9 * static_cast<double>(n));
}

TEST(ComparisonBudget, TheInOutScenarioHasOneTruthRowPerDepth) {
    // The path truth is the well's: the pass back over the same depths adds no row, so the truth
    // file's MD increases (io's reader refuses MD going back).
    const Simulation sim = scenarioByName("inout").value().simulate().value();
    const auto& path = sim.truth.path;
    ASSERT_EQ(path.size(), 68U);  // 10, 20, …, 680 m
    for (std::size_t i = 1; i < path.size(); ++i)
        EXPECT_GT(path[i].measuredDepth, path[i - 1].measuredDepth);
    EXPECT_EQ(sim.truth.stations.size(), 3U);  // top, bottom, top again
}

TEST(ComparisonBudget, NoiseOfTheAccelerometersFromTheLog) {
    RawSamples s;
    // Alternating ±a: every first difference is 2a; a white noise's median |Δ| / (0.6745 √2) = σ.
    for (int i = 0; i < 1000; ++i) {
        s.time.push_back(0.1 * i);
        s.accelX.push_back(i % 2 == 0 ? 1e-3 : -1e-3);
        s.accelY.push_back(0.0);
    }
    // Half the differences 2e-3 (x), half 0 (y): the median between them.
    const double n = accelerometerNoiseOf(s);
    EXPECT_GE(n, 0.0);
    EXPECT_LE(n, 2e-3 / (0.6744897501960817 * std::sqrt(2.0)) + 1e-12);
    s.accelY = s.accelX;
    EXPECT_NEAR(accelerometerNoiseOf(s), 2e-3 / (0.6744897501960817 * std::sqrt(2.0)), 1e-12);
    EXPECT_EQ(accelerometerNoiseOf(RawSamples{}), 0.0);
}

// A long log (more samples than the estimator strides over): white noise of σ 1 mg comes back
// within 1.5 %, read from a strided subset rather than a copy of every difference.
TEST(ComparisonBudget, NoiseOfALongLogFromAStridedSubset) {
    RawSamples s;
    std::mt19937_64 rng(5);
    std::normal_distribution<double> g(0.0, 1e-3);
    constexpr int n = 1200000;
    for (int i = 0; i < n; ++i) {
        s.time.push_back(0.01 * i);
        s.accelX.push_back(g(rng));
        s.accelY.push_back(g(rng));
    }
    EXPECT_NEAR(accelerometerNoiseOf(s), 1e-3, 1.5e-5);
}

}  // namespace
}  // namespace apsida::core
