// A whole run through processRun: the paper's 690 m well surveyed in (initial station at 10 m,
// continuous to 680 m, closing station) and out again (continuous back to 10 m, a station there),
// by the project's simulator. The two passes are compared at the depths both reached with the
// trade's acceptance (ΔInc ≤ 0.23°, ΔAz ≤ 1.0° above 10°, 5.0° below); the survey keeps the
// in-run. Plus the comparison's and the run QC's rules on hand-made data.

#include <gtest/gtest.h>

#include <cmath>

#include "MessagePrint.h"
#include "core/processing/RunComparison.h"
#include "core/processing/RunQc.h"
#include "core/processing/RunSurvey.h"
#include "core/simulation/SimulationScenarios.h"

namespace apsida::core {
namespace {

constexpr double kDeg = units::kDegree;

Simulation inAndOut(std::uint64_t seed) {
    ScenarioSettings s = scenarioSettings("bystrinskoye").value();
    s.seed = seed;
    s.sampleRate = 20.0;
    Scenario sc = makeScenario("bystrinskoye", s).value();
    ContinuousSpan back;
    back.toDepth = 10.0;
    back.speed = s.runSpeed;
    sc.setup.programme.emplace_back(back);
    PointStation top;
    top.measuredDepth = 10.0;
    top.dwell = s.dwell;
    sc.setup.programme.emplace_back(top);
    return sc.simulate().value();
}

TEST(RunSurvey, InRunAndOutRunOfThePapersWell) {
    const Simulation sim = inAndOut(3);
    const auto run = processRun(sim.log, {});
    ASSERT_TRUE(run.ok()) << run.error();
    ASSERT_EQ(run->point.stations.size(), 3U);
    for (const auto& st : run->point.stations)
        EXPECT_TRUE(st.ok) << st.reason;
    ASSERT_EQ(run->continuous.size(), 2U);
    EXPECT_TRUE(run->continuous[0].solved) << run->continuous[0].reason;
    EXPECT_TRUE(run->continuous[1].solved) << run->continuous[1].reason;
    EXPECT_TRUE(run->continuous[0].result->downward);
    EXPECT_FALSE(run->continuous[1].result->downward);
    EXPECT_TRUE(run->continuous[1].result->closure.closed);
    EXPECT_TRUE(run->surveyDownward);

    // The survey: increasing MD, stations at both ends, continuous points between.
    ASSERT_GE(run->survey.size(), 60U);
    for (std::size_t i = 1; i < run->survey.size(); ++i)
        EXPECT_GT(run->survey[i].station.measuredDepth, run->survey[i - 1].station.measuredDepth);
    EXPECT_EQ(run->survey.front().source, SurveySource::Station);
    EXPECT_EQ(run->survey.back().source, SurveySource::Station);

    const auto rows = compareInRunOutRun(*run);
    ASSERT_GE(rows.size(), 60U);
    std::size_t accepted = 0;
    for (const ComparisonRow& r : rows) {
        accepted += r.accepted ? 1 : 0;
        EXPECT_LT(std::abs(r.inclinationDifference), 0.23 * kDeg) << r.measuredDepth;
    }
    // The two passes close on the same stations, so they agree within the stations' σ.
    EXPECT_GE(static_cast<double>(accepted), 0.9 * static_cast<double>(rows.size()));
    // And the repeated station at 10 m appears as a station pair.
    EXPECT_TRUE(std::any_of(rows.begin(), rows.end(), [](const ComparisonRow& r) {
        return r.kind == ComparisonRow::Kind::Station && std::abs(r.measuredDepth - 10.0) < 0.1;
    }));
}

TEST(RunComparison, AcceptanceDependsOnInclination) {
    RunSurvey run;
    ContinuousResult down, up;
    down.downward = true;
    up.downward = false;
    const double incs[] = {5.0, 30.0};
    for (int k = 0; k < 2; ++k) {
        ContinuousPoint p;
        p.measuredDepth = 100.0 + 10.0 * k;
        p.inclination = incs[k] * kDeg;
        p.azimuth = 100.0 * kDeg;
        down.points.push_back(p);
        p.azimuth = 103.0 * kDeg;  // 3° apart: accepted below 10°, refused above
        p.inclination += 0.1 * kDeg;
        up.points.push_back(p);
    }
    ContinuousSpanReport a, b;
    a.solved = b.solved = true;
    a.result = down;
    b.result = up;
    run.continuous = {a, b};
    const auto rows = compareInRunOutRun(run);
    ASSERT_EQ(rows.size(), 2U);
    EXPECT_TRUE(rows[0].accepted);
    EXPECT_FALSE(rows[1].accepted);
    EXPECT_NEAR(rows[1].azimuthDifference, 3.0 * kDeg, 1e-12);
    EXPECT_NEAR(rows[1].inclinationDifference, 0.1 * kDeg, 1e-12);
    EXPECT_NEAR(rows[0].azimuthTolerance, 5.0 * kDeg, 1e-12);
}

RawSamples pass(double from, double to, double seconds) {
    RawSamples s;
    for (int i = 0; i <= static_cast<int>(seconds * 10); ++i) {
        const double t = i / 10.0;
        s.time.push_back(t);
        s.depth.push_back(from + (to - from) * t / seconds);
        s.gyroRate.push_back(0.0);
        s.accelX.push_back(0.0);
        s.accelY.push_back(0.0);
        s.accelZ.push_back(1.0);
        s.frameAngle.push_back(0.0);
        s.temperature.push_back(20.0 + 0.01 * (s.depth.back() - from));
    }
    return s;
}

Segmentation oneSpan(const RawSamples& s) {
    Segmentation seg;
    seg.moving.push_back(
        {0, s.size(), s.depth.front(), s.depth.back(), s.time.front(), s.time.back()});
    return seg;
}

TEST(RunQc, CleanPassHasNoFlags) {
    const RawSamples s = pass(0.0, 500.0, 500.0);
    EXPECT_TRUE(checkRun(s, oneSpan(s)).flags.empty());
}

TEST(RunQc, DepthSpikeReversalAndTemperature) {
    RawSamples s = pass(0.0, 500.0, 500.0);
    s.depth[1000] += 25.0;  // a spike
    // The cable goes back 0.5 m over 5 s, then the pass goes on from there.
    const double offset = s.depth[3050] - (s.depth[2999] - 0.5);
    for (std::size_t i = 3000; i < 3050; ++i)
        s.depth[i] = s.depth[2999] - 0.01 * static_cast<double>(i - 2999);
    for (std::size_t i = 3050; i < s.size(); ++i)
        s.depth[i] -= offset;
    for (std::size_t i = 4000; i < 4500; ++i)
        s.temperature[i] -= 2.0;  // cooler while running in
    const RunQc qc = checkRun(s, oneSpan(s));
    EXPECT_EQ(qc.depthSpikes, 1U);
    ASSERT_EQ(qc.flags.size(), 3U);
    ASSERT_EQ(qc.flags[0].kind, MessageKind::DepthReversal) << qc.flags[0];
    EXPECT_NEAR(qc.flags[0].value(1), 0.5, 0.005);  // goes back by 0.5 m
    EXPECT_EQ(qc.flags[1].kind, MessageKind::TemperatureReversal) << qc.flags[1];
    EXPECT_EQ(qc.flags[2], Message(MessageKind::DepthSpikes, {1.0}));
}

}  // namespace
}  // namespace apsida::core
