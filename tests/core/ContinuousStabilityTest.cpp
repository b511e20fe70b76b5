// Stability of the continuous survey (the acceptance items) on the paper's simulated well
// (`bystrinskoye`: initial station at 10 m, run at 1 m/s with the frame held, closing station at
// 680 m), the whole log through processLog (run, trajectory, comparison, QC); the plan error is
// the trajectory's N/E at 680 m against the truth, both taken relative to the first survey point
// (10 m), i.e. the trajectory tied there to the truth.
//
// * Sample rate: the same run (same seed, so the same drawn bias, trend, scale factors and
//   accelerometer biases, the same hold-error phases) at 50 Hz and at 200 Hz. (a) With the
//   systematic errors only (no angle random walk, no accelerometer noise): the plan errors at
//   680 m within 5 % of each other, or 5 mm where the error itself is a few centimetres. (b) With
//   the white noise (its density kept: the accelerometer noise per sample scales as √rate), the rms
//   plan error over kRuns seeds at 50 Hz and 200 Hz within the statistical tolerance (see below).
// * Stabilisation error: the frame's coarse hold ψ = 90° + e(t), e two sinusoids of 7° and 3°
//   (±10°) instead of the default 2° and 1° (±3°): the span is still taken for a continuous
//   survey and solved without a singular stretch, and the plan errors agree with the ±3° run.
//
// The draws run on all cores (Parallel.h); APSIDA_STABILITY_RUNS overrides kRuns.

#include <gtest/gtest.h>
#include <sstream>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <variant>
#include <vector>

#include "ContinuousSupport.h"
#include "MessagePrint.h"
#include "Parallel.h"
#include "core/base/Units.h"
#include "core/processing/Processing.h"
#include "core/simulation/SimulationScenarios.h"

