// The survey planner (core/planning): a station's predicted σ against the σ the processing states
// for the same station on simulated logs of a real tool; the gyro's Allan model against a
// simulated static record; the programme search.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <vector>

#include "MessagePrint.h"
#include "core/base/Units.h"
#include "core/planning/ProgrammeSimulation.h"
#include "core/planning/StationPrediction.h"
#include "core/planning/SurveyPlanner.h"
#include "core/processing/Processing.h"
#include "core/processing/RunUncertainty.h"
#include "core/simulation/WellProfile.h"

namespace apsida::core {
namespace {

using units::degToRad;

std::vector<SurveyStation> straightPlan(double incDeg, double azDeg) {
    return {{0.0, degToRad(incDeg), degToRad(azDeg)}, {1000.0, degToRad(incDeg), degToRad(azDeg)}};
}

struct Case {
    double inc, az, dwell;
    int positions = 5;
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
    const StationProgramme programme{c.positions, c.dwell};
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
    const StationProgramme programme{c.positions, c.dwell};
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
// More positions than the paper's five (the planner's choice of K, issue 16): the frame turns by
// 360° / (K − 1) and ends back at its first angle, one station each in the processed log.
INSTANTIATE_TEST_SUITE_P(MorePositions, PredictedStation,
                         ::testing::Values(Case{30, 120, 40, 6}, Case{30, 120, 40, 7},
                                           Case{60, 200, 20, 9}, Case{80, 15, 30, 11}));

TEST(PredictedStation, PositionsSpreadOverTheCircleAndBackAtTheFirst) {
    EXPECT_NEAR((StationProgramme{5, 40.0}.positionStep()), degToRad(90.0), 1e-12);
    EXPECT_NEAR((StationProgramme{7, 40.0}.positionStep()), degToRad(60.0), 1e-12);
    EXPECT_NEAR((StationProgramme{4, 40.0}.positionStep()), degToRad(120.0), 1e-12);
    SegmentationSettings seg;
    EXPECT_EQ(maximumPositions(seg), 11);  // 36° apart: 30° and the 5° a frame may miss by
    seg.minimumSeparation = degToRad(40.0);
    EXPECT_EQ(maximumPositions(seg), 9);
    const ToolModel tool = defaultToolModel();
    for (int k : {5, 7, 9}) {
        Result<StationPrediction> p = predictStation({500.0, degToRad(30.0), degToRad(120.0)},
                                                     {k, 40.0}, degToRad(60.0), tool);
        ASSERT_TRUE(p) << p.error();
        ASSERT_EQ(p->positions.size(), static_cast<std::size_t>(k));
        EXPECT_NEAR(units::wrapPi(p->positions.back().frameAngle - p->positions.front().frameAngle),
                    0.0, 1e-9);
        EXPECT_NEAR(units::wrapPi(p->positions[1].frameAngle - p->positions[0].frameAngle),
                    units::wrapPi(degToRad(360.0 / (k - 1))), 1e-9);
    }
    // Past 11 the turns could come nearer than the segmenter's 30°: refused.
    EXPECT_FALSE(
        predictStation({500.0, degToRad(30.0), degToRad(120.0)}, {12, 40.0}, degToRad(60.0), tool));
}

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
    if (tight->cheaperStation) {
        EXPECT_GT(tight->cheaperStation->horizontal95, *s.toleranceHorizontal);
    }
    if (tight->fewerStations) {
        EXPECT_GT(tight->fewerStations->horizontal95, *s.toleranceHorizontal);
    }
    EXPECT_TRUE(tight->cheaperStation || tight->fewerStations);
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

/// An evaluation with only what the chances read: the 95 % plan ellipse at TD (semi-axes [m],
/// major axis azimuth [deg]), the TVD half-width and minimum curvature's error (N, E, TVD).
ProgrammeEvaluation evaluationWith(double major, double minor, double orientationDeg, double tvd95,
                                   Eigen::Vector3d method) {
    ProgrammeEvaluation e;
    PredictedPoint td;
    td.accuracy.horizontal = {major, minor, degToRad(orientationDeg)};
    td.accuracy.vertical95 = tvd95;
    e.accuracy.push_back(td);
    e.methodError = method;
    return e;
}

/// The same chance by drawing (another method than the quadrature under test).
double drawnChance(const ProgrammeEvaluation& e, double tolerance) {
    const Ellipse& h = e.accuracy.back().accuracy.horizontal;
    const Eigen::Vector2d major(std::cos(h.orientation), std::sin(h.orientation));
    const Eigen::Vector2d minor(-major.y(), major.x());
    std::mt19937_64 rng(11);
    std::normal_distribution<double> g;
    int in = 0;
    constexpr int n = 400000;
    for (int i = 0; i < n; ++i) {
        const Eigen::Vector2d d = e.methodError.head<2>() +
                                  h.semiMajor / kEllipseScale95 * g(rng) * major +
                                  h.semiMinor / kEllipseScale95 * g(rng) * minor;
        in += d.norm() <= tolerance ? 1 : 0;
    }
    return static_cast<double>(in) / n;
}

TEST(SurveyPlanner, ChanceWithinOfACircleIsRayleigh) {
    // No bias, a circle of σ: P(r ≤ R) = 1 − exp(−R²/2σ²); at R = the 95 % radius, 0.95.
    const double sigma = 2.0;
    const auto e = evaluationWith(kEllipseScale95 * sigma, kEllipseScale95 * sigma, 0.0, 1.0,
                                  Eigen::Vector3d::Zero());
    for (double r : {1.0, 3.0, kEllipseScale95 * sigma, 8.0})
        EXPECT_NEAR(chanceWithinHorizontal(e, r), 1.0 - std::exp(-r * r / (2.0 * sigma * sigma)),
                    1e-5)
            << r;
}

TEST(SurveyPlanner, ChanceWithinCountsTheBiasInItsOwnDirection) {
    // A flat ellipse along north (σ 4 m × 0.2 m) and minimum curvature's error of 10 m: along the
    // minor axis (east) it leaves no chance within 8 m; along the major axis some.
    const auto across = evaluationWith(9.79, 0.49, 0.0, 1.0, {0.0, 10.0, 0.0});
    const auto along = evaluationWith(9.79, 0.49, 0.0, 1.0, {10.0, 0.0, 0.0});
    EXPECT_LT(chanceWithinHorizontal(across, 8.0), 1e-6);
    EXPECT_GT(chanceWithinHorizontal(along, 8.0), 0.25);
    EXPECT_NEAR(chanceWithinHorizontal(along, 8.0), drawnChance(along, 8.0), 0.003);
    // The ellipse and the bias turned together: the same chance.
    const auto turned =
        evaluationWith(9.79, 0.49, 120.0, 1.0,
                       {10.0 * std::cos(degToRad(120.0)), 10.0 * std::sin(degToRad(120.0)), 0.0});
    EXPECT_NEAR(chanceWithinHorizontal(turned, 8.0), chanceWithinHorizontal(along, 8.0), 1e-6);
}

TEST(SurveyPlanner, ChanceWithinAgreesWithDrawsOnGeneralCases) {
    const std::vector<ProgrammeEvaluation> cases = {
        evaluationWith(5.0, 2.0, 30.0, 1.0, {1.0, -2.0, 0.0}),
        evaluationWith(12.9, 4.6, 155.0, 1.0, {4.6, 8.8, 0.0}),
        evaluationWith(3.0, 3.0, 0.0, 1.0, {2.5, 0.0, 0.0}),
        evaluationWith(7.6, 0.0, 80.0, 1.0, {0.5, 0.2, 0.0})};
    for (const ProgrammeEvaluation& e : cases)
        for (double r : {2.0, 5.0, 8.0})
            EXPECT_NEAR(chanceWithinHorizontal(e, r), drawnChance(e, r), 0.003)
                << e.accuracy.back().accuracy.horizontal.semiMajor << " " << r;
}

TEST(SurveyPlanner, ChanceWithinVertical) {
    // TVD ± 1.96 m at 95 % (σ 1 m) and a bias of 1 m: P(|1 + e| ≤ 2) = Φ(1) − Φ(−3).
    const auto e = evaluationWith(1.0, 1.0, 0.0, kNormalScale95, {0.0, 0.0, 1.0});
    EXPECT_NEAR(chanceWithinVertical(e, 2.0), 0.8413447 - 0.0013499, 1e-6);
    EXPECT_NEAR(
        chanceWithinVertical(evaluationWith(1, 1, 0, kNormalScale95, {0, 0, 0}), kNormalScale95),
        0.95, 1e-6);
}

// The bundled vertical-top-build-60 plan (resources/plans): 0.8° at 500 m, 1.5° at 800 m. The
// planned path between two rows stays within their values (a natural spline fell to 0.25° at
// 600–700 m, and the planner called the stations there vertical where the plan says about 1°).
const std::vector<SurveyStation> kBuildPlan = {
    {0, degToRad(0.3), degToRad(200)},   {500, degToRad(0.8), degToRad(210)},
    {800, degToRad(1.5), degToRad(215)}, {1000, degToRad(10), degToRad(220)},
    {1300, degToRad(35), degToRad(222)}, {1600, degToRad(60), degToRad(224)},
    {2200, degToRad(60), degToRad(225)}};

TEST(SurveyPlanner, ThePlannedPathStaysWithinItsRows) {
    Result<WellProfile> path = planWellProfile(kBuildPlan);
    ASSERT_TRUE(path) << path.error();
    for (std::size_t i = 0; i + 1 < kBuildPlan.size(); ++i) {
        const SurveyStation &a = kBuildPlan[i], &b = kBuildPlan[i + 1];
        const double lo = std::min(a.inclination, b.inclination) - 1e-12;
        const double hi = std::max(a.inclination, b.inclination) + 1e-12;
        const double azLo = std::min(a.azimuth, b.azimuth) - 1e-12;
        const double azHi = std::max(a.azimuth, b.azimuth) + 1e-12;
        for (double md = a.measuredDepth; md <= b.measuredDepth; md += 5.0) {
            const ProfileAttitude at = path->attitude(md);
            EXPECT_GE(at.inclination, lo) << md << " m";
            EXPECT_LE(at.inclination, hi) << md << " m";
            EXPECT_GE(at.azimuth, azLo) << md << " m";
            EXPECT_LE(at.azimuth, azHi) << md << " m";
        }
    }
    // The stations at 600 and 700 m take the plan's inclination there, not a vertical one.
    PlanSettings s;
    s.latitude = degToRad(58.0);
    Result<ProgrammeEvaluation> e = evaluatePointProgramme(
        kBuildPlan, stationDepths(0.0, 2200.0, 100.0), {5, 120.0}, defaultToolModel(), s);
    ASSERT_TRUE(e) << e.error();
    for (const PlannedStop& stop : e->stops) {
        if (stop.measuredDepth > 450.0 && stop.measuredDepth < 850.0) {
            EXPECT_NE(stop.formula, AzimuthFormula::Vertical) << stop.measuredDepth << " m";
        }
    }
}

// The azimuth tolerance: a programme whose largest predicted station σ azimuth exceeds it fails,
// the azimuth named as the binding constraint; a loose one binds nothing more than before.
TEST(SurveyPlanner, TheAzimuthToleranceBoundsEveryStation) {
    const ToolModel tool = defaultToolModel();
    const auto plan = straightPlan(30.0, 120.0);
    PlanSettings s;
    s.latitude = degToRad(60.0);
    s.toleranceHorizontal = 1000.0;
    Result<SurveyPlan> loose = planSurvey(plan, tool, s);
    ASSERT_TRUE(loose) << loose.error();
    ASSERT_TRUE(loose->meets);
    const ProgrammeEvaluation& cheap = loose->programme;
    ASSERT_GT(cheap.worstSigmaAzimuth, 0.0);
    for (const PlannedStop& stop : cheap.stops)
        EXPECT_LE(stop.sigmaAzimuth, cheap.worstSigmaAzimuth);

    // 0.7 of the cheapest programme's worst σ: a dearer station programme (a longer dwell or more
    // positions) is needed, and the azimuth binds.
    s.toleranceAzimuth = 0.7 * cheap.worstSigmaAzimuth;
    Result<SurveyPlan> tight = planSurvey(plan, tool, s);
    ASSERT_TRUE(tight) << tight.error();
    ASSERT_TRUE(tight->meets);
    EXPECT_LE(tight->programme.worstSigmaAzimuth, *s.toleranceAzimuth);
    EXPECT_GT(stationRigTime(tight->programme.stops.front().programme, tool.limits),
              stationRigTime(cheap.stops.front().programme, tool.limits));
    EXPECT_EQ(tight->programme.binding, Binding::Azimuth);
    ASSERT_TRUE(tight->cheaperStation);
    EXPECT_GT(tight->cheaperStation->worstSigmaAzimuth, *s.toleranceAzimuth);
    EXPECT_FALSE(tight->cheaperStation->meets);
    // Beyond any dwell: no programme meets, the azimuth binding, the dwell the limit.
    s.toleranceAzimuth = 1e-4 * cheap.worstSigmaAzimuth;
    Result<SurveyPlan> none = planSurvey(plan, tool, s);
    ASSERT_TRUE(none) << none.error();
    EXPECT_FALSE(none->meets);
    EXPECT_EQ(none->programme.binding, Binding::Azimuth);
    EXPECT_EQ(none->limit, Limit::Dwell);
    EXPECT_GT(none->programme.ratio, 1.0);
}

// The station programmes are tried in the order of a station's rig time, the fewer positions first
// on a tie.
TEST(SurveyPlanner, StationProgrammesByRigTime) {
    OperationalLimits lim;
    lim.turnTime = 5.0;
    lim.settleTime = 3.0;
    const std::vector<StationProgramme> ps =
        stationProgrammesTried({5, 6, 7, 8}, {20.0, 30.0, 40.0}, lim);
    ASSERT_EQ(ps.size(), 12u);
    EXPECT_EQ(ps.front().positions, 5);
    EXPECT_EQ(ps.front().dwell, 20.0);
    EXPECT_EQ(ps.back().positions, 8);
    EXPECT_EQ(ps.back().dwell, 40.0);
    for (std::size_t i = 1; i < ps.size(); ++i)
        EXPECT_LE(stationRigTime(ps[i - 1], lim), stationRigTime(ps[i], lim));
}

// A tool whose dwell is capped short — its longest dwell, or the gyro's Allan dwell beyond which
// averaging no longer pays (the planner takes the lesser): where five positions at the cap are not
// enough, the planner takes more positions rather than a dwell past it; the user's positions
// count fixes K.
TEST(SurveyPlanner, BeyondTheLongestDwellMorePositions) {
    ToolModel tool = defaultToolModel();
    tool.limits.maxDwell = 40.0;
    PlanSettings s;
    s.latitude = degToRad(60.0);
    s.spacing = 100.0;
    const auto plan = straightPlan(30.0, 120.0);
    const double cap = std::min(tool.limits.maxDwell,
                                allanDwell(tool.gyro, tool.limits.minDwell, tool.limits.maxDwell));
    const std::vector<double> depths = stationDepths(0.0, 1000.0, 100.0);
    Result<ProgrammeEvaluation> five = evaluatePointProgramme(plan, depths, {5, cap}, tool, s);
    Result<ProgrammeEvaluation> eight = evaluatePointProgramme(plan, depths, {8, cap}, tool, s);
    ASSERT_TRUE(five && eight);
    ASSERT_LT(eight->horizontal95, five->horizontal95);
    s.toleranceHorizontal = 0.5 * (five->horizontal95 + eight->horizontal95);
    Result<SurveyPlan> p = planSurvey(plan, tool, s);
    ASSERT_TRUE(p) << p.error();
    ASSERT_TRUE(p->meets);
    const StationProgramme chosen = p->programme.stops.front().programme;
    EXPECT_GT(chosen.positions, 5);
    EXPECT_LE(chosen.positions, 8);
    EXPECT_LE(chosen.dwell, cap + 1e-9);
    for (const PlannedStop& stop : p->programme.stops)
        EXPECT_EQ(stop.programme.positions, chosen.positions);
    // The notch cheaper is the previous programme by a station's rig time, and it fails.
    ASSERT_TRUE(p->cheaperStation);
    EXPECT_LT(stationRigTime(p->cheaperStationProgramme, tool.limits),
              stationRigTime(chosen, tool.limits));
    EXPECT_FALSE(p->cheaperStation->meets);
    EXPECT_GT(p->cheaperStation->horizontal95, *s.toleranceHorizontal);

    // Five positions given: no dwell is tried past the cap, so none meets.
    s.positions = 5;
    Result<SurveyPlan> fixed = planSurvey(plan, tool, s);
    ASSERT_TRUE(fixed) << fixed.error();
    EXPECT_FALSE(fixed->meets);
    EXPECT_EQ(fixed->limit, Limit::Dwell);
    for (const PlannedStop& stop : fixed->programme.stops)
        EXPECT_EQ(stop.programme.positions, 5);
    EXPECT_LE(fixed->programme.stops.front().programme.dwell, cap + 1e-9);
}

// More positions are taken only where they are the cheaper way to meet: with a tolerance that
// five positions of 60 s just meet (the data-sheet tool, white noise ruling at that dwell), no
// programme of less rig time meets and the planner keeps five.
TEST(SurveyPlanner, FivePositionsWhereTheyAreTheCheapestThatMeets) {
    const ToolModel tool = defaultToolModel();
    PlanSettings s;
    s.latitude = degToRad(60.0);
    s.spacing = 100.0;
    const auto plan = straightPlan(30.0, 120.0);
    const std::vector<double> depths = stationDepths(0.0, 1000.0, 100.0);
    Result<ProgrammeEvaluation> loose = evaluatePointProgramme(plan, depths, {5, 60.0}, tool, s);
    ASSERT_TRUE(loose);
    s.toleranceHorizontal = 1.05 * loose->horizontal95;
    Result<SurveyPlan> p = planSurvey(plan, tool, s);
    ASSERT_TRUE(p && p->meets);
    EXPECT_EQ(p->programme.stops.front().programme.positions, 5);
    EXPECT_EQ(p->programme.stops.front().programme.dwell, 60.0);
}

// The search's premise: at the same positions a longer dwell, up to the Allan dwell the dwells are
// capped at, never predicts worse (so that a step whose longest dwells all fail can be passed).
TEST(SurveyPlanner, ALongerDwellNeverPredictsWorse) {
    const ToolModel tool = defaultToolModel();
    PlanSettings s;
    s.latitude = degToRad(60.0);
    const auto plan = straightPlan(30.0, 120.0);
    const std::vector<double> depths = stationDepths(0.0, 1000.0, 200.0);
    const double cap = std::min(tool.limits.maxDwell,
                                allanDwell(tool.gyro, tool.limits.minDwell, tool.limits.maxDwell));
    for (int k : s.positionsTried) {
        double previous = std::numeric_limits<double>::infinity();
        for (double dwell : s.dwells) {
            if (dwell > cap)
                break;
            Result<ProgrammeEvaluation> e =
                evaluatePointProgramme(plan, depths, {k, dwell}, tool, s);
            ASSERT_TRUE(e) << e.error();
            EXPECT_LE(e->horizontal95, previous * (1.0 + 1e-9)) << k << " x " << dwell << " s";
            previous = e->horizontal95;
        }
    }
}

// An impossible tolerance costs the longest dwell of each number of positions at each spacing,
// not every programme: 7 spacings x 5 positions' counts.
TEST(SurveyPlanner, AnImpossibleToleranceIsPassedQuickly) {
    const ToolModel tool = defaultToolModel();
    PlanSettings s;
    s.latitude = degToRad(60.0);
    s.toleranceHorizontal = 0.01;
    const auto plan = straightPlan(30.0, 120.0);
    Result<SurveyPlan> p = planSurvey(plan, tool, s);
    ASSERT_TRUE(p) << p.error();
    EXPECT_FALSE(p->meets);
    EXPECT_EQ(p->programmesEvaluated, s.spacings.size() * s.positionsTried.size());
    // The least ratio among them: the most positions at the longest dwell, the closest spacing.
    EXPECT_EQ(p->programme.stops.front().programme.positions, s.positionsTried.back());
    EXPECT_EQ(p->spacing, s.spacings.back());
}

// The run's covariance split into the stations' own azimuth errors (the alignment) and the rest:
// the two add up to the stated covariance at every point, and neither exceeds the whole.
TEST(SurveyPlanner, TheAlignmentSplitAddsUpToTheStatedCovariance) {
    const ToolModel tool = defaultToolModel();
    const std::vector<SurveyStation> plan = {{0.0, degToRad(5.0), degToRad(135.0)},
                                             {350.0, degToRad(19.0), degToRad(153.0)},
                                             {690.0, degToRad(27.0), degToRad(159.0)}};
    for (const bool continuous : {false, true}) {
        const std::vector<double> depths =
            continuous ? std::vector<double>{10.0, 690.0} : std::vector<double>{10.0, 350.0, 690.0};
        Result<Scenario> sc =
            continuous
                ? continuousProgrammeScenario(plan, depths, {5, 40.0}, 1.0, tool, degToRad(61.1), 1)
                : pointProgrammeScenario(plan, depths, {5, 40.0}, tool, degToRad(61.1), 1);
        ASSERT_TRUE(sc) << sc.error();
        Result<Simulation> sim = sc->simulate();
        ASSERT_TRUE(sim) << sim.error();
        ProcessingSettings settings;
        settings.tool = tool;
        settings.run.latitude = degToRad(61.1);
        Result<ProcessedRun> run = processLog(sim->log, settings);
        ASSERT_TRUE(run) << run.error();
        Result<OneAxisAlignmentSplit> split = oneAxisAlignmentSplit(*run, tool);
        ASSERT_TRUE(split) << split.error();
        ASSERT_EQ(split->alignment.size(), run->positionCovariance.size());
        ASSERT_EQ(split->rest.size(), run->positionCovariance.size());
        for (std::size_t i = 0; i < split->alignment.size(); ++i) {
            const Eigen::Matrix3d& stated = run->positionCovariance[i];
            EXPECT_LE((split->alignment[i] + split->rest[i] - stated).norm(),
                      1e-9 * std::max(1.0, stated.norm()))
                << (continuous ? "continuous" : "point") << " point " << i;
        }
        const Eigen::Matrix3d& a = split->alignment.back();
        const Eigen::Matrix3d& r = split->rest.back();
        const Eigen::Matrix3d& t = run->positionCovariance.back();
        const double ha = a(0, 0) + a(1, 1), hr = r(0, 0) + r(1, 1), ht = t(0, 0) + t(1, 1);
        EXPECT_GT(ha, 0.0);
        EXPECT_GT(hr, 0.0);
        EXPECT_LT(ha, ht);
        EXPECT_LT(hr, ht);
    }
}

}  // namespace
}  // namespace apsida::core
