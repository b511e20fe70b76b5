// The continuous survey of conventions §6 (core/continuous/ContinuousSurvey.h) on simulated runs: a
// perfect probe started from the true azimuth follows the truth; a drift error grows the azimuth
// error as δb ∫ dt / (sin θ sin ψ); the closure moves the run onto a closing station in proportion
// to the σ's; a near-vertical stretch is held and flagged; the frame-held test tells a continuous
// run from a travel; and the filters of core/base/SignalFilter.h.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "ContinuousSupport.h"
#include "MessagePrint.h"
#include "core/base/EarthModel.h"
#include "core/base/SignalFilter.h"
#include "core/base/Units.h"
#include "core/continuous/ContinuousSurvey.h"
#include "core/continuous/SmallAngle.h"
#include "core/simulation/ProbeSimulator.h"
#include "core/simulation/SimulationScenarios.h"
#include "core/simulation/WellProfile.h"

namespace apsida::test {
namespace {

using namespace apsida::core;
using units::degToRad;

ScenarioSettings perfectBystrinskoye(double rate = 50.0) {
    ScenarioSettings s = scenarioSettings("bystrinskoye").value();
    s.sensorErrors = false;
    s.sampleRate = rate;
    s.dwell = 20.0;
    return s;
}

Simulation simulateWithBias(const ScenarioSettings& s, double bias) {
    auto scenario = makeScenario("bystrinskoye", s);
    EXPECT_TRUE(scenario.ok()) << scenario.error();
    Scenario sc = std::move(scenario).value();
    sc.setup.errors.gyroBias = bias;
    auto sim = sc.simulate();
    EXPECT_TRUE(sim.ok()) << sim.error();
    return std::move(sim).value();
}

ContinuousResult solve(const Simulation& sim, const StationFix& start,
                       const std::optional<StationFix>& end = std::nullopt) {
    const auto span = heldSpan(sim.log.samples);
    EXPECT_TRUE(span.has_value());
    const EarthModel earth(sim.log.site.latitude, sim.log.site.groundElevation.value_or(0.0));
    auto r = solveContinuous(sim.log.samples, *span, start, end, earth, sim.log.probe.gyro, {});
    EXPECT_TRUE(r.ok()) << r.error();
    return std::move(r).value();
}

struct Misfit {
    double maxAzimuth = 0.0, maxInclination = 0.0, endAzimuth = 0.0;  // [deg], end signed
    std::size_t compared = 0;
};

Misfit compare(const Simulation& sim, const ContinuousResult& r, bool open = false) {
    Misfit m;
    for (const ContinuousPoint& p : r.points) {
        const PathTruthRow* t = truthAt(sim, p.measuredDepth);
        EXPECT_NE(t, nullptr) << p.measuredDepth;
        if (!t)
            continue;
        const double da = diffDeg(open ? p.azimuthOpen : p.azimuth, t->azimuth);
        m.maxAzimuth = std::max(m.maxAzimuth, std::abs(da));
        m.maxInclination =
            std::max(m.maxInclination, std::abs(units::radToDeg(p.inclination - t->inclination)));
        m.endAzimuth = da;
        ++m.compared;
    }
    return m;
}

// The perfect probe's residual (0.018° of azimuth, 0.005° of inclination) is the centripetal
// acceleration of the build, which tilts θ and ψ and is not removed (the tangential one of the
// speed ramps is: left in, it cost 0.03° here and 0.08° rms over random hold phases). It does not
// depend on the sampling rate (20, 50 and 100 Hz alike).
TEST(ContinuousSurvey, PerfectProbeFromTheTrueAzimuthFollowsTheTruth) {
    const Simulation sim = simulateBystrinskoye(perfectBystrinskoye());
    const ContinuousResult r = solve(sim, truthFix(sim, 0, 0.0));
    const Misfit m = compare(sim, r);
    std::printf("perfect probe: %zu points, max |dA| %.5f deg, max |dtheta| %.5f deg\n", m.compared,
                m.maxAzimuth, m.maxInclination);
    // 20 … 670 m: the span ends 5 cm above the closing station at 680 m (the segmenter's still
    // tolerance), so its last multiple of 10 m is 670 m; the end azimuth is at the span's end.
    EXPECT_EQ(m.compared, 66u);
    EXPECT_EQ(r.points.back().measuredDepth, 670.0);
    EXPECT_LT(m.maxAzimuth, 0.025);
    EXPECT_LT(m.maxInclination, 0.01);
    EXPECT_NEAR(diffDeg(r.endAzimuth.value, sim.truth.stations[1].azimuth), 0.0, 0.025);
    EXPECT_TRUE(r.flags.empty());
    EXPECT_TRUE(r.downward);
    EXPECT_EQ(r.singularSeconds, 0.0);
    EXPECT_EQ(r.endAzimuth.sigma, 0.0);  // exact fix, no drift σ, no noise: nothing predicted
    for (const ContinuousPoint& p : r.points) {
        EXPECT_FALSE(p.bridged);
        EXPECT_NEAR(std::sin(p.frameToolface), 1.0, 0.01);
    }
}

/// The azimuth error at the span's last point per unit of drift error [s], integrated by the test
/// over the output points (10 s apart) from the truth: w' = F w + 1/(sin θ sin ψ) with
/// F = ∂Ȧ/∂A = −Ω cos φ (cos A cos ψ + cos θ sin A sin ψ)/(sin θ sin ψ); F = 0 gives the paper's
/// plain ∫ dt/(sin θ sin ψ) (eq. 20).
double driftWeight(const Simulation& sim, const ContinuousResult& r, bool earthCoupling) {
    const double k = EarthModel::earthRate() * std::cos(sim.log.site.latitude);
    auto rates = [&](double t, const ContinuousPoint& p, double& f, double& g) {
        (void)t;
        const PathTruthRow* tr = truthAt(sim, p.measuredDepth);
        const double a = tr ? tr->azimuth : p.azimuth;
        const double sT = std::sin(p.inclination), sP = std::sin(p.frameToolface);
        g = 1.0 / (sT * sP);
        f = earthCoupling ? -k *
                                (std::cos(a) * std::cos(p.frameToolface) +
                                 std::cos(p.inclination) * std::sin(a) * sP) /
                                (sT * sP)
                          : 0.0;
    };
    double w = 0.0, t0 = r.span.startTime, f0 = 0.0, g0 = 0.0;
    rates(t0, r.points.front(), f0, g0);
    for (const ContinuousPoint& p : r.points) {
        double f = 0.0, g = 0.0;
        rates(p.time, p, f, g);
        const double h = p.time - t0, phi = std::exp(0.5 * h * (f + f0));
        w = phi * w + 0.5 * h * (phi * g0 + g);
        t0 = p.time;
        f0 = f;
        g0 = g;
    }
    return w;
}

TEST(ContinuousSurvey, KnownGyroBiasIsRemovedAndADriftErrorGrowsAsPredicted) {
    const double bias = units::degphToRadps(0.5);
    const Simulation sim = simulateWithBias(perfectBystrinskoye(), bias);
    const Simulation clean = simulateBystrinskoye(perfectBystrinskoye());
    const ContinuousResult r = solve(sim, truthFix(sim, 0, bias));
    const ContinuousResult r0 = solve(clean, truthFix(clean, 0, 0.0));
    const Misfit m = compare(sim, r);
    std::printf("bias known: max |dA| %.5f deg, max |dtheta| %.5f deg\n", m.maxAzimuth,
                m.maxInclination);
    EXPECT_LT(m.maxAzimuth, 0.04);
    EXPECT_LT(m.maxInclination, 0.01);
    ASSERT_EQ(r.points.size(), r0.points.size());
    for (std::size_t i = 0; i < r.points.size(); ++i)  // the same as the bias-free probe
        EXPECT_NEAR(diffDeg(r.points[i].azimuth, r0.points[i].azimuth), 0.0, 1e-6);

    // Drift taken 0.2 °/h too high: Ȧ gains +δb / (sin θ sin ψ), propagated by the Earth-rate
    // coupling F, which takes 2 % off the paper's plain ∫ dt/(sin θ sin ψ) on this well.
    const double db = units::degphToRadps(0.2);
    const ContinuousResult off = solve(sim, truthFix(sim, 0, bias + db));
    const double dEnd = diffDeg(off.points.back().azimuth, r.points.back().azimuth);
    const double expected = units::radToDeg(db * driftWeight(sim, off, true));
    const double plain = units::radToDeg(db * driftWeight(sim, off, false));
    std::printf("drift off by 0.2 deg/h: dA at 670 m %.4f deg, predicted %.4f deg (plain %.4f)\n",
                dEnd, expected, plain);
    EXPECT_GT(expected, 0.1);  // the case is not trivially small
    EXPECT_NEAR(dEnd, expected, 0.02 * expected);
    EXPECT_GT(plain, dEnd);
    // The solver's own prediction: a drift σ of δb gives an end σ of δb · w.
    StationFix fix = truthFix(sim, 0, bias);
    fix.driftSigma = db;
    const ContinuousResult predicted = solve(sim, fix);
    EXPECT_NEAR(units::radToDeg(predicted.points.back().azimuthSigma), dEnd, 0.02 * dEnd);
}

// A transverse accelerometer bias b_y tilts ψ by −b_y / sin θ, and θ̇ cos ψ turns it into
// b_y (cot θ0 − cot θ1) of azimuth; the start station's fitted biases (StationFix) remove it.
TEST(ContinuousSurvey, TheStationsTransverseAccelerometerBiasesAreRemoved) {
    const double by = 5e-4;
    auto scenario = makeScenario("bystrinskoye", perfectBystrinskoye());
    ASSERT_TRUE(scenario.ok());
    Scenario sc = std::move(scenario).value();
    sc.setup.errors.accelBias = Eigen::Vector3d(0.0, by, 0.0);
    auto simulated = sc.simulate();
    ASSERT_TRUE(simulated.ok());
    const Simulation& sim = *simulated;
    StationFix fix = truthFix(sim, 0, 0.0);
    const ContinuousResult left = solve(sim, fix);
    fix.accelBiasY = by;
    const ContinuousResult removed = solve(sim, fix);
    const Simulation clean = simulateBystrinskoye(perfectBystrinskoye());
    const ContinuousResult base = solve(clean, truthFix(clean, 0, 0.0));
    const double t0 = sim.truth.stations[0].inclination, t1 = left.points.back().inclination;
    const double expected = units::radToDeg(by * (1.0 / std::tan(t0) - 1.0 / std::tan(t1)));
    const double dLeft = diffDeg(left.points.back().azimuth, base.points.back().azimuth);
    const double dRemoved = diffDeg(removed.points.back().azimuth, base.points.back().azimuth);
    std::printf(
        "b_y 5e-4 g: dA at 670 m %.4f deg left in (b_y (cot t0 - cot t1) = %.4f), %.5f "
        "removed\n",
        dLeft, expected, dRemoved);
    EXPECT_NEAR(dLeft, expected, 0.1 * expected);
    EXPECT_NEAR(dRemoved, 0.0, 2e-3);
}

// The closing fixes are what a perfect probe started from the truth reaches (its 0.02° of
// acceleration residual left in), so that the closure is checked on its own.
TEST(ContinuousSurvey, ClosureMovesTheRunOntoTheClosingStationByTheSigmas) {
    const Simulation sim = simulateBystrinskoye(perfectBystrinskoye());
    const ContinuousResult base = solve(sim, truthFix(sim, 0, 0.0));
    const double err = degToRad(0.5);
    StationFix start = truthFix(sim, 0, 0.0);
    start.azimuth += err;
    start.azimuthSigma = degToRad(0.5);
    StationFix end = truthFix(sim, 1, 0.0);
    end.azimuth = base.endAzimuth.value;
    auto maxFromBase = [&](const ContinuousResult& r, bool open) {
        double mx = 0.0;
        for (std::size_t i = 0; i < r.points.size(); ++i)
            mx = std::max(mx, std::abs(diffDeg(open ? r.points[i].azimuthOpen : r.points[i].azimuth,
                                               base.points[i].azimuth)));
        return mx;
    };

    // A nearly exact closing station: the whole span goes onto the truth. The start error reaches
    // the end shrunk (the Earth-rate coupling: Φ ≈ 0.95 here), and the closure knows it.
    end.azimuthSigma = degToRad(1e-4);
    const ContinuousResult tight = solve(sim, start, end);
    ASSERT_TRUE(tight.closure.closed);
    const double misfit = units::radToDeg(tight.closure.misfit);
    std::printf("closure: misfit %.4f deg for 0.5 deg at the start, correction %.4f deg\n", misfit,
                units::radToDeg(tight.closure.initialAzimuthCorrection));
    EXPECT_GT(misfit, 0.45);
    EXPECT_LT(misfit, 0.49);
    EXPECT_NEAR(units::radToDeg(tight.closure.misfitSigma), 0.5 * misfit / 0.5, 1e-3);
    EXPECT_NEAR(units::radToDeg(tight.closure.initialAzimuthCorrection), 0.5, 1e-3);
    EXPECT_EQ(tight.closure.driftCorrectionStart, 0.0);  // drift σ 0: nothing to move
    EXPECT_LT(maxFromBase(tight, false), 1e-3);
    EXPECT_NEAR(maxFromBase(tight, true), 0.5, 0.005);  // at 20 m, Φ already < 1
    EXPECT_NEAR(diffDeg(tight.startAzimuth.value, sim.truth.stations[0].azimuth), 0.0, 1e-3);
    EXPECT_LT(units::radToDeg(tight.startAzimuth.sigma), 1e-3);
    EXPECT_TRUE(tight.flags.empty());

    // Equal σ at both ends (0.5° at the start is Φ·0.5° at the end): the correction splits by
    // the variances, 0.5 · Φ² / (Φ² + 1) at the start; the end σ is √(Φ²σ² · σ²/(Φ²σ² + σ²)).
    end.azimuthSigma = degToRad(0.5);
    const ContinuousResult equal = solve(sim, start, end);
    const double phi = misfit / 0.5, phi2 = phi * phi;
    EXPECT_NEAR(units::radToDeg(equal.closure.initialAzimuthCorrection), 0.5 * phi2 / (phi2 + 1),
                1e-3);
    EXPECT_NEAR(units::radToDeg(equal.startAzimuth.sigma), 0.5 / std::sqrt(phi2 + 1), 1e-3);
    EXPECT_NEAR(units::radToDeg(equal.endAzimuth.sigma), 0.5 * phi / std::sqrt(phi2 + 1), 1e-3);
    EXPECT_NEAR(diffDeg(equal.endAzimuth.value, base.endAzimuth.value), misfit / (phi2 + 1), 1e-3);

    // A drift uncertainty takes its share by its weight; a misfit far beyond its σ is flagged.
    start.driftSigma = units::degphToRadps(1.0);
    end.driftSigma = units::degphToRadps(1.0);
    end.azimuthSigma = degToRad(1e-4);
    const ContinuousResult drift = solve(sim, start, end);
    EXPECT_GT(drift.closure.driftCorrectionStart, 0.0);
    EXPECT_GT(drift.closure.driftCorrectionEnd, 0.0);
    EXPECT_LT(units::radToDeg(drift.closure.initialAzimuthCorrection), 0.5);
    EXPECT_NEAR(diffDeg(drift.endAzimuth.value, base.endAzimuth.value), 0.0, 1e-3);
    start.azimuthSigma = degToRad(0.05);
    start.driftSigma = end.driftSigma = 0.0;
    const ContinuousResult beyond = solve(sim, start, end);
    ASSERT_EQ(beyond.flags.size(), 1u);
    EXPECT_EQ(beyond.flags[0].kind, MessageKind::ClosureMisfit) << beyond.flags[0];
    EXPECT_GT(std::abs(beyond.flags[0].value(0)), 3.0 * beyond.flags[0].value(1));
}

/// A perfect probe on the profile `pts` (monotone): a station at 50 m, continuous to 450 m at
/// 20 Hz, a closing station there; latitude 61.1°.
Result<Simulation> nearVerticalRun(const std::vector<ProfilePoint>& pts) {
    auto profile =
        WellProfile::fromPoints(pts, ProfileOptions{ProfileInterpolation::Monotone, 0.0});
    if (!profile)
        return profile.failure();
    SimulationSetup setup;
    setup.site.latitude = degToRad(61.1);
    setup.sampleRate = 20.0;
    setup.startDepth = 50.0;
    PointStation st;
    st.measuredDepth = 50.0;
    st.dwell = 15.0;
    ContinuousSpan span;
    span.toDepth = 450.0;
    PointStation last = st;
    last.measuredDepth = 450.0;
    setup.programme = {st, span, last};
    return ProbeSimulator(std::move(profile).value(), setup).run();
}

TEST(ContinuousSurvey, NearVerticalStretchIsHeldBridgedAndFlagged) {
    // 5° → under 1° between ~150 and ~300 m → 8°, the azimuth constant while near vertical.
    std::vector<ProfilePoint> pts = {
        {0, degToRad(5), degToRad(60)},     {100, degToRad(5), degToRad(60)},
        {200, degToRad(0.8), degToRad(60)}, {260, degToRad(0.8), degToRad(60)},
        {350, degToRad(6), degToRad(60)},   {500, degToRad(8), degToRad(70)}};
    const auto sim = nearVerticalRun(pts);
    ASSERT_TRUE(sim.ok()) << sim.error();
    const ContinuousResult r = solve(*sim, truthFix(*sim, 0, 0.0));
    ASSERT_EQ(r.flags.size(), 1u);
    EXPECT_EQ(r.flags[0].kind, MessageKind::SpanSingular) << r.flags[0];
    EXPECT_LT(r.flags[0].value(0), r.flags[0].value(1));  // from … to … m
    std::printf("singular from %.1f m to %.1f m; %.0f s held\n", r.flags[0].value(0),
                r.flags[0].value(1), r.singularSeconds);
    EXPECT_GT(r.singularSeconds, 60.0);
    std::size_t bridged = 0;
    for (const ContinuousPoint& p : r.points) {
        const PathTruthRow* t = truthAt(*sim, p.measuredDepth);
        ASSERT_NE(t, nullptr);
        const bool low = t->inclination < degToRad(1.9);
        const bool high = t->inclination > degToRad(2.1);
        if (low) {
            EXPECT_TRUE(p.bridged) << p.measuredDepth;
        }
        if (high && p.measuredDepth < 150.0) {
            EXPECT_FALSE(p.bridged) << p.measuredDepth;
        }
        bridged += p.bridged ? 1 : 0;
        // The azimuth is constant where it was held: the run stays on the truth after it.
        EXPECT_NEAR(diffDeg(p.azimuth, t->azimuth), 0.0, high ? 0.05 : 0.2) << p.measuredDepth;
    }
    EXPECT_GE(bridged, 8u);
}

// The well turns while the azimuth is carried across a near-vertical stretch (5° of azimuth
// between 170 m and 280 m where the inclination is under 2°): the carried azimuth misses the turn,
// so the error after the stretch is real (over 1°), and the σ stated grows with what the well may
// turn while bridged (bridgedTurnRateSigma per metre), enough to hold it. The points after the
// stretch stay flagged up to the end (no fix follows); with the closing station the closure
// takes the bridge's error as noise (it is not one of its three unknowns), and every point still
// holds its error within its σ.
TEST(ContinuousSurvey, TurnWhileBridgedIsHeldInTheSigma) {
    std::vector<ProfilePoint> pts = {
        {0, degToRad(5), degToRad(60)},     {100, degToRad(5), degToRad(60)},
        {200, degToRad(0.8), degToRad(62)}, {260, degToRad(0.8), degToRad(66)},
        {350, degToRad(6), degToRad(68)},   {500, degToRad(8), degToRad(68)}};
    const auto sim = nearVerticalRun(pts);
    ASSERT_TRUE(sim.ok()) << sim.error();

    const ContinuousResult open = solve(*sim, truthFix(*sim, 0, 0.0));
    ASSERT_EQ(open.bridges.size(), 1u);
    const BridgedStretch& b = open.bridges.front();
    EXPECT_GT(b.toDepth - b.fromDepth, 60.0);
    double worstAfter = 0.0, sigmaBefore = 0.0, sigmaAfter = 0.0;
    for (const ContinuousPoint& p : open.points) {
        const PathTruthRow* t = truthAt(*sim, p.measuredDepth);
        ASSERT_NE(t, nullptr);
        const double e = diffDeg(p.azimuth, t->azimuth);
        const double sigma = units::radToDeg(p.azimuthSigma);
        if (p.measuredDepth < b.fromDepth) {
            sigmaBefore = std::max(sigmaBefore, sigma);
            continue;
        }
        EXPECT_LE(std::abs(e), 2.0 * sigma) << p.measuredDepth << " m: " << e << " deg";
        if (p.measuredDepth > b.toDepth + 5.0) {
            EXPECT_TRUE(p.bridged) << p.measuredDepth;  // flagged until the next fix
            worstAfter = std::max(worstAfter, std::abs(e));
            sigmaAfter = sigma;
        }
    }
    EXPECT_GT(worstAfter, 1.0);  // the profile turned while bridged: carrying it was not exact
    EXPECT_GT(sigmaAfter, sigmaBefore + 0.8 * units::radToDeg(0.05 * units::kDegree) *
                                            (b.toDepth - b.fromDepth));

    const ContinuousResult closed = solve(*sim, truthFix(*sim, 0, 0.0), truthFix(*sim, 1, 0.0));
    ASSERT_TRUE(closed.closure.closed);
    for (const ContinuousPoint& p : closed.points) {
        const PathTruthRow* t = truthAt(*sim, p.measuredDepth);
        ASSERT_NE(t, nullptr);
        const double e = diffDeg(p.azimuth, t->azimuth);
        EXPECT_LE(std::abs(e), 2.0 * units::radToDeg(p.azimuthSigma) + 0.05) << p.measuredDepth;
    }
}

TEST(ContinuousSurvey, HeldSpanTellsAContinuousRunFromATravel) {
    const Simulation run = simulateBystrinskoye(perfectBystrinskoye(10.0));
    EXPECT_TRUE(heldSpan(run.log.samples).has_value());

    ScenarioSettings s = scenarioSettings("stations").value();
    s.sampleRate = 10.0;
    s.dwell = 15.0;
    s.stationDepths = {50, 200, 400, 600};
    auto scenario = makeScenario("stations", s);
    ASSERT_TRUE(scenario.ok());
    auto sim = scenario->simulate();
    ASSERT_TRUE(sim.ok());
    auto seg = segmentRawLog(sim->log.samples);
    ASSERT_TRUE(seg.ok());
    ASSERT_EQ(seg->moving.size(), 3u);
    for (const SampleSpan& m : seg->moving)
        EXPECT_FALSE(isHeldSpan(sim->log.samples, m, {})) << m.startDepth;
}

TEST(SignalFilter, SmoothsConstantsAndRampsExactlyInTheInterior) {
    std::vector<double> c(200, 3.25), ramp(200);
    std::iota(ramp.begin(), ramp.end(), 0.0);
    for (double& v : ramp)
        v = 0.5 * v - 7.0;
    const std::size_t window = 10;  // made odd: 11, twice → 21 samples wide
    const auto sc = smoothZeroPhase(c, window);
    const auto sr = smoothZeroPhase(ramp, window);
    ASSERT_EQ(sc.size(), c.size());
    for (std::size_t i = 0; i < c.size(); ++i)
        EXPECT_NEAR(sc[i], 3.25, 1e-12);  // a constant everywhere, the ends included
    for (std::size_t i = 10; i + 10 < ramp.size(); ++i)
        EXPECT_NEAR(sr[i], ramp[i], 1e-12) << i;
    // A window < 2 leaves the signal unchanged.
    EXPECT_EQ(smoothZeroPhase(ramp, 1), ramp);
}

TEST(SignalFilter, TheStreamedMovingAverageIsTheWholeSeriesOneBitForBit) {
    // Fed in uneven pieces from a ring, as the continuous solver feeds it: each pass equals
    // smoothZeroPhaseInPlace's pass exactly, the ends and windows longer than the series included.
    std::mt19937_64 rng(17);
    std::normal_distribution<double> noise(0.0, 1.0);
    for (const std::size_t n : {1UL, 2UL, 7UL, 40UL, 1000UL, 20000UL})
        for (const std::size_t window : {0UL, 1UL, 2UL, 3UL, 10UL, 101UL, 5000UL}) {
            std::vector<double> x(n);
            for (std::size_t i = 0; i < n; ++i)
                x[i] = 1e3 * std::sin(1e-3 * static_cast<double>(i)) + noise(rng);
            const std::vector<double> whole = smoothZeroPhase(x, window);
            MovingAverageStream first(n, window), second(n, window);
            std::vector<double> mid(n, std::nan("")), out(n, std::nan(""));
            std::size_t fed = 0, piece = 1;
            while (second.produced() < n) {
                fed = std::min(n, fed + piece);
                piece = piece * 3 % 97 + 1;
                first.advance(
                    fed, [&](std::size_t i) { return x[i]; },
                    [&](std::size_t i, double v) { mid[i] = v; });
                second.advance(
                    first.produced(), [&](std::size_t i) { return mid[i]; },
                    [&](std::size_t i, double v) { out[i] = v; });
            }
            for (std::size_t i = 0; i < n; ++i)
                ASSERT_EQ(out[i], whole[i]) << "n " << n << " window " << window << " at " << i;
            // Two series advanced together: each as one pass of its own.
            std::vector<double> y(n);
            for (std::size_t i = 0; i < n; ++i)
                y[i] = 3.0 - 0.25 * x[i] * x[i];
            auto onePass = [&](const std::vector<double>& v) {
                MovingAverageStream alone(n, window);
                std::vector<double> r(n);
                alone.advance(
                    n, [&](std::size_t j) { return v[j]; },
                    [&](std::size_t i, double value) { r[i] = value; });
                return r;
            };
            const std::vector<double> aloneX = onePass(x), aloneY = onePass(y);
            MovingAverageStreams<2> both(n, window);
            std::vector<double> outX(n, std::nan("")), outY(n, std::nan(""));
            for (std::size_t have = 0; both.produced() < n;) {
                have = std::min(n, have + piece);
                piece = piece * 5 % 89 + 1;
                both.advance(
                    have, [&](std::size_t c, std::size_t j) { return c == 0 ? x[j] : y[j]; },
                    [&](std::size_t c, std::size_t i, double v) { (c == 0 ? outX : outY)[i] = v; });
            }
            EXPECT_EQ(outX, aloneX) << "n " << n << " window " << window;
            EXPECT_EQ(outY, aloneY) << "n " << n << " window " << window;
        }
}

TEST(SignalFilter, FillsGapsLinearlyAndAtTheEnds) {
    const double nan = std::nan("");
    std::vector<double> v = {nan, 1.0, nan, nan, 4.0, 5.0, nan};
    EXPECT_EQ(fillGaps(v), 4u);
    EXPECT_EQ(v, (std::vector<double>{1.0, 1.0, 2.0, 3.0, 4.0, 5.0, 5.0}));
    std::vector<double> none = {nan, nan};
    EXPECT_EQ(fillGaps(none), 0u);
    EXPECT_TRUE(std::isnan(none[0]));
    std::vector<double> full = {1.0, 2.0};
    EXPECT_EQ(fillGaps(full), 0u);
}

TEST(SignalFilter, UnwrapsAngles) {
    std::vector<double> v;
    for (int i = 0; i < 50; ++i)  // 0.3 rad a step, four times round, wrapped to (−π, π]
        v.push_back(units::wrapPi(0.3 * i));
    unwrapAngles(v);
    for (int i = 0; i < 50; ++i)
        EXPECT_NEAR(v[static_cast<std::size_t>(i)], 0.3 * i, 1e-12);
    std::vector<double> down = {3.0, -3.1, 2.9};  // −π crossing, then back
    unwrapAngles(down);
    EXPECT_NEAR(down[1], -3.1 + 2.0 * units::kPi, 1e-12);
    EXPECT_NEAR(down[2], 2.9, 1e-12);
}

}  // namespace
}  // namespace apsida::test

