// End-to-end Monte Carlo of the point survey (simulator → segmentation → station): raw samples of
// random wells (SimulationScenarios randomWell: latitude 40–70°, θ 3–70°, A and housing toolface
// uniform; sensor errors of shared/reference/sample-logs/README.md, drawn afresh per well) go
// through processRun, the processing of a whole run, and its point survey (RunSurvey::point) is
// scored. Every station must be found with its five positions and solved;
// the inclination error stays below 0.05°; and the error of each azimuth formula (sin, tg, ML),
// of the chosen azimuth, the housing toolface and the housing-mark heading, divided by its own
// predicted σ (conventions §4–§5, σ of the whole budget), has an RMS within 0.8–1.25.
// The simulator draws bias, trend and scale factors once per run, so the stations of one well
// share them: many wells with few stations each.
// Then the named scenarios `whipstock` (near vertical, heading and toolface within 3σ) and
// `stations` (deviated to 89°), over several seeds; at 89° the quadrant of sin and ML is
// nearly undetermined and a wrong one is scored against the mirror branch and counted
// (azimuthError).
//
// APSIDA_MC_WELLS sets the number of random wells (default 60, 4–6 stations each: 300 stations)
// and APSIDA_MC_RATE the sampling rate (default 10 Hz); the `accuracy` label runs 400 wells
// (2000 stations) at 50 Hz. The wells (and the seeds of the named scenarios) run on all cores
// (Parallel.h): each is tallied on its own and the tallies merged in index order, so the figures
// do not depend on the thread count.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "MessagePrint.h"
#include "Parallel.h"
#include "SyntheticStation.h"
#include "core/base/Units.h"
#include "core/processing/RunSurvey.h"
#include "core/simulation/SimulationScenarios.h"
#include "core/station/ErrorPropagation.h"
#include "core/station/StationState.h"

namespace apsida::test {
namespace {

using namespace apsida::core;
using units::degToRad;
using units::radToDeg;

int wells() {
    const char* env = std::getenv("APSIDA_MC_WELLS");
    const int n = env ? std::atoi(env) : 0;
    return n >= 10 ? n : 60;
}

/// Sampling rate of the simulated logs [Hz]: 10 Hz keeps CI short (the σ of a position mean
/// depends on the dwell, not on the rate); APSIDA_MC_RATE overrides it (the `accuracy` run: the
/// scenarios' 50 Hz).
double sampleRate() {
    const char* env = std::getenv("APSIDA_MC_RATE");
    const double r = env ? std::atof(env) : 0.0;
    return r > 0.0 ? r : 10.0;
}

/// Errors normalised by their predicted σ, and the plain errors.
struct Normalised {
    double sumSqZ = 0.0, sumSqError = 0.0, maxAbsZ = 0.0;
    int n = 0;
    void add(double error, double sigma) {
        const double z = error / sigma;
        sumSqZ += z * z;
        sumSqError += error * error;
        maxAbsZ = std::max(maxAbsZ, std::abs(z));
        ++n;
    }
    void merge(const Normalised& o) {
        sumSqZ += o.sumSqZ;
        sumSqError += o.sumSqError;
        maxAbsZ = std::max(maxAbsZ, o.maxAbsZ);
        n += o.n;
    }
    [[nodiscard]] double rmsZ() const { return n ? std::sqrt(sumSqZ / n) : 0.0; }
    [[nodiscard]] double rmsDeg() const { return n ? radToDeg(std::sqrt(sumSqError / n)) : 0.0; }
};

struct Tally {
    int truthStations = 0, found = 0, extra = 0, missing = 0, rejected = 0, wrongPositions = 0;
    int earthRateFlags = 0;
    double maxInclinationError = 0.0;  // [rad]
    Normalised sin, tg, ml, chosen, toolface, heading;
    int chosenSin = 0, chosenTg = 0;
    int quadrantAmbiguous = 0, quadrantFlips = 0;
    double maxFlippedInclination = 0.0;  // [rad]

