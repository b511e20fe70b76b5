// Monte Carlo of the continuous survey on the paper's simulated well (`apsida-cli simulate
// bystrinskoye`: the fixed profile and sensor magnitudes of
// shared/reference/bystrinskoye-profile.csv; initial station at 10 m, run at 1 m/s, closing station
// at 680 m).
//
// * The paper's figures: started from the TRUE initial azimuth (the drift from the initial
//   station), the 95th percentile of the accumulated azimuth error ≤ 0.23° and of the plan error
//   at 680 m ≤ 1.1 m — with every sensor error, and with the gyro errors alone.
// * The whole run as a user has it (processRun: initial station from the data): the plan and
//   azimuth errors at 680 m open-ended and closed on the station at 680 m, for dwells of 40 s and
//   120 s per position; the closure improves on the open-ended run, and the predicted σ of the
//   azimuth matches the observed spread (observed rms / predicted within 0.7…1.4).
//
// APSIDA_CMC_RUNS sets the draws per configuration (default 100), APSIDA_CMC_RATE the sampling
// rate [Hz] (default 20, the accelerometer noise scaled to keep its density; the scenario's own
// is the paper's 100 Hz). `ctest -L accuracy` runs
// accuracy.continuous_monte_carlo: 200 draws at 100 Hz.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <string>
#include <vector>

#include "ContinuousSupport.h"
#include "core/ContinuousSurvey.h"
#include "core/EarthModel.h"
#include "core/RunSurvey.h"
#include "core/SimulationScenarios.h"
#include "core/Units.h"

namespace apsida::test {
namespace {

using namespace apsida::core;

int runs() {
    const char* env = std::getenv("APSIDA_CMC_RUNS");
    const int n = env ? std::atoi(env) : 0;
    return n >= 10 ? n : 100;
}

double sampleRate() {
    const char* env = std::getenv("APSIDA_CMC_RATE");
    const double r = env ? std::atof(env) : 0.0;
    return r > 0.0 ? r : 20.0;
}

constexpr double kEnd = 680.0;  // the closing station (the paper's 690 m well ends its run here)
constexpr double kTie = 10.0;   // the initial station: the trajectories are tied to its truth

/// A sample of |errors| (or signed ones, for the mean) with the predicted σ beside.
struct Stats {
    std::vector<double> values, sigmas;
    void add(double v, double sigma = std::nan("")) {
        values.push_back(v);
        sigmas.push_back(sigma);
    }
    [[nodiscard]] double mean() const {
        return std::accumulate(values.begin(), values.end(), 0.0) /
               static_cast<double>(values.size());
    }
    [[nodiscard]] double rms() const {
        double s = 0.0;
        for (double v : values)
            s += v * v;
        return std::sqrt(s / static_cast<double>(values.size()));
    }
    [[nodiscard]] double p95() const {  // nearest rank of |value|
        std::vector<double> a;
        for (double v : values)
            a.push_back(std::abs(v));
        std::sort(a.begin(), a.end());
        const auto k = static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(a.size())));
        return a[std::max<std::size_t>(k, 1) - 1];
    }
    [[nodiscard]] double max() const {
        double m = 0.0;
        for (double v : values)
            m = std::max(m, std::abs(v));
        return m;
    }
    /// √(mean σ²): the rms the prediction expects.
    [[nodiscard]] double predicted() const {
        double s = 0.0;
        for (double v : sigmas)
            s += v * v;
        return std::sqrt(s / static_cast<double>(sigmas.size()));
    }
    [[nodiscard]] double ratio() const { return rms() / predicted(); }
};

ScenarioSettings settingsFor(std::uint64_t seed, double dwell, bool gyroOnly) {
    ScenarioSettings s = scenarioSettings("bystrinskoye").value();
    s.sampleRate = sampleRate();
    s.seed = seed;
    s.dwell = dwell;
    // The accelerometer noise is given per sample at 100 Hz: keep its density at other rates.
    s.magnitudes.accelNoise *= std::sqrt(s.sampleRate / 100.0);
    if (gyroOnly) {  // the gyro's bias, trend, noise and scale factor only
        s.magnitudes.accelBiasSigma = 0.0;
        // Not 0: a position whose accelerometer means have no variance is rejected by the station
        // solver (no positive variance); 1e-6 g per sample is nothing for θ and ψ.
        s.magnitudes.accelNoise = 1e-6;
        s.magnitudes.accelScaleSigma = 0.0;
        s.magnitudes.frameQuantum = 0.0;
    }
    return s;
}