namespace apsida::test {
namespace {

using namespace apsida::core;
using units::degToRad;

constexpr double kTie = 10.0;  // the first survey point (the initial station)
constexpr double kEnd = 680.0;

int runs() {
    const char* env = std::getenv("APSIDA_STABILITY_RUNS");
    const int n = env ? std::atoi(env) : 0;
    return n >= 4 ? n : 40;
}

ScenarioSettings settingsFor(double rate, std::uint64_t seed, bool whiteNoise) {
    ScenarioSettings s = scenarioSettings("bystrinskoye").value();
    s.sampleRate = rate;
    s.seed = seed;
    s.dwell = 40.0;
    // Given per sample at the scenario's 100 Hz: the same density at every rate.
    s.magnitudes.accelNoise *= std::sqrt(rate / 100.0);
    if (!whiteNoise) {
        // No white noise at all: the station solver still accepts these positions (the settle
        // wiggle and the accelerometer errors leave the position means a variance).
        s.magnitudes.gyroRandomWalk = 0.0;
        s.magnitudes.accelNoise = 0.0;
    }
    return s;
}

/// What one processed run gives.
struct Outcome {
    bool ok = false;
    bool held = false;      // the span was taken for a continuous survey and solved
    bool singular = false;  // a singular stretch was held instead of integrated
    double plan = std::nan("");
    double endAzimuthError = std::nan("");  // closed azimuth at 680 m minus the truth [deg]
    double endAzimuthSigma = std::nan("");  // its predicted 1σ [deg]
    std::string reason;
};

/// N/E of the trajectory at md (on the arc between its points).
bool trajectoryAt(const std::vector<TrajectoryPoint>& path, double md, double& north,
                  double& east) {
    for (std::size_t i = 0; i < path.size(); ++i) {
        if (std::abs(path[i].station.measuredDepth - md) < 1e-6) {
            north = path[i].north;
            east = path[i].east;
            return true;
        }
        if (i > 0 && path[i].station.measuredDepth > md && path[i - 1].station.measuredDepth < md) {
            const TrajectoryPoint q = interpolateOnArc(path[i - 1], path[i], md);
            north = q.north;
            east = q.east;
            return true;
        }
    }
    return false;
}

Outcome processOne(const ScenarioSettings& s, double hold1 = degToRad(2.0),
                   double hold2 = degToRad(1.0)) {
    Outcome out;
    auto made = makeScenario("bystrinskoye", s);
    if (!made) {
        out.reason = made.error();
        return out;
    }
    Scenario scenario = std::move(made).value();
    for (ProgrammeItem& item : scenario.setup.programme)
        if (auto* span = std::get_if<ContinuousSpan>(&item)) {
            span->holdError1 = hold1;
            span->holdError2 = hold2;
        }
    const auto sim = scenario.simulate();
    if (!sim) {
        out.reason = sim.error();
        return out;
    }
    const auto processed = processLog(sim->log, ProcessingSettings{});
    if (!processed) {
        out.reason = processed.error();
        return out;
    }
    const RunSurvey& run = processed->run;
    if (run.continuous.size() != 1) {
        out.reason = std::to_string(run.continuous.size()) + " continuous spans";
        return out;
    }
    const ContinuousSpanReport& rep = run.continuous.front();
    out.held = rep.solved && rep.result.has_value();
    if (!out.held) {
        std::ostringstream why;
        why << rep.reason;
        out.reason = why.str();
        return out;
    }
    out.singular = rep.result->singularSeconds > 0.0;
    for (const Message& f : rep.result->flags)
        out.singular = out.singular || f.kind == MessageKind::SpanSingular ||
                       f.kind == MessageKind::SpanSingularToEnd;
    const PathTruthRow* tie = truthAt(*sim, kTie);
    const PathTruthRow* end = truthAt(*sim, kEnd);
    double n0 = 0.0, e0 = 0.0, n1 = 0.0, e1 = 0.0;
    if (!tie || !end || !trajectoryAt(processed->trajectory, kTie, n0, e0) ||
        !trajectoryAt(processed->trajectory, kEnd, n1, e1)) {
        out.reason = "the trajectory or the truth does not reach 10 m and 680 m";
        return out;
    }
    out.plan =
        std::hypot((n1 - n0) - (end->north - tie->north), (e1 - e0) - (end->east - tie->east));
    out.endAzimuthError = diffDeg(rep.result->endAzimuth.value, end->azimuth);
    out.endAzimuthSigma = units::radToDeg(rep.result->endAzimuth.sigma);
    out.ok = true;
    return out;
}

void expectSolved(const Outcome& o, const std::string& what) {
    EXPECT_TRUE(o.ok) << what << ": " << o.reason;
    EXPECT_TRUE(o.held) << what << ": " << o.reason;
    EXPECT_FALSE(o.singular) << what;
}

double rms(const std::vector<Outcome>& v) {
    double s = 0.0;
    for (const Outcome& o : v)
        s += o.plan * o.plan;
    return std::sqrt(s / static_cast<double>(v.size()));
}

/// Runs `n` seeds in parallel through `make` (index → outcome), in index order.
template <class Make>
std::vector<Outcome> many(std::size_t n, Make make) {
    std::vector<Outcome> out(n);
    parallelFor(n, [&](std::size_t i) { out[i] = make(i); });
    return out;
}

TEST(ContinuousStability, SampleRateSystematicErrorsOnly) {
    // Three seeds; each at 50 Hz and at 200 Hz with no white noise at all.
    constexpr std::size_t kSeeds = 3;
    const std::vector<Outcome> r = many(2 * kSeeds, [](std::size_t i) {
        return processOne(settingsFor(i % 2 ? 200.0 : 50.0, 11 + i / 2, false));
    });
    std::printf("| seed | plan at 680 m, 50 Hz | 200 Hz | difference | dA 50 Hz | dA 200 Hz |\n");
    for (std::size_t k = 0; k < kSeeds; ++k) {
        const Outcome &a = r[2 * k], &b = r[2 * k + 1];
        expectSolved(a, "50 Hz seed " + std::to_string(11 + k));
        expectSolved(b, "200 Hz seed " + std::to_string(11 + k));
        std::printf("| %zu | %.4f m | %.4f m | %.4f m (%.1f %%) | %.4f° | %.4f° |\n", 11 + k,
                    a.plan, b.plan, b.plan - a.plan,
                    100.0 * std::abs(b.plan - a.plan) / std::max(a.plan, b.plan), a.endAzimuthError,
                    b.endAzimuthError);
        // Within 5 % of each other, or 5 mm where the error itself is a few centimetres.
        EXPECT_LE(std::abs(a.plan - b.plan), std::max(0.05 * std::max(a.plan, b.plan), 0.005))
            << "seed " << 11 + k;
    }
}

/// The rms of the plan errors of two sets of runs, paired by seed: rms_a² − rms_b² = mean(d),
/// d = e_a² − e_b², with its 1σ sd(d)/√n, and the ratio rms_b / rms_a with its 1σ (delta method).
struct Paired {
    double rmsA = 0.0, rmsB = 0.0, meanD = 0.0, seD = 0.0, ratio = 0.0, ratioSigma = 0.0;
    double sigmaA = 0.0, sigmaB = 0.0;  // mean predicted σ of the closed end azimuth [deg]
};

Paired paired(const std::vector<Outcome>& a, const std::vector<Outcome>& b) {
    Paired p;
    const auto n = static_cast<double>(a.size());
    double sumD = 0.0, sumD2 = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) {
        const double d = a[k].plan * a[k].plan - b[k].plan * b[k].plan;
        sumD += d;
        sumD2 += d * d;
        p.sigmaA += a[k].endAzimuthSigma / n;
        p.sigmaB += b[k].endAzimuthSigma / n;
    }
    p.rmsA = rms(a);
    p.rmsB = rms(b);
    p.meanD = sumD / n;
    p.seD = std::sqrt(std::max(0.0, sumD2 / n - p.meanD * p.meanD) / (n - 1.0));
    p.ratio = p.rmsB / p.rmsA;
    p.ratioSigma = p.seD / (2.0 * p.rmsA * p.rmsA);
    return p;
}

/// Runs the pairs (even index: a, odd: b) and splits them, every run solved.
bool split(const std::vector<Outcome>& r, const char* a, const char* b, std::uint64_t seed0,
           std::vector<Outcome>& outA, std::vector<Outcome>& outB) {
    for (std::size_t k = 0; 2 * k + 1 < r.size(); ++k) {
        expectSolved(r[2 * k], std::string(a) + " seed " + std::to_string(seed0 + k));
        expectSolved(r[2 * k + 1], std::string(b) + " seed " + std::to_string(seed0 + k));
        if (!r[2 * k].ok || !r[2 * k + 1].ok)
            return false;
        outA.push_back(r[2 * k]);
        outB.push_back(r[2 * k + 1]);
    }
    return true;
}

TEST(ContinuousStability, SampleRateWithNoiseRmsAgrees) {
    const auto n = static_cast<std::size_t>(runs());
    const std::vector<Outcome> r = many(2 * n, [](std::size_t i) {
        return processOne(settingsFor(i % 2 ? 200.0 : 50.0, 300 + i / 2, true));
    });
    std::vector<Outcome> at50, at200;
    if (!split(r, "50 Hz", "200 Hz", 300, at50, at200))
        return;
    const Paired p = paired(at50, at200);
    std::printf(
        "%zu runs with noise: rms plan at 680 m 50 Hz %.4f m, 200 Hz %.4f m, ratio %.3f +- %.3f "
        "(1 sigma); rms50^2 - rms200^2 = %.4f +- %.4f m^2; predicted sigma of the closed dA at "
        "680 m %.4f deg vs %.4f deg\n",
        n, p.rmsA, p.rmsB, p.ratio, p.ratioSigma, p.meanD, p.seD, p.sigmaA, p.sigmaB);
    // The same seeds draw the same systematic errors at both rates, but the white noise (which
    // dominates here: the stations' alignment, 0.5° rms with 40 s dwells) is drawn afresh per
    // rate, so the pairs are nearly independent and the ratio's 1σ over 40 runs is ≈ 0.1: the
    // issue's 5 % is checked on the noise-free run above; here the paired difference must lie
    // within 3σ of 0 (no effect of the rate beyond chance), and the predicted σ (a function of
    // the noise densities and the geometry only) within 5 %.
    EXPECT_LE(std::abs(p.meanD), 3.0 * p.seD);
    EXPECT_NEAR(p.sigmaB / p.sigmaA, 1.0, 0.05);
}

TEST(ContinuousStability, StabilisationErrorOfTenDegrees) {
    // The same runs with the default ±3° hold (2° + 1°) and with ±10° (7° + 3°), at 50 Hz.
    const auto n = static_cast<std::size_t>(std::max(4, runs() / 2));
    const auto hold = [](std::size_t i) { return i % 2 ? degToRad(7.0) : degToRad(2.0); };
    const auto hold2 = [](std::size_t i) { return i % 2 ? degToRad(3.0) : degToRad(1.0); };
    // First the systematic errors alone (3 seeds), then with the white noise (n seeds).
    constexpr std::size_t kSeeds = 3;
    const std::vector<Outcome> sys = many(2 * kSeeds, [&](std::size_t i) {
        return processOne(settingsFor(50.0, 11 + i / 2, false), hold(i), hold2(i));
    });
    std::printf("| seed | plan at 680 m, hold ±3° | ±10° | difference | dA ±3° | dA ±10° |\n");
    for (std::size_t k = 0; k < kSeeds; ++k) {
        const Outcome &a = sys[2 * k], &b = sys[2 * k + 1];
        expectSolved(a, "±3° seed " + std::to_string(11 + k));
        expectSolved(b, "±10° seed " + std::to_string(11 + k));
        std::printf("| %zu | %.4f m | %.4f m | %.4f m | %.4f° | %.4f° |\n", 11 + k, a.plan, b.plan,
                    b.plan - a.plan, a.endAzimuthError, b.endAzimuthError);
        // The hold's share: 1/sin ψ ≤ 1.5 % on the drift's error, and cos ψ ≤ 0.17 on what is
        // left of the transverse accelerometer biases through θ̇ cos ψ: millimetres here.
        EXPECT_LE(std::abs(a.plan - b.plan), 0.01) << "seed " << 11 + k;
    }
    const std::vector<Outcome> r = many(2 * n, [&](std::size_t i) {
        return processOne(settingsFor(50.0, 300 + i / 2, true), hold(i), hold2(i));
    });
    std::vector<Outcome> small, large;
    if (!split(r, "±3°", "±10°", 300, small, large))
        return;
    double maxDiff = 0.0;
    for (std::size_t k = 0; k < n; ++k)
        maxDiff = std::max(maxDiff, std::abs(small[k].plan - large[k].plan));
    const Paired p = paired(small, large);
    std::printf(
        "%zu runs with noise at 50 Hz: rms plan at 680 m hold ±3° %.4f m, ±10° %.4f m, ratio "
        "%.3f +- %.3f (1 sigma), max |difference| %.4f m; predicted sigma of the closed dA "
        "%.4f deg vs %.4f deg\n",
        n, p.rmsA, p.rmsB, p.ratio, p.ratioSigma, maxDiff, p.sigmaA, p.sigmaB);
    // Here the pairs share the noise (same seed, same rate: the stations see the same samples
    // but for the closing station's frame angle, which follows the hold), so the ratio is sharp.
    EXPECT_LE(std::abs(p.meanD), 3.0 * p.seD + 1e-4);
    EXPECT_NEAR(p.ratio, 1.0, 0.05);
    EXPECT_NEAR(p.sigmaB / p.sigmaA, 1.0, 0.05);
    // At 200 Hz the accelerometer noise per sample is twice 50 Hz's (2.7° of ψ per sample at 5°
    // inclination): the ±10° hold is still taken for a survey.
    const std::vector<Outcome> fast = many(2, [&](std::size_t i) {
        return processOne(settingsFor(200.0, 300 + i, true), degToRad(7.0), degToRad(3.0));
    });
    for (const Outcome& o : fast)
        expectSolved(o, "±10° at 200 Hz");
}

TEST(ContinuousStability, TenDegreeHoldOnShortSpansIsTaken) {
    // Five spans of 134 m at 0.5 m/s between six stations, the housing turning 9–31° over each:
    // with a ±10° hold ψ spreads over 17–18°, more than half of most of those turns, which the
    // held-span test once took for a frame locked to the housing. The frame angle tells them
    // apart (it follows the housing's twist when held, stays put when locked): every span taken.
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
        ScenarioSettings s = settingsFor(20.0, seed, true);
        s.runSpeed = 0.5;
        s.stationDepths = {10, 144, 278, 412, 546, 680};
        Scenario scenario = makeScenario("bystrinskoye", s).value();
        for (ProgrammeItem& item : scenario.setup.programme)
            if (auto* span = std::get_if<ContinuousSpan>(&item)) {
                span->holdError1 = degToRad(7.0);
                span->holdError2 = degToRad(3.0);
            }
        const auto sim = scenario.simulate();
        ASSERT_TRUE(sim.ok()) << sim.error();
        const auto processed = processLog(sim->log, ProcessingSettings{});
        ASSERT_TRUE(processed.ok()) << processed.error();
        ASSERT_EQ(processed->run.continuous.size(), 5u) << "seed " << seed;
        for (const ContinuousSpanReport& rep : processed->run.continuous)
            EXPECT_TRUE(rep.solved) << "seed " << seed << ": " << rep.reason;
    }
}

}  // namespace
}  // namespace apsida::test