    void merge(const Tally& o) {
        truthStations += o.truthStations;
        found += o.found;
        extra += o.extra;
        missing += o.missing;
        rejected += o.rejected;
        wrongPositions += o.wrongPositions;
        earthRateFlags += o.earthRateFlags;
        maxInclinationError = std::max(maxInclinationError, o.maxInclinationError);
        sin.merge(o.sin);
        tg.merge(o.tg);
        ml.merge(o.ml);
        chosen.merge(o.chosen);
        toolface.merge(o.toolface);
        heading.merge(o.heading);
        chosenSin += o.chosenSin;
        chosenTg += o.chosenTg;
        quadrantAmbiguous += o.quadrantAmbiguous;
        quadrantFlips += o.quadrantFlips;
        maxFlippedInclination = std::max(maxFlippedInclination, o.maxFlippedInclination);
    }
};

/// Tallies `count` scenarios (index → scenario) on all cores, merged in index order.
template <class MakeScenario>
Tally tallyAll(std::size_t count, MakeScenario make);

/// How many σ the sign of cos A stands from zero: the sin formula and ML take the quadrant from
/// the sign of C / cos θ = R cos A, whose σ grows as sec θ. Near horizontal a transverse gyro
/// cannot tell A from 180° − A (the Earth rate along the hole is not sensed) and the linearised
/// σ of sin and ML, which knows no second branch, no longer describes their error.
double quadrantSignificance(const StationResult& r) {
    const AngleOfState cosA = [](const StateVector& x) {
        const StationGeometry g = stationGeometry(x);
        return g.c / std::cos(g.inclination) / g.horizontalRate;
    };
    const double sigma = angleSigma(cosA, r.state, r.covariance);
    return sigma > 0.0 ? std::abs(cosA(r.state)) / sigma : 1e9;
}

/// The wrapped error of an azimuth from sin or ML. When the quadrant is in doubt (cos A less than
/// 3σ from 0) and the mirror branch 180° − A lies beyond 3σ of the estimate, a wrong quadrant is
/// not an error the linearised σ describes: the error is then taken to the nearer branch, and
/// `flipped` says whether that was the mirror.
double azimuthError(const AngleEstimate& a, double truth, double quadrantSigmas,
                    bool* ambiguous = nullptr, bool* flipped = nullptr) {
    const double direct = angleDiff(a.value, truth);
    const double mirror = angleDiff(a.value, units::kPi - truth);
    const bool doubt = quadrantSigmas < 3.0 &&
                       std::abs(units::wrapPi(units::kPi - 2.0 * a.value)) / 2.0 > 3.0 * a.sigma;
    const bool flip = doubt && std::abs(mirror) < std::abs(direct);
    if (ambiguous)
        *ambiguous = doubt;
    if (flipped)
        *flipped = flip;
    return flip ? mirror : direct;
}

/// Runs one simulated log through the point survey and adds its stations to the tally.
void survey(const Scenario& scenario, Tally& t) {
    const auto sim = scenario.simulate();
    ASSERT_TRUE(sim.ok()) << sim.error();
    const auto run = processRun(sim->log, RunSettings{});
    ASSERT_TRUE(run.ok()) << run.error();
    const auto& truth = sim->truth.stations;
    const auto& reports = run->point.stations;
    t.truthStations += static_cast<int>(truth.size());
    t.extra += std::max(0, static_cast<int>(reports.size()) - static_cast<int>(truth.size()));
    t.missing += std::max(0, static_cast<int>(truth.size()) - static_cast<int>(reports.size()));
    EXPECT_EQ(reports.size(), truth.size()) << scenario.name << " seed " << scenario.settings.seed;
    for (std::size_t i = 0; i < std::min(reports.size(), truth.size()); ++i) {
        const StationReport& rep = reports[i];
        const StationTruthRow& row = truth[i];
        const std::string where =
            scenario.name + " seed " + std::to_string(scenario.settings.seed) + " station " +
            std::to_string(i + 1) + " at " + std::to_string(row.measuredDepth) + " m";
        EXPECT_NEAR(rep.segment.depth, row.measuredDepth, 0.05) << where;
        EXPECT_LT(std::abs(rep.segment.startTime - row.startTime), 5.0) << where;
        if (rep.segment.positions.size() != static_cast<std::size_t>(scenario.settings.positions))
            ++t.wrongPositions;
        EXPECT_EQ(rep.segment.positions.size(),
                  static_cast<std::size_t>(scenario.settings.positions))
            << where;
        if (!rep.ok || !rep.result) {
            ++t.rejected;
            ADD_FAILURE() << where << " rejected: " << rep.reason;
            continue;
        }
        ++t.found;
        const StationResult& r = *rep.result;
        for (const Message& f : rep.flags)
            t.earthRateFlags += f.kind == MessageKind::EarthRateCheck;
        const double incError = std::abs(r.inclination.value - row.inclination);
        t.maxInclinationError = std::max(t.maxInclinationError, incError);
        EXPECT_LT(incError, degToRad(0.05)) << where;
        EXPECT_TRUE(r.azimuthDefined && r.toolfaceDefined) << where;
        if (!r.azimuthDefined || !r.toolfaceDefined)
            continue;
        EXPECT_GT(r.azimuth.sigma, 0.0) << where;
        EXPECT_GT(r.housingToolface.sigma, 0.0) << where;
        EXPECT_GT(r.housingHeading.sigma, 0.0) << where;
        // Only sin and ML, and what follows from them (the chosen azimuth, the heading), have a
        // second branch; tg = atan2(S, C / cos θ) moves continuously and keeps its (large) σ.
        const double quadrant = quadrantSignificance(r);
        bool ambiguous = false, flipped = false;
        t.sin.add(azimuthError(r.azimuthSin, row.azimuth, quadrant), r.azimuthSin.sigma);
        t.tg.add(angleDiff(r.azimuthTg.value, row.azimuth), r.azimuthTg.sigma);
        t.ml.add(azimuthError(r.azimuthMl, row.azimuth, quadrant), r.azimuthMl.sigma);
        const double chosenError =
            r.formula == AzimuthFormula::Tg
                ? angleDiff(r.azimuth.value, row.azimuth)
                : azimuthError(r.azimuth, row.azimuth, quadrant, &ambiguous, &flipped);
        t.chosen.add(chosenError, r.azimuth.sigma);
        t.quadrantAmbiguous += ambiguous;
        t.quadrantFlips += flipped;
        if (flipped)
            t.maxFlippedInclination = std::max(t.maxFlippedInclination, row.inclination);
        if (flipped)
            std::printf("%s: quadrant flipped (cos A %.2f sigma from 0)\n", where.c_str(),
                        quadrant);
        t.toolface.add(angleDiff(r.housingToolface.value, row.housingToolface),
                       r.housingToolface.sigma);
        const double headingTruth =
            flipped ? units::kPi - row.azimuth + row.housingToolface : row.housingHeading;
        t.heading.add(angleDiff(r.housingHeading.value, headingTruth), r.housingHeading.sigma);
        t.chosenSin += r.formula == AzimuthFormula::Sin;
        t.chosenTg += r.formula == AzimuthFormula::Tg;
    }
}

template <class MakeScenario>
Tally tallyAll(std::size_t count, MakeScenario make) {
    std::vector<Tally> parts(count);
    parallelFor(count, [&](std::size_t i) { survey(make(i), parts[i]); });
    Tally t;
    for (const Tally& p : parts)
        t.merge(p);
    return t;
}

/// Prints the tally as one table row (and records it for the XML report).
void report(const char* label, const Tally& t, double seconds) {
    std::printf(
        "%s: %d stations, found %d (extra %d, missing %d, rejected %d, wrong positions %d), "
        "earth-rate flags %d, max |inc error| %.4f deg, %.1f s\n"
        "  normalised rms (error / sigma): sin %.3f tg %.3f ml %.3f chosen %.3f toolface %.3f "
        "heading %.3f\n"
        "  max |error / sigma|:            sin %.2f tg %.2f ml %.2f chosen %.2f toolface %.2f "
        "heading %.2f\n"
        "  rms error deg:                  sin %.4f tg %.4f ml %.4f chosen %.4f toolface %.4f "
        "heading %.4f (chosen sin %d, tg %d)\n"
        "  chosen azimuth's quadrant in doubt at %d stations, flipped at %d\n",
        label, t.truthStations, t.found, t.extra, t.missing, t.rejected, t.wrongPositions,
        t.earthRateFlags, radToDeg(t.maxInclinationError), seconds, t.sin.rmsZ(), t.tg.rmsZ(),
        t.ml.rmsZ(), t.chosen.rmsZ(), t.toolface.rmsZ(), t.heading.rmsZ(), t.sin.maxAbsZ,
        t.tg.maxAbsZ, t.ml.maxAbsZ, t.chosen.maxAbsZ, t.toolface.maxAbsZ, t.heading.maxAbsZ,
        t.sin.rmsDeg(), t.tg.rmsDeg(), t.ml.rmsDeg(), t.chosen.rmsDeg(), t.toolface.rmsDeg(),
        t.heading.rmsDeg(), t.chosenSin, t.chosenTg, t.quadrantAmbiguous, t.quadrantFlips);
    ::testing::Test::RecordProperty("stations", t.truthStations);
    ::testing::Test::RecordProperty("found", t.found);
    ::testing::Test::RecordProperty("maxInclinationErrorDeg",
                                    std::to_string(radToDeg(t.maxInclinationError)));
    ::testing::Test::RecordProperty("rmsZSin", std::to_string(t.sin.rmsZ()));
    ::testing::Test::RecordProperty("rmsZTg", std::to_string(t.tg.rmsZ()));
    ::testing::Test::RecordProperty("rmsZMl", std::to_string(t.ml.rmsZ()));
    ::testing::Test::RecordProperty("rmsZChosen", std::to_string(t.chosen.rmsZ()));
    ::testing::Test::RecordProperty("rmsZToolface", std::to_string(t.toolface.rmsZ()));
    ::testing::Test::RecordProperty("rmsZHeading", std::to_string(t.heading.rmsZ()));
    ::testing::Test::RecordProperty("rmsAzimuthDeg", std::to_string(t.chosen.rmsDeg()));
}

double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void expectEveryStationSolved(const Tally& t) {
    EXPECT_EQ(t.found, t.truthStations);
    EXPECT_EQ(t.extra, 0);
    EXPECT_EQ(t.missing, 0);
    EXPECT_EQ(t.rejected, 0);
    EXPECT_EQ(t.wrongPositions, 0);
}

TEST(PointSurveyEndToEnd, RandomWellsFindEveryStationAndMatchTheBudget) {
    const auto start = std::chrono::steady_clock::now();
    const int n = wells();
    const Tally t = tallyAll(static_cast<std::size_t>(n), [](std::size_t w) {
        RandomWellSettings rw;
        rw.base.seed = 5000 + w;
        rw.base.sampleRate = sampleRate();
        rw.stations = 4 + static_cast<int>(w % 3);  // 4, 5, 6
        const auto sc = randomWell(rw);
        EXPECT_TRUE(sc.ok()) << sc.error();
        return sc.value();
    });
    if (::testing::Test::HasFatalFailure())
        return;
    char label[96];
    std::snprintf(label, sizeof label, "random wells: %d wells at %.0f Hz", n, sampleRate());
    report(label, t, secondsSince(start));
    ASSERT_GE(t.truthStations, 200);
    expectEveryStationSolved(t);
    EXPECT_EQ(t.quadrantFlips, 0);  // θ ≤ 70°: never a wrong quadrant
    EXPECT_LT(t.maxInclinationError, degToRad(0.05));
    for (const Normalised* q : {&t.sin, &t.tg, &t.ml, &t.chosen, &t.toolface, &t.heading}) {
        EXPECT_EQ(q->n, t.truthStations);
        EXPECT_GE(q->rmsZ(), 0.8);
        EXPECT_LE(q->rmsZ(), 1.25);
    }
}

/// A named scenario with the seed and rate given.
Scenario named(const char* name, std::uint64_t seed, double rate) {
    ScenarioSettings s = *scenarioSettings(name);
    s.seed = seed;
    s.sampleRate = rate;
    auto sc = makeScenario(name, s);
    EXPECT_TRUE(sc.ok()) << sc.error();
    return std::move(sc).value();
}

TEST(PointSurveyEndToEnd, WhipstockHeadingAndToolfaceWithinThreeSigma) {
    // The default scenario, as it stands: every station's housing-mark heading and toolface
    // within 3σ, σ stated.
    {
        const auto sim = scenarioByName("whipstock")->simulate();
        ASSERT_TRUE(sim.ok()) << sim.error();
        const auto run = processRun(sim->log, RunSettings{});
        ASSERT_TRUE(run.ok()) << run.error();
        const auto& reports = run->point.stations;
        ASSERT_EQ(reports.size(), sim->truth.stations.size());
        for (std::size_t i = 0; i < reports.size(); ++i) {
            const auto& rep = reports[i];
            const auto& row = sim->truth.stations[i];
            ASSERT_TRUE(rep.ok && rep.result) << rep.reason;
            const StationResult& r = *rep.result;
            ASSERT_TRUE(r.toolfaceDefined);
            ASSERT_GT(r.housingHeading.sigma, 0.0);
            ASSERT_GT(r.housingToolface.sigma, 0.0);
            const double eh = angleDiff(r.housingHeading.value, row.housingHeading);
            const double etf = angleDiff(r.housingToolface.value, row.housingToolface);
            std::printf(
                "whipstock station %zu: inc %.3f deg, heading error %.4f deg (sigma %.4f), "
                "toolface error %.4f deg (sigma %.4f)\n",
                i + 1, radToDeg(row.inclination), radToDeg(eh), radToDeg(r.housingHeading.sigma),
                radToDeg(etf), radToDeg(r.housingToolface.sigma));
            EXPECT_LT(std::abs(eh), 3.0 * r.housingHeading.sigma) << "station " << i + 1;
            EXPECT_LT(std::abs(etf), 3.0 * r.housingToolface.sigma) << "station " << i + 1;
        }
    }
    // Over 20 seeds: every station found, the normalised RMS plausible.
    const auto start = std::chrono::steady_clock::now();
    const Tally t =
        tallyAll(20, [](std::size_t i) { return named("whipstock", 1 + i, sampleRate()); });
    if (::testing::Test::HasFatalFailure())
        return;
    report("whipstock: 20 seeds", t, secondsSince(start));
    expectEveryStationSolved(t);
    EXPECT_GE(t.heading.rmsZ(), 0.7);
    EXPECT_LE(t.heading.rmsZ(), 1.3);
    EXPECT_GE(t.toolface.rmsZ(), 0.7);
    EXPECT_LE(t.toolface.rmsZ(), 1.3);
    EXPECT_LT(t.heading.maxAbsZ, 4.0);
    EXPECT_LT(t.toolface.maxAbsZ, 4.0);
}

TEST(PointSurveyEndToEnd, DeviatedStationsScenarioWithinItsSigma) {
    // 14 stations, θ 1.15° → 89°: every station found and solved; the chosen azimuth (auto
    // takes sin at high inclination, where tg's σ grows as sec θ), toolface and heading within
    // 3σ for the default seed, and normalised RMS within range over 20 seeds.
    const auto start = std::chrono::steady_clock::now();
    std::vector<Tally> parts(20);
    parallelFor(parts.size(),
                [&](std::size_t i) { survey(named("stations", 1 + i, sampleRate()), parts[i]); });
    if (::testing::Test::HasFatalFailure())
        return;
    // The default seed on its own: within 3σ.
    EXPECT_LT(parts[0].chosen.maxAbsZ, 3.0);
    EXPECT_LT(parts[0].toolface.maxAbsZ, 3.0);
    EXPECT_LT(parts[0].heading.maxAbsZ, 3.0);
    Tally t;
    for (const Tally& p : parts)
        t.merge(p);
    report("stations: 20 seeds", t, secondsSince(start));
    expectEveryStationSolved(t);
    // A wrong quadrant only where the hole is nearly horizontal (the 89° station: cos A about
    // 1.4σ from 0 there, so about one station in ten).
    EXPECT_LE(t.quadrantFlips, 6);
    if (t.quadrantFlips > 0) {
        EXPECT_GT(t.maxFlippedInclination, degToRad(85.0));
    }
    for (const Normalised* q : {&t.sin, &t.tg, &t.ml, &t.chosen, &t.toolface, &t.heading}) {
        EXPECT_GE(q->rmsZ(), 0.7);
        EXPECT_LE(q->rmsZ(), 1.3);
    }
}

}  // namespace
}  // namespace apsida::test