/// One simulated run, processed as a user has it.
struct Draw {
    Simulation sim;
    RunSurvey run;
    const ContinuousSpanReport* span = nullptr;
    StationFix startFix, endFix;
    EarthModel earth{0.0};
};

void makeDraw(Draw& d, const ScenarioSettings& s) {
    d.sim = simulateBystrinskoye(s);
    auto run = processRun(d.sim.log, RunSettings{});
    ASSERT_TRUE(run.ok()) << run.error();
    d.run = std::move(run).value();
    ASSERT_EQ(d.run.continuous.size(), 1u);
    d.span = &d.run.continuous.front();
    ASSERT_TRUE(d.span->solved) << d.span->reason;
    ASSERT_TRUE(d.span->startStation && d.span->endStation);
    ASSERT_TRUE(d.span->result->closure.closed);
    const auto start = stationFix(d.sim.log.samples, d.run.point.stations[*d.span->startStation]);
    const auto end = stationFix(d.sim.log.samples, d.run.point.stations[*d.span->endStation]);
    ASSERT_TRUE(start && end);
    d.startFix = *start;
    d.endFix = *end;
    d.earth = EarthModel(d.sim.log.site.latitude, d.sim.log.site.groundElevation.value_or(0.0));
}

ContinuousResult solveFrom(const Draw& d, const StationFix& start) {
    auto r = solveContinuous(d.sim.log.samples, d.span->span, start, std::nullopt, d.earth,
                             d.sim.log.probe.gyro, ContinuousSettings{});
    EXPECT_TRUE(r.ok()) << r.error();
    return std::move(r).value();
}

/// The span's points, and its end (5 cm above the closing station: the segmenter's still
/// tolerance) as a point at 680 m with the end azimuth and the last point's inclination.
std::vector<SurveyStation> pointsOf(const ContinuousResult& r) {
    std::vector<SurveyStation> out;
    for (const ContinuousPoint& p : r.points)
        out.push_back({p.measuredDepth, p.inclination, p.azimuth});
    EXPECT_LT(out.back().measuredDepth, kEnd);
    out.push_back({kEnd, r.points.back().inclination, r.endAzimuth.value});
    return out;
}

void printRow(const std::string& name, const Stats& s) {
    std::printf("| %s | %.3f | %.3f | %.3f | %.3f | | |\n", name.c_str(), s.mean(), s.rms(),
                s.p95(), s.max());
}

void printSigmaRow(const std::string& name, const Stats& s) {
    std::printf("| %s | %.3f | %.3f | %.3f | %.3f | %.3f | %.2f |\n", name.c_str(), s.mean(),
                s.rms(), s.p95(), s.max(), s.predicted(), s.ratio());
}

/// The paper's figures: the continuous part alone, from the true initial azimuth.
struct TrueStartStats {
    Stats endAzimuth, maxAzimuth, plan;
};

void trueStartDraw(const Draw& d, TrueStartStats& st) {
    StationFix fix = d.startFix;  // its drift and noise density: the initial station's estimate
    fix.azimuth = d.sim.truth.stations.front().azimuth;
    fix.azimuthSigma = 0.0;
    const ContinuousResult r = solveFrom(d, fix);
    double maxErr = 0.0;
    for (const ContinuousPoint& p : r.points) {
        const PathTruthRow* t = truthAt(d.sim, p.measuredDepth);
        ASSERT_NE(t, nullptr);
        maxErr = std::max(maxErr, std::abs(diffDeg(p.azimuth, t->azimuth)));
    }
    const PathTruthRow* end = truthAt(d.sim, kEnd);
    ASSERT_NE(end, nullptr);
    const double endErr = diffDeg(r.endAzimuth.value, end->azimuth);
    st.endAzimuth.add(endErr, units::radToDeg(r.endAzimuth.sigma));
    st.maxAzimuth.add(std::max(maxErr, std::abs(endErr)));
    st.plan.add(planError(d.sim, pointsOf(r), kTie, kEnd));
}

