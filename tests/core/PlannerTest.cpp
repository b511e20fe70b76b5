// The survey planner (core/planning): a station's predicted σ against the σ the processing states
// for the same station on simulated logs of a real tool; the gyro's Allan model against a
// simulated static record; the programme search.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "MessagePrint.h"
#include "core/base/Units.h"
#include "core/planning/ProgrammeSimulation.h"
#include "core/planning/StationPrediction.h"
#include "core/planning/SurveyPlanner.h"
#include "core/processing/Processing.h"

namespace apsida::core {
namespace {

using units::degToRad;

std::vector<SurveyStation> straightPlan(double incDeg, double azDeg) {
    return {{0.0, degToRad(incDeg), degToRad(azDeg)}, {1000.0, degToRad(incDeg), degToRad(azDeg)}};
}

struct Case {
    double inc, az, dwell;
};

class PredictedStation : public ::testing::TestWithParam<Case> {};

// The σ the planner predicts for a station is the σ processLog states for that station on a
// simulated log of the same programme (a tool drawn from the data sheet, its noise and all):
// within 10 %, at several inclinations, azimuths and dwells.
TEST_P(PredictedStation, AgreesWithProcessedLogWithinTenPercent) {
    const Case c = GetParam();
    const ToolModel tool = defaultToolModel();
    const double latitude = degToRad(60.0);
    const auto plan = straightPlan(c.inc, c.az);
    const StationProgramme programme{5, c.dwell};
    for (std::uint64_t seed : {11u, 12u}) {
        Result<Scenario> sc =
            pointProgrammeScenario(plan, {500.0}, programme, tool, latitude, seed);
        ASSERT_TRUE(sc) << sc.error();
        Result<Simulation> sim = sc->simulate();
        ASSERT_TRUE(sim) << sim.error();
        ProcessingSettings settings;
        settings.tool = tool;
        Result<ProcessedRun> run = processLog(sim->log, settings);
        ASSERT_TRUE(run) << run.error();
        ASSERT_EQ(run->run.point.stations.size(), 1u);
        const StationReport& st = run->run.point.stations.front();
        ASSERT_TRUE(st.ok && st.result) << st.reason;
        PredictionSettings ps;
        ps.firstFrameAngle = sim->truth.stations.front().frameAngle;
        ps.housingToolface = sim->truth.stations.front().frameToolface - ps.firstFrameAngle;
        Result<StationPrediction> p =
            predictStation({500.0, degToRad(c.inc), degToRad(c.az)}, programme, latitude, tool, ps);
        if (std::getenv("APSIDA_PLAN_DEBUG"))
            for (std::size_t k = 0; k < st.positions.size() && k < p->positions.size(); ++k)
                std::printf(
                    "pos %zu: var %.4g / %.4g  acc %.4g / %.4g  dur %.2f / %.2f  t %.2f / %.2f\n",
                    k, st.positions[k].rateVariance, p->positions[k].rateVariance,
                    st.positions[k].specificForceVariance.x(),
                    p->positions[k].specificForceVariance.x(), st.positions[k].duration,
                    p->positions[k].duration, st.positions[k].time, p->positions[k].time);
        ASSERT_TRUE(p) << p.error();
        ASSERT_TRUE(st.result->azimuthDefined);
        ASSERT_TRUE(p->result.azimuthDefined);
        const double processed = st.result->azimuth.sigma, predicted = p->result.azimuth.sigma;
        EXPECT_NEAR(predicted / processed, 1.0, 0.10)
            << "inc " << c.inc << " az " << c.az << " dwell " << c.dwell << ": predicted "
            << units::radToDeg(predicted) << " deg, processed " << units::radToDeg(processed);
        EXPECT_NEAR(p->result.inclination.sigma / st.result->inclination.sigma, 1.0, 0.10);
        EXPECT_EQ(p->result.formula, st.result->formula);
    }
}

// Before the run the housing's toolface is unknown: the prediction is the root mean square over
// toolfaces, and it agrees within 10 % with the root mean square of the σ the processing states
// over runs whose housing faces anywhere (12 simulated runs, a new tool each).
TEST_P(PredictedStation, WithoutTheToolfaceAgreesWithTheRunsRms) {
    const Case c = GetParam();
    const ToolModel tool = defaultToolModel();
    const double latitude = degToRad(60.0);
    const auto plan = straightPlan(c.inc, c.az);
    const StationProgramme programme{5, c.dwell};
    double sum = 0.0;
    int n = 0;
    for (std::uint64_t seed = 100; seed < 112; ++seed) {
        Result<Scenario> sc =
            pointProgrammeScenario(plan, {500.0}, programme, tool, latitude, seed);
        ASSERT_TRUE(sc) << sc.error();
        Result<Simulation> sim = sc->simulate();
        ASSERT_TRUE(sim) << sim.error();
        ProcessingSettings settings;
        settings.tool = tool;
        Result<ProcessedRun> run = processLog(sim->log, settings);
        ASSERT_TRUE(run) << run.error();
        const StationReport& st = run->run.point.stations.front();
        ASSERT_TRUE(st.ok && st.result && st.result->azimuthDefined);
        sum += st.result->azimuth.sigma * st.result->azimuth.sigma;
        ++n;
    }
    Result<StationPrediction> p =
        predictStation({500.0, degToRad(c.inc), degToRad(c.az)}, programme, latitude, tool);
    ASSERT_TRUE(p) << p.error();
    EXPECT_NEAR(p->sigmaAzimuthRms / std::sqrt(sum / n), 1.0, 0.10)
        << "inc " << c.inc << " az " << c.az << " dwell " << c.dwell;
    EXPECT_NEAR(p->result.azimuth.sigma / p->sigmaAzimuthRms, 1.0, 0.10);
    EXPECT_GE(p->sigmaAzimuthMax, p->sigmaAzimuthRms);
}

INSTANTIATE_TEST_SUITE_P(Stations, PredictedStation,
                         ::testing::Values(Case{5, 40, 40}, Case{30, 120, 40}, Case{60, 200, 20},
                                           Case{60, 300, 90}, Case{80, 15, 40}, Case{45, 75, 60}));

TEST(PredictedStation, LongerDwellLowersTheSigma) {
    const ToolModel tool = defaultToolModel();
    const SurveyStation at{500.0, degToRad(30.0), degToRad(45.0)};
    auto a = predictStation(at, {5, 20.0}, degToRad(60.0), tool);
    auto b = predictStation(at, {5, 120.0}, degToRad(60.0), tool);
    ASSERT_TRUE(a && b);
    EXPECT_LT(b->result.azimuth.sigma, 0.7 * a->result.azimuth.sigma);
}

TEST(PredictedStation, NearHorizontalEastIsQuadrantWeak) {
    const ToolModel tool = defaultToolModel();
    auto p =
        predictStation({500.0, degToRad(88.0), degToRad(89.0)}, {5, 40.0}, degToRad(60.0), tool);
    ASSERT_TRUE(p);
    EXPECT_TRUE(p->quadrantWeak);
    auto q =
        predictStation({500.0, degToRad(30.0), degToRad(10.0)}, {5, 40.0}, degToRad(60.0), tool);
    ASSERT_TRUE(q);
    EXPECT_FALSE(q->quadrantWeak);
}

TEST(PredictedStation, TooShortADwellIsAnError) {
    auto p =
        predictStation({500.0, degToRad(30.0), 0.0}, {5, 5.0}, degToRad(60.0), defaultToolModel());
    EXPECT_FALSE(p);
    auto q =
        predictStation({500.0, degToRad(30.0), 0.0}, {3, 40.0}, degToRad(60.0), defaultToolModel());
    EXPECT_FALSE(q);
}

TEST(GyroAllan, PeakOfTheGaussMarkovAlone) {
    // conventions §8: the Allan deviation of a Gauss–Markov bias peaks at about 0.62 σ near 1.9 τ.
    GyroDataSheet g;
    g.angleRandomWalk = 0.0;
    g.instabilitySigma = 1.0;
    g.instabilityTime = 100.0;
    double best = 0.0, at = 0.0;
    for (double tau = 10.0; tau < 1000.0; tau += 1.0)
        if (gyroAllanDeviation(g, tau) > best) {
            best = gyroAllanDeviation(g, tau);
            at = tau;
        }
    EXPECT_NEAR(best, 0.62, 0.01);
    EXPECT_NEAR(at / 100.0, 1.9, 0.1);
    // Angle random walk alone: N/√τ.
    GyroDataSheet w;
    w.instabilitySigma = 0.0;
    EXPECT_NEAR(gyroAllanDeviation(w, 100.0), w.angleRandomWalk / 10.0, 1e-15);
}

TEST(SurveyPlanner, LooseToleranceTakesTheCheapestProgramme) {
    const ToolModel tool = defaultToolModel();
    PlanSettings s;
    s.latitude = degToRad(60.0);
    s.toleranceHorizontal = 1000.0;
    const auto plan = straightPlan(20.0, 45.0);
    Result<SurveyPlan> p = planSurvey(plan, tool, s);
    ASSERT_TRUE(p) << p.error();
    EXPECT_TRUE(p->meets);
    EXPECT_EQ(p->spacing, 500.0);
    EXPECT_EQ(p->programme.stops.front().programme.dwell, tool.limits.minDwell);
    EXPECT_EQ(p->programme.stops.size(), 3u);  // 0, 500, 1000
    EXPECT_EQ(p->programme.stops.front().note, StopNote::Initial);
    EXPECT_EQ(p->programme.stops.back().note, StopNote::Closing);
    EXPECT_EQ(p->programme.binding, Binding::Horizontal);
}

TEST(SurveyPlanner, TighterToleranceCostsMoreAndTheCheaperNotchFails) {
    const ToolModel tool = defaultToolModel();
    PlanSettings s;
    s.latitude = degToRad(60.0);
    const std::vector<SurveyStation> plan = {{0.0, degToRad(1.0), 0.0},
                                             {300.0, degToRad(10.0), degToRad(40.0)},
                                             {1500.0, degToRad(50.0), degToRad(60.0)},
                                             {2500.0, degToRad(60.0), degToRad(70.0)}};
    s.toleranceHorizontal = 1000.0;
    Result<SurveyPlan> loose = planSurvey(plan, tool, s);
    ASSERT_TRUE(loose);
    // A tolerance between the cheapest programme's prediction and a tenth of it.
    s.toleranceHorizontal = 0.5 * loose->programme.horizontal95;
    Result<SurveyPlan> tight = planSurvey(plan, tool, s);
    ASSERT_TRUE(tight) << tight.error();
    ASSERT_TRUE(tight->meets);
    EXPECT_LE(tight->programme.horizontal95, *s.toleranceHorizontal);
    EXPECT_GT(tight->programme.rigTime, loose->programme.rigTime);
    if (tight->shorterDwell) {
        EXPECT_GT(tight->shorterDwell->horizontal95, *s.toleranceHorizontal);
    }
    if (tight->fewerStations) {
        EXPECT_GT(tight->fewerStations->horizontal95, *s.toleranceHorizontal);
    }
    EXPECT_TRUE(tight->shorterDwell || tight->fewerStations);
}

TEST(SurveyPlanner, ImpossibleToleranceNamesTheLimit) {
    const ToolModel tool = defaultToolModel();
    PlanSettings s;
    s.latitude = degToRad(60.0);
    s.toleranceHorizontal = 0.01;
    Result<SurveyPlan> p = planSurvey(straightPlan(40.0, 100.0), tool, s);
    ASSERT_TRUE(p);
    EXPECT_FALSE(p->meets);
    EXPECT_NE(p->limit, Limit::None);
    EXPECT_GT(p->programme.ratio, 1.0);
}

TEST(SurveyPlanner, MethodErrorOfSparseStationsOnACurvedWell) {
    // A build from 0° to 60° over 600 m: minimum curvature through two stations misses the path.
    const std::vector<SurveyStation> plan = {{0.0, 0.0, 0.0},
                                             {200.0, degToRad(5.0), degToRad(30.0)},
                                             {800.0, degToRad(60.0), degToRad(30.0)},
                                             {1200.0, degToRad(60.0), degToRad(30.0)}};
    PlanSettings s;
    s.latitude = degToRad(60.0);
    auto sparse = evaluatePointProgramme(plan, {0.0, 1200.0}, {5, 40.0}, defaultToolModel(), s);
    auto dense = evaluatePointProgramme(plan, stationDepths(0.0, 1200.0, 30.0), {5, 40.0},
                                        defaultToolModel(), s);
    ASSERT_TRUE(sparse && dense);
    EXPECT_GT(sparse->methodError.head<2>().norm(), 20.0);
    EXPECT_LT(dense->methodError.head<2>().norm(), 0.5);
}

TEST(SurveyPlanner, StationDepths) {
    EXPECT_EQ(stationDepths(10.0, 690.0, 300.0), (std::vector<double>{10.0, 310.0, 610.0, 690.0}));
    EXPECT_EQ(stationDepths(0.0, 100.0, 90.0), (std::vector<double>{0.0, 100.0}));
}

}  // namespace
}  // namespace apsida::core
