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
// accuracy.continuous_monte_carlo: 200 draws at 100 Hz. The draws run on all cores (Parallel.h),
// each seeded by its index and gathered in index order: the figures do not depend on the threads.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <string>
#include <vector>

#include "ContinuousSupport.h"
#include "MessagePrint.h"
#include "Parallel.h"
#include "core/base/EarthModel.h"
#include "core/base/Units.h"
#include "core/continuous/ContinuousSurvey.h"
#include "core/processing/RunSurvey.h"
#include "core/simulation/SimulationScenarios.h"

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

/// What one draw gives them, kept per index until every draw is in.
struct TrueStartDraw {
    bool ok = false;
    double endError = 0.0, endSigma = 0.0, maxError = 0.0, plan = 0.0;
};

TrueStartDraw trueStartDraw(const Draw& d) {
    TrueStartDraw out;
    StationFix fix = d.startFix;  // its drift and noise density: the initial station's estimate
    fix.azimuth = d.sim.truth.stations.front().azimuth;
    fix.azimuthSigma = 0.0;
    const ContinuousResult r = solveFrom(d, fix);
    double maxErr = 0.0;
    for (const ContinuousPoint& p : r.points) {
        const PathTruthRow* t = truthAt(d.sim, p.measuredDepth);
        EXPECT_NE(t, nullptr);
        if (!t)
            return out;
        maxErr = std::max(maxErr, std::abs(diffDeg(p.azimuth, t->azimuth)));
    }
    const PathTruthRow* end = truthAt(d.sim, kEnd);
    EXPECT_NE(end, nullptr);
    if (!end)
        return out;
    out.endError = diffDeg(r.endAzimuth.value, end->azimuth);
    out.endSigma = units::radToDeg(r.endAzimuth.sigma);
    out.maxError = std::max(maxErr, std::abs(out.endError));
    out.plan = planError(d.sim, pointsOf(r), kTie, kEnd);
    out.ok = true;
    return out;
}

void add(TrueStartStats& st, const TrueStartDraw& d) {
    st.endAzimuth.add(d.endError, d.endSigma);
    st.maxAzimuth.add(d.maxError);
    st.plan.add(d.plan);
}

TEST(ContinuousMonteCarlo, TrueInitialAzimuthMeetsThePapersFigures) {
    const int n = runs();
    // Index 2i: every error, 2i + 1: the gyro alone, both of seed 5000 + i.
    std::vector<TrueStartDraw> draws(2 * static_cast<std::size_t>(n));
    parallelFor(draws.size(), [&](std::size_t j) {
        Draw d;
        makeDraw(d, settingsFor(5000 + j / 2, 40.0, j % 2 == 1));
        if (d.span && d.span->result)
            draws[j] = trueStartDraw(d);
    });
    TrueStartStats all, gyro;
    for (std::size_t j = 0; j < draws.size(); ++j) {
        ASSERT_TRUE(draws[j].ok) << "draw " << j;
        add(j % 2 ? gyro : all, draws[j]);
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
    // Per draw: the signed errors and their predicted σ, the plan errors.
    struct WholeRunDraw {
        bool ok = false;
        double azStart = 0.0, azStartSigma = 0.0, azClosed = 0.0, azClosedSigma = 0.0;
        double azOpen = 0.0, azOpenSigma = 0.0, planClosed = 0.0, planOpen = 0.0;
    };
    std::vector<WholeRunDraw> draws(static_cast<std::size_t>(n));
    parallelFor(draws.size(), [&](std::size_t i) {
        Draw d;
        makeDraw(d, settingsFor(7000 + i, dwell, false));
        if (!d.span || !d.span->result || !d.span->startStation)
            return;
        WholeRunDraw& w = draws[i];
        const double trueStart = d.sim.truth.stations.front().azimuth;
        const double trueEnd = d.sim.truth.stations.back().azimuth;
        w.azStart = diffDeg(d.startFix.azimuth, trueStart);
        w.azStartSigma = units::radToDeg(d.startFix.azimuthSigma);

        // Closed: the survey exactly as processRun gives it (the stations with the fused azimuth).
        const ContinuousResult& closed = *d.span->result;
        w.azClosed = diffDeg(closed.endAzimuth.value, trueEnd);
        w.azClosedSigma = units::radToDeg(closed.endAzimuth.sigma);
        w.planClosed = planError(d.sim, surveyStations(d.run.survey), kTie, kEnd);

        // Open-ended: the initial station with its own azimuth and the run without the end fix.
        const ContinuousResult open = solveFrom(d, d.startFix);
        w.azOpen = diffDeg(open.endAzimuth.value, trueEnd);
        w.azOpenSigma = units::radToDeg(open.endAzimuth.sigma);
        const StationReport& st0 = d.run.point.stations[*d.span->startStation];
        std::vector<SurveyStation> openSurvey = pointsOf(open);
        openSurvey.insert(openSurvey.begin(), {st0.segment.depth, st0.result->inclination.value,
                                               st0.result->azimuth.value});
        w.planOpen = planError(d.sim, openSurvey, kTie, kEnd);
        w.ok = true;
    });
    Stats planOpen, planClosed, azOpen, azClosed, azStart;
    for (std::size_t i = 0; i < draws.size(); ++i) {
        const WholeRunDraw& w = draws[i];
        ASSERT_TRUE(w.ok) << "draw " << i;
        azStart.add(w.azStart, w.azStartSigma);
        azClosed.add(w.azClosed, w.azClosedSigma);
        planClosed.add(w.planClosed);
        azOpen.add(w.azOpen, w.azOpenSigma);
        planOpen.add(w.planOpen);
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