TEST(ContinuousMonteCarlo, TrueInitialAzimuthMeetsThePapersFigures) {
    const int n = runs();
    TrueStartStats all, gyro;
    for (int i = 0; i < n; ++i) {
        for (const bool gyroOnly : {false, true}) {
            Draw d;
            makeDraw(d, settingsFor(5000 + static_cast<std::uint64_t>(i), 40.0, gyroOnly));
            if (HasFatalFailure())
                return;
            trueStartDraw(d, gyroOnly ? gyro : all);
        }
    }
    std::printf("true initial azimuth, %d runs at %.0f Hz, dwell 40 s\n", n, sampleRate());
    std::printf("| errors, quantity | mean | rms | p95 | max | predicted rms | obs/pred |\n");
    for (const auto& [name, s] : {std::pair{"all", &all}, std::pair{"gyro alone", &gyro}}) {
        printSigmaRow(std::string(name) + ", dA at 680 m °", s->endAzimuth);
        printRow(std::string(name) + ", max |dA| along the run °", s->maxAzimuth);
        printRow(std::string(name) + ", plan error at 680 m, m", s->plan);
    }
    for (const TrueStartStats* s : {&all, &gyro}) {
        EXPECT_LE(s->maxAzimuth.p95(), 0.23);  // the paper: accumulated azimuth error ≤ 0.23°
        EXPECT_LE(s->plan.p95(), 1.1);         // the paper: plan error ≤ 1.1 m at 690 m
    }
    // The predicted σ is the gyro's (drift from the station, angle random walk): it must hold for
    // the gyro alone; the accelerometers' share (the residual of the station's transverse-bias
    // fit, turned into azimuth by θ̇ cos ψ) is not in it.
    EXPECT_GT(gyro.endAzimuth.ratio(), 0.7);
    EXPECT_LT(gyro.endAzimuth.ratio(), 1.4);
    EXPECT_GT(all.endAzimuth.ratio(), 1.0);
}

class ContinuousMonteCarloWholeRun : public ::testing::TestWithParam<double> {};

TEST_P(ContinuousMonteCarloWholeRun, ClosureImprovesAndTheSigmaHolds) {
    const double dwell = GetParam();
    const int n = runs();
    Stats planOpen, planClosed, azOpen, azClosed, azStart;
    for (int i = 0; i < n; ++i) {
        Draw d;
        makeDraw(d, settingsFor(7000 + static_cast<std::uint64_t>(i), dwell, false));
        if (HasFatalFailure())
            return;
        const double trueStart = d.sim.truth.stations.front().azimuth;
        const double trueEnd = d.sim.truth.stations.back().azimuth;
        azStart.add(diffDeg(d.startFix.azimuth, trueStart),
                    units::radToDeg(d.startFix.azimuthSigma));

        // Closed: the survey exactly as processRun gives it (the stations with the fused azimuth).
        const ContinuousResult& closed = *d.span->result;
        azClosed.add(diffDeg(closed.endAzimuth.value, trueEnd),
                     units::radToDeg(closed.endAzimuth.sigma));
        planClosed.add(planError(d.sim, surveyStations(d.run.survey), kTie, kEnd));

        // Open-ended: the initial station with its own azimuth and the run without the end fix.
        const ContinuousResult open = solveFrom(d, d.startFix);
        azOpen.add(diffDeg(open.endAzimuth.value, trueEnd), units::radToDeg(open.endAzimuth.sigma));
        const StationReport& st0 = d.run.point.stations[*d.span->startStation];
        std::vector<SurveyStation> openSurvey = pointsOf(open);
        openSurvey.insert(openSurvey.begin(), {st0.segment.depth, st0.result->inclination.value,
                                               st0.result->azimuth.value});
        planOpen.add(planError(d.sim, openSurvey, kTie, kEnd));
    }
    std::printf("whole run, %d runs at %.0f Hz, dwell %.0f s per position\n", n, sampleRate(),
                dwell);
    std::printf("| quantity | mean | rms | p95 | max | predicted rms | obs/pred |\n");
    printSigmaRow("initial station dA deg", azStart);
    printSigmaRow("open-ended dA at 680 m deg", azOpen);
    printSigmaRow("closed dA at 680 m deg", azClosed);
    printRow("open-ended plan at 680 m m", planOpen);
    printRow("closed plan at 680 m m", planClosed);
    EXPECT_LT(planClosed.rms(), planOpen.rms());
    EXPECT_LT(azClosed.rms(), azOpen.rms());
    for (const Stats* s : {&azOpen, &azClosed}) {
        EXPECT_GT(s->ratio(), 0.7);
        EXPECT_LT(s->ratio(), 1.4);
    }
}

INSTANTIATE_TEST_SUITE_P(Dwell, ContinuousMonteCarloWholeRun, ::testing::Values(40.0, 120.0),
                         [](const ::testing::TestParamInfo<double>& p) {
                             return "Dwell" + std::to_string(static_cast<int>(p.param)) + "s";
                         });

}  // namespace
}  // namespace apsida::test