namespace apsida::test {
namespace {

// The solver reads a gap-free series of the log in place and a series with gaps through a copy
// with its gaps filled (fillGaps): a log whose gaps inside the span were filled beforehand (read
// in place) gives bit for bit the same run as the log with the gaps, and the gaps of the gyro and
// the accelerometers are counted.
TEST(ContinuousSurvey, AGappedLogSolvesAsTheSameLogFilledBeforehand) {
    const Simulation sim = simulateBystrinskoye(perfectBystrinskoye());
    const auto span = heldSpan(sim.log.samples);
    ASSERT_TRUE(span.has_value());
    RawSamples gapped = sim.log.samples;
    const std::size_t mid = (span->begin + span->end) / 2;
    std::size_t counted = 0;
    for (std::vector<double>* v : {&gapped.accelX, &gapped.accelY, &gapped.accelZ, &gapped.gyroRate,
                                   &gapped.depth, &gapped.temperature}) {
        if (v->size() != gapped.size())
            continue;
        const bool isCounted = v != &gapped.depth && v != &gapped.temperature;
        for (std::size_t k = mid; k < mid + 7; ++k) {
            (*v)[k] = std::nan("");
            counted += isCounted ? 1 : 0;
        }
        (*v)[span->begin + 40] = std::nan("");
        counted += isCounted ? 1 : 0;
    }
    RawSamples filled = gapped;
    for (std::vector<double>* v : {&filled.accelX, &filled.accelY, &filled.accelZ, &filled.gyroRate,
                                   &filled.depth, &filled.temperature})
        fillGaps(*v);
    const EarthModel earth(sim.log.site.latitude, sim.log.site.groundElevation.value_or(0.0));
    const StationFix start = truthFix(sim, 0, 0.0);
    const auto a =
        solveContinuous(gapped, *span, start, std::nullopt, earth, sim.log.probe.gyro, {});
    const auto b =
        solveContinuous(filled, *span, start, std::nullopt, earth, sim.log.probe.gyro, {});
    ASSERT_TRUE(a.ok()) << a.error();
    ASSERT_TRUE(b.ok()) << b.error();
    EXPECT_EQ(a->filledSamples, counted);
    EXPECT_EQ(b->filledSamples, 0u);
    ASSERT_EQ(a->points.size(), b->points.size());
    ASSERT_GT(a->points.size(), 10u);
    for (std::size_t i = 0; i < a->points.size(); ++i) {
        EXPECT_EQ(a->points[i].azimuth, b->points[i].azimuth) << i;
        EXPECT_EQ(a->points[i].inclination, b->points[i].inclination) << i;
        EXPECT_EQ(a->points[i].measuredDepth, b->points[i].measuredDepth) << i;
        EXPECT_EQ(a->points[i].frameToolface, b->points[i].frameToolface) << i;
    }
    // And the gaps are not left as they were: the run stays on the truth.
    EXPECT_LT(compare(sim, *a).maxAzimuth, 0.03);
}

// A long span's per-sample stages run on a second thread (ContinuousSettings::secondThread),
// handed over through rings as the integration reaches them: the same run bit for bit as on one
// thread, with the sensor errors, the tool terms and a closing station, and with gaps.
TEST(ContinuousSurvey, TheSecondThreadGivesTheSameRunBitForBit) {
    ScenarioSettings settings = scenarioSettings("bystrinskoye").value();
    settings.sampleRate = 100.0;
    Simulation sim = simulateBystrinskoye(settings);
    const auto span = heldSpan(sim.log.samples);
    ASSERT_TRUE(span.has_value());
    ASSERT_GT(span->end - span->begin, 60000u);  // the second thread starts at 50 000
    for (std::size_t k = span->begin + 1000; k < span->end; k += 20011)
        sim.log.samples.accelY[k] = sim.log.samples.depth[k + 3] = std::nan("");
    const EarthModel earth(sim.log.site.latitude, sim.log.site.groundElevation.value_or(0.0));
    ContinuousSettings cfg;
    cfg.gyroErrors = GyroDataSheet{};
    cfg.latitudeSigma = 1e-4;
    const StationFix start = truthFix(sim, 0, 0.0), end = truthFix(sim, 1, 0.0);
    ContinuousSettings one = cfg;
    one.secondThread = false;
    const auto a =
        solveContinuous(sim.log.samples, *span, start, end, earth, sim.log.probe.gyro, cfg);
    const auto b =
        solveContinuous(sim.log.samples, *span, start, end, earth, sim.log.probe.gyro, one);
    ASSERT_TRUE(a.ok()) << a.error();
    ASSERT_TRUE(b.ok()) << b.error();
    ASSERT_EQ(a->points.size(), b->points.size());
    ASSERT_GT(a->points.size(), 50u);
    EXPECT_GT(a->filledSamples, 0u);
    EXPECT_EQ(a->filledSamples, b->filledSamples);
    EXPECT_EQ(a->closure.misfit, b->closure.misfit);
    EXPECT_EQ(a->endAzimuth.value, b->endAzimuth.value);
    EXPECT_EQ(a->endAzimuth.sigma, b->endAzimuth.sigma);
    for (std::size_t i = 0; i < a->points.size(); ++i) {
        const ContinuousPoint &p = a->points[i], &q = b->points[i];
        EXPECT_EQ(p.time, q.time) << i;
        EXPECT_EQ(p.measuredDepth, q.measuredDepth) << i;
        EXPECT_EQ(p.inclination, q.inclination) << i;
        EXPECT_EQ(p.frameToolface, q.frameToolface) << i;
        EXPECT_EQ(p.azimuth, q.azimuth) << i;
        EXPECT_EQ(p.azimuthOpen, q.azimuthOpen) << i;
        EXPECT_EQ(p.azimuthSigma, q.azimuthSigma) << i;
        EXPECT_EQ(p.h0, q.h0) << i;
        EXPECT_EQ(p.v, q.v) << i;
        EXPECT_EQ(p.toolSensitivity, q.toolSensitivity) << i;
    }
}

// The solver steps over two samples at a time where three are evenly spaced (the middle one the
// midpoint) and over one elsewhere. The same log with every other time moved by 10⁻⁷ s (no longer
// evenly spaced, so every step is one sample long, the inputs linear in between) gives the same
// run to far below its σ: the gyro rate enters both alike (the trapezoid over the samples), only
// the smooth inputs are read at the sample instead of between two.
TEST(ContinuousSurvey, StepsOfTwoSamplesAgreeWithStepsOfOne) {
    ScenarioSettings settings = scenarioSettings("bystrinskoye").value();
    Simulation sim = simulateBystrinskoye(settings);
    const auto span = heldSpan(sim.log.samples);
    ASSERT_TRUE(span.has_value());
    RawSamples uneven = sim.log.samples;
    for (std::size_t k = 0; k < uneven.size(); k += 2)
        uneven.time[k] += 1e-7;
    const EarthModel earth(sim.log.site.latitude, sim.log.site.groundElevation.value_or(0.0));
    ContinuousSettings cfg;
    cfg.latitudeSigma = 1e-4;
    const StationFix start = truthFix(sim, 0, 0.0), end = truthFix(sim, 1, 0.0);
    const auto two =
        solveContinuous(sim.log.samples, *span, start, end, earth, sim.log.probe.gyro, cfg);
    const auto one = solveContinuous(uneven, *span, start, end, earth, sim.log.probe.gyro, cfg);
    ASSERT_TRUE(two.ok()) << two.error();
    ASSERT_TRUE(one.ok()) << one.error();
    ASSERT_EQ(two->points.size(), one->points.size());
    ASSERT_GT(two->points.size(), 50u);
    double worstAzimuth = 0.0, worstSigma = 0.0, worstTool = 0.0;
    for (std::size_t i = 0; i < two->points.size(); ++i) {
        const ContinuousPoint &p = two->points[i], &q = one->points[i];
        EXPECT_EQ(p.measuredDepth, q.measuredDepth) << i;
        worstAzimuth = std::max(worstAzimuth, std::abs(p.azimuth - q.azimuth));
        worstSigma = std::max(worstSigma, std::abs(p.azimuthSigma / q.azimuthSigma - 1.0));
        for (std::size_t j = 0; j < p.toolSensitivity.size(); ++j)
            worstTool = std::max(worstTool, std::abs(p.toolSensitivity[j] - q.toolSensitivity[j]) /
                                                std::max(1e-9, std::abs(q.toolSensitivity[j])));
        EXPECT_LT(std::abs(p.azimuth - q.azimuth), 2e-5) << i;  // 0.001°
    }
    std::printf(
        "two-sample against one-sample steps: azimuth %.2e rad, sigma %.2e, tool "
        "sensitivities %.2e relative at worst\n",
        worstAzimuth, worstSigma, worstTool);
    EXPECT_LT(worstSigma, 1e-3);
    EXPECT_GT(worstAzimuth, 0.0) << "the two runs should not be one";
}

// The solver's next-sample trigonometry (core/continuous/SmallAngle.h): chains of sinCosNear over
// steps of the size a sample moves θ, ψ or the azimuth (up to 10⁻³ rad, of either sign, and now
// and then a larger one it takes directly), refreshed every 64 as the solver does, stay within
// 3·10⁻¹⁵ of the C library's sin and cos of the same angle over a million steps (1.9·10⁻¹⁵ seen:
// a few units in the last place a step; a series cut one term shorter is off by 4·10⁻¹⁴ a step).
TEST(SmallAngle, ChainsOfTheAdditionTheoremStayWithinUlpsOfLibm) {
    std::mt19937_64 rng(64);
    std::uniform_real_distribution<double> small(-1e-3, 1e-3), start(-7.0, 7.0);
    double worst = 0.0;
    double angle = start(rng);
    SinCos trig = sinCos(angle);
    for (int i = 1; i <= 1000000; ++i) {
        double delta = small(rng);
        if (i % 997 == 0)
            delta *= 50.0;  // beyond the series: taken directly
        else if (i % 5 == 0)
            delta *= 1e-6;  // a still frame
        angle += delta;
        trig = i % 64 != 0 ? sinCosNear(trig, angle, delta) : sinCos(angle);
        worst = std::max(
            {worst, std::abs(trig.s - std::sin(angle)), std::abs(trig.c - std::cos(angle))});
        ASSERT_LE(worst, 3e-15) << "step " << i << ", angle " << angle;
    }
    EXPECT_GT(worst, 0.0) << "the chain should not be libm itself";
}

// The group's angles from the first one's (anglesNear, the solver's θ and ψ): within a few 10⁻¹⁶
// rad of the C library's atan2 (modulo 2π, where a group crosses ±π) for vectors in every
// quadrant, turning up to ±0.08 rad from the group's first (beyond the series' 0.05: taken
// directly), of any length, with zero and non-finite vectors among them; and not libm itself.
TEST(SmallAngle, AnglesNearAgreeWithTheCLibrarysAtan2) {
    std::mt19937_64 rng(2026);
    std::uniform_real_distribution<double> base(-3.2, 3.2), turn(-0.08, 0.08), length(0.01, 20.0);
    double worst = 0.0;
    int fromSeries = 0;
    for (int group = 0; group < 20000; ++group) {
        const std::size_t count = 1 + static_cast<std::size_t>(group) % kAnglesGroup;
        const double a0 = base(rng);
        std::array<double, kAnglesGroup> y{}, x{}, out{};
        for (std::size_t i = 0; i < count; ++i) {
            const double a = a0 + (i == 0 ? 0.0 : turn(rng)), r = length(rng);
            y[i] = r * std::sin(a);
            x[i] = r * std::cos(a);
        }
        if (group % 101 == 0 && count > 3) {
            y[2] = x[2] = 0.0;  // a zero vector
            y[3] = std::nan("");
        }
        if (group % 103 == 0 && count > 1)
            x[0] = y[0] = 0.0;  // a zero first vector: every other one directly
        anglesNear(y.data(), x.data(), count, out.data());
        for (std::size_t i = 0; i < count; ++i) {
            const double expected = std::atan2(y[i], x[i]);
            if (std::isnan(expected)) {
                EXPECT_TRUE(std::isnan(out[i])) << group << " " << i;
                continue;
            }
            const double d = std::remainder(out[i] - expected, 2.0 * units::kPi);
            worst = std::max(worst, std::abs(d));
            fromSeries += out[i] != expected ? 1 : 0;
            ASSERT_LE(std::abs(d), 1e-15) << "group " << group << ", vector " << i;
        }
    }
    std::printf("anglesNear: %.2e rad from atan2 at worst, %d of the angles not libm's own\n",
                worst, fromSeries);
    EXPECT_LE(worst, 9e-16);
    EXPECT_GT(fromSeries, 10000);
}

}  // namespace
}  // namespace apsida::test
