// apsida_coverage: does the accuracy the program states hold? Simulated runs of a real one-axis
// tool (conventions §8; a new tool drawn per run by the simulator's own code, core/simulation),
// processed as a user processes them (core::processLog with the tool model), scored against the
// simulator's truth:
//
//   point       random point-survey wells (6 stations, 3°…70°, 100 m apart, latitude 40…70°):
//               every station's azimuth error against its stated σ (their positions are not
//               scored: minimum curvature over 100 m of random turns is not the true path)
//   stations    the bundled sample's kind of well (14 stations 50…2600 m, 1° → 89°) turned to a
//               random azimuth at a random latitude: every station's azimuth, and the deepest
//               station's position (relative to the first) against its stated covariance
//   continuous  the paper's kind of run on the Bystrinskoye profile turned to a random azimuth at
//               a random latitude: station at 10 m, continuous to 680 m at 1 m/s, closing station;
//               the bottom's position against its stated covariance
//   inout       the same run surveyed in and out (continuous back up to 10 m, a station there):
//               one tool per pair, both passes by it; every in-run / out-run difference of
//               azimuth and inclination (core::compareInRunOutRun) against its expected σ
//               (core::expectComparison): the share inside ±2σ (95.4 % for a normal difference)
//               and the ratio of the rms difference to the rms σ
//
// The coverage: the share of truths inside the stated 95 % horizontal ellipse (d² ≤ χ²₂(0.95)),
// inside ± 1.96σ of TVD and of azimuth, and the rms of the normalised distances (Mahalanobis/√2 in
// plan, error/σ in TVD and azimuth). Variants: each source's σ spread 0.7…1.3× per run
// (--spread), Student-t(5) draws (--heavy) — every source of the data sheet, the per-run values,
// the indexing per position and the white noises per sample (SensorErrors::draw) — a source the
// budget does not model (--unmodelled, a
// temperature-dependent gyro scale factor in ppm/°C), only some sources (--only).
//
// It prints one summary line per kind and, with --csv, one row per scored quantity. Exit code 0;
// with --check, 1 when a coverage or rms is outside the bands (90–98 %, 0.85–1.2), so
// that `ctest -L accuracy` can run it. Runs go on all cores (APSIDA_MC_THREADS), each seeded by
// its index: the figures do not depend on the threads.

#include <Eigen/Dense>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <mutex>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "core/base/Units.h"
#include "core/processing/Processing.h"
#include "core/sensor/ToolModel.h"
#include "core/simulation/SimulationScenarios.h"

namespace {

using namespace apsida::core;
using units::degToRad;
using units::radToDeg;

struct Options {
    std::string kind = "point";
    int runs = 40;
    std::uint64_t seed = 1;
    bool idealised = false;
    double spreadMin = 1.0, spreadMax = 1.0;
    bool heavy = false;
    double unmodelledPpmPerDegC = 0.0;
    std::vector<std::string> only;  ///< empty: every source
    double rate = 50.0;
    double dwell = 50.0;
    std::string csv;
    bool check = false;
    /// The bands --check holds: inside 95 % within [insideLo, insideHi], rms within [rmsLo, rmsHi]
    /// (the by default; --bands widens them for the short runs of CI, whose few samples
    /// scatter more).
    double insideLo = 0.90, insideHi = 0.98, rmsLo = 0.85, rmsHi = 1.2;
    RateEstimator estimator = RateEstimator::LeastSquares;
    bool verbose = false;
};

/// One scored quantity: an error and what was stated of it.
struct Score {
    int run = 0;
    std::string what;         ///< "azimuth", "plan", "tvd"
    double md = 0.0;          ///< [m]
    double error = 0.0;       ///< azimuth [deg], TVD [m]; plan: the distance [m]
    double sigma = 0.0;       ///< its σ; plan: unused
    double normalised = 0.0;  ///< error/σ; plan: Mahalanobis/√2
    bool inside = false;      ///< within the 95 % region
};

unsigned threads() {
    const char* env = std::getenv("APSIDA_MC_THREADS");
    const int forced = env ? std::atoi(env) : 0;
    return forced > 0 ? static_cast<unsigned>(forced)
                      : std::max(1u, std::thread::hardware_concurrency());
}

ToolModel toolFor(const Options& o) {
    ToolModel t = o.idealised ? idealisedToolModel() : defaultToolModel();
    if (o.only.empty())
        return t;
    const auto keep = [&](const char* name) {
        return std::find(o.only.begin(), o.only.end(), name) != o.only.end();
    };
    ToolModel z = idealisedToolModel();
    // --only names what stays of the real tool's sources beside the idealised ones.
    if (keep("instability"))
        z.gyro.instabilitySigma = t.gyro.instabilitySigma;
    if (keep("temperature"))
        z.gyro.temperatureCoefficient = t.gyro.temperatureCoefficient;
    if (keep("gsens"))
        z.gyro.gSensitivitySigma = t.gyro.gSensitivitySigma;
    if (keep("misalign-y"))
        z.gyro.misalignmentYSigma = t.gyro.misalignmentYSigma;
    if (keep("misalign-z"))
        z.gyro.misalignmentZSigma = t.gyro.misalignmentZSigma;
    if (keep("indexing"))
        z.frame.indexingSigma = t.frame.indexingSigma;
    if (keep("depth")) {
        z.depth = t.depth;
    }
    if (keep("none")) {
        // the idealised tool's sources only
    }
    return z;
}

SensorErrorMagnitudes magnitudesFor(const Options& o, const GyroCalibration& calibration) {
    SensorErrorMagnitudes m = SensorErrorMagnitudes::fromToolModel(toolFor(o), calibration);
    m.spreadMin = o.spreadMin;
    m.spreadMax = o.spreadMax;
    m.heavyTails = o.heavy;
    m.gyroScaleTemperatureSigma = o.unmodelledPpmPerDegC * units::kPpm;
    return m;
}

/// The true position (N, E, TVD) where the probe was when the log read `loggedDepth`.
Eigen::Vector3d truthAt(const Scenario& sc, const SensorErrors& e, double loggedDepth) {
    const double md = (loggedDepth - e.depthOffset) / (1.0 + e.depthScale);
    return sc.profile.position(md);
}

/// The instrument-free path at the trajectory's points (N, E, TVD): continuous runs, whose points
/// lie 10 m apart, the profile itself; point stations minimum curvature through the true attitudes
/// at the true depths of the stations, so that what is scored is the instrument's error and not
/// minimum curvature's between stations 200 m apart (that is scored apart, as `method`).
std::vector<Eigen::Vector3d> truePath(const Scenario& sc, const SensorErrors& e,
                                      const ProcessedRun& r, bool stations) {
    std::vector<Eigen::Vector3d> out;
    if (!stations) {
        for (const TrajectoryPoint& p : r.trajectory)
            out.push_back(truthAt(sc, e, p.station.measuredDepth));
        return out;
    }
    std::vector<SurveyStation> truth;
    for (const TrajectoryPoint& p : r.trajectory) {
        const double md = (p.station.measuredDepth - e.depthOffset) / (1.0 + e.depthScale);
        const ProfileAttitude a = sc.profile.attitude(md);
        truth.push_back({md, a.inclination, a.azimuth});
    }
    const auto path = minimumCurvature(truth);
    if (!path)
        return out;
    for (const TrajectoryPoint& p : *path)
        out.emplace_back(p.north, p.east, p.verticalDepth);
    return out;
}

/// Scores the deepest point of the run's trajectory (relative to its first point).
void scorePosition(int run, const Scenario& sc, const Simulation& sim, const ProcessedRun& r,
                   bool stations, std::vector<Score>& out) {
    if (r.trajectory.size() < 2 || r.positionCovariance.size() != r.trajectory.size())
        return;
    const std::vector<Eigen::Vector3d> truth = truePath(sc, sim.truth.errors, r, stations);
    if (truth.size() != r.trajectory.size())
        return;
    const TrajectoryPoint& first = r.trajectory.front();
    const TrajectoryPoint& last = r.trajectory.back();
    const Eigen::Vector3d computed(last.north - first.north, last.east - first.east,
                                   last.verticalDepth - first.verticalDepth);
    const Eigen::Vector3d e = computed - (truth.back() - truth.front());
    if (std::getenv("APSIDA_COVERAGE_DEBUG"))
        for (std::size_t k = 0; k < r.trajectory.size(); ++k) {
            const TrajectoryPoint& p = r.trajectory[k];
            const Eigen::Vector3d t = truth[k] - truth.front();
            std::printf(
                "  md %8.2f inc %7.3f az %7.3f  comp N %9.3f E %9.3f V %9.3f  true N %9.3f "
                "E %9.3f V %9.3f\n",
                p.station.measuredDepth, radToDeg(p.station.inclination),
                radToDeg(p.station.azimuth), p.north - first.north, p.east - first.east,
                p.verticalDepth - first.verticalDepth, t.x(), t.y(), t.z());
        }
    const Eigen::Matrix3d& c = r.positionCovariance.back();
    const Eigen::Matrix2d plan = c.topLeftCorner<2, 2>();
    const double d2 = e.head<2>().dot(plan.ldlt().solve(e.head<2>()));
    out.push_back({run, "plan", last.station.measuredDepth, e.head<2>().norm(), 0.0,
                   std::sqrt(d2 / 2.0), d2 <= 5.991464547107979});
    const double sv = std::sqrt(c(2, 2));
    out.push_back({run, "tvd", last.station.measuredDepth, e.z(), sv, e.z() / sv,
                   std::abs(e.z()) <= 1.959963984540054 * sv});
    if (stations) {
        // Minimum curvature's own error over the courses (the profile against the arcs through
        // the true attitudes): no instrument states it; shown for what it is.
        const Eigen::Vector3d a = truthAt(sc, sim.truth.errors, first.station.measuredDepth);
        const Eigen::Vector3d b = truthAt(sc, sim.truth.errors, last.station.measuredDepth);
        const Eigen::Vector3d m = (truth.back() - truth.front()) - (b - a);
        out.push_back(
            {run, "method-plan", last.station.measuredDepth, m.head<2>().norm(), 0.0, 0.0, true});
        out.push_back({run, "method-tvd", last.station.measuredDepth, m.z(), 0.0, 0.0, true});
    }
}

std::optional<Scenario> pointScenario(const Options& o, std::uint64_t seed) {
    RandomWellSettings w;
    w.base.sampleRate = o.rate;
    w.base.seed = seed;
    w.base.dwell = o.dwell;
    w.base.magnitudes = magnitudesFor(o, w.base.magnitudes.calibration);
    w.stations = 6;
    auto sc = randomWell(w);
    if (!sc)
        return std::nullopt;
    return std::move(sc).value();
}

/// A named scenario turned to a random azimuth at a random latitude (45…70°), its seed, rate and
/// dwell the options', its tool drawn from the options' magnitudes; `salt` keeps the two kinds'
/// draws apart.
ScenarioSettings turnedSettings(const ScenarioSettings& base, const Options& o, std::uint64_t seed,
                                std::uint64_t salt) {
    ScenarioSettings settings = base;
    std::mt19937_64 rng(seed * 7919 + salt);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    settings.seed = seed;
    settings.sampleRate = o.rate;
    settings.dwell = o.dwell;
    settings.latitude = degToRad(45.0 + 25.0 * u(rng));
    settings.azimuthOffset = degToRad(360.0 * u(rng));
    settings.magnitudes = magnitudesFor(o, base.magnitudes.calibration);
    return settings;
}

std::optional<Scenario> scenarioOf(const std::string& name, const ScenarioSettings& settings) {
    auto sc = makeScenario(name, settings);
    if (!sc)
        return std::nullopt;
    return std::move(sc).value();
}

std::optional<Scenario> stationsScenario(const Options& o, std::uint64_t seed) {
    const auto s = scenarioSettings("stations");
    if (!s)
        return std::nullopt;
    return scenarioOf("stations", turnedSettings(*s, o, seed, 29));
}

std::optional<Scenario> continuousScenario(const Options& o, std::uint64_t seed) {
    const auto s = scenarioSettings("bystrinskoye");
    if (!s)
        return std::nullopt;
    ScenarioSettings settings = turnedSettings(*s, o, seed, 17);
    // The paper's accelerometers (bystrinskoye): keep its noise and bias.
    settings.magnitudes.accelBiasSigma = s->magnitudes.accelBiasSigma;
    settings.magnitudes.accelNoise = s->magnitudes.accelNoise * std::sqrt(o.rate / 100.0);
    return scenarioOf("bystrinskoye", settings);
}

/// The continuous scenario and the way back: continuous up to 10 m, a station there.
std::optional<Scenario> inOutScenario(const Options& o, std::uint64_t seed) {
    std::optional<Scenario> sc = continuousScenario(o, seed);
    if (!sc)
        return std::nullopt;
    ContinuousSpan back;
    back.toDepth = 10.0;
    back.speed = sc->settings.runSpeed;
    sc->setup.programme.emplace_back(back);
    PointStation top;
    top.measuredDepth = 10.0;
    top.dwell = sc->settings.dwell;
    sc->setup.programme.emplace_back(top);
    return sc;
}

/// Every compared depth's two differences (out − in) against their expected σ.
void scoreComparison(int run, const ProcessedRun& r, std::vector<Score>& out) {
    for (const ComparisonRow& c : r.comparison) {
        if (!c.expectedStated)
            continue;
        const double da = radToDeg(c.azimuthDifference), sa = radToDeg(c.azimuthDifferenceSigma);
        const double di = radToDeg(c.inclinationDifference),
                     si = radToDeg(c.inclinationDifferenceSigma);
        out.push_back({run, "daz", c.measuredDepth, da, sa, da / sa, std::abs(da) <= 2.0 * sa});
        out.push_back({run, "dinc", c.measuredDepth, di, si, di / si, std::abs(di) <= 2.0 * si});
    }
}

std::vector<Score> runOne(const Options& o, int run) {
    std::vector<Score> out;
    const std::uint64_t seed = o.seed + static_cast<std::uint64_t>(run);
    const std::optional<Scenario> sc = o.kind == "point"      ? pointScenario(o, seed)
                                       : o.kind == "stations" ? stationsScenario(o, seed)
                                       : o.kind == "inout"    ? inOutScenario(o, seed)
                                                              : continuousScenario(o, seed);
    if (!sc)
        return out;
    const Result<Simulation> sim = sc->simulate();
    if (!sim)
        return out;
    ProcessingSettings settings;
    settings.tool = toolFor(o);
    settings.run.point.station.estimator = o.estimator;
    const Result<ProcessedRun> r = processLog(sim->log, settings);
    if (!r)
        return out;
    if (o.kind == "inout") {
        scoreComparison(run, *r, out);
        return out;
    }
    if (o.kind != "continuous") {
        const auto& truth = sim->truth.stations;
        for (const StationReport& st : r->run.point.stations) {
            if (!st.ok || !st.result || !st.result->azimuthDefined)
                continue;
            // The truth row of this station: the nearest logged depth.
            const StationTruthRow* t = nullptr;
            for (const StationTruthRow& row : truth)
                if (std::abs(row.measuredDepth - st.segment.depth) < 0.5)
                    t = &row;
            if (!t)
                continue;
            const double e =
                radToDeg(std::remainder(st.result->azimuth.value - t->azimuth, 2.0 * units::kPi));
            const double s = radToDeg(st.result->azimuth.sigma);
            out.push_back({run, "azimuth", t->measuredDepth, e, s, e / s,
                           std::abs(e) <= 1.959963984540054 * s});
        }
    }
    if (o.kind != "point")
        scorePosition(run, *sc, *sim, *r, o.kind == "stations", out);
    return out;
}

struct Summary {
    int n = 0;
    double inside = 0.0, rms = 0.0, beyond3 = 0.0, rmsError = 0.0, rmsSigma = 0.0;
};

Summary summarise(const std::vector<Score>& scores, const std::string& what) {
    Summary s;
    double z2 = 0.0, e2 = 0.0, s2 = 0.0;
    int in = 0, b3 = 0;
    for (const Score& x : scores) {
        if (x.what != what)
            continue;
        ++s.n;
        z2 += x.normalised * x.normalised;
        e2 += x.error * x.error;
        s2 += x.sigma * x.sigma;
        in += x.inside ? 1 : 0;
        b3 += std::abs(x.normalised) > 3.0 ? 1 : 0;
    }
    if (s.n == 0)
        return s;
    s.inside = static_cast<double>(in) / s.n;
    s.rms = std::sqrt(z2 / s.n);
    s.beyond3 = static_cast<double>(b3) / s.n;
    s.rmsError = std::sqrt(e2 / s.n);
    s.rmsSigma = std::sqrt(s2 / s.n);
    return s;
}

std::vector<std::string> split(const std::string& text) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t comma = text.find(',', start);
        const std::size_t end = comma == std::string::npos ? text.size() : comma;
        if (end > start)
            out.push_back(text.substr(start, end - start));
        if (comma == std::string::npos)
            break;
        start = comma + 1;
    }
    return out;
}

int usage() {
    std::fprintf(stderr,
                 "usage: apsida_coverage point|stations|continuous|inout [--runs N] [--seed S] "
                 "[--idealised] "
                 "[--spread LO,HI] [--heavy] [--unmodelled PPM_PER_DEGC] [--only SRC,...] "
                 "[--rate HZ] [--dwell S] [--estimator lsq|corrected|paper] [--csv FILE] [--check] "
                 "[--bands INSIDE_LO,INSIDE_HI,RMS_LO,RMS_HI] [--verbose]\n");
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2)
        return usage();
    Options o;
    o.kind = argv[1];
    if (o.kind != "point" && o.kind != "stations" && o.kind != "continuous" && o.kind != "inout")
        return usage();
    for (int i = 2; i < argc; ++i) {
        const std::string a = argv[i];
        const auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
        if (a == "--runs")
            o.runs = std::atoi(next().c_str());
        else if (a == "--seed")
            o.seed = std::strtoull(next().c_str(), nullptr, 10);
        else if (a == "--idealised")
            o.idealised = true;
        else if (a == "--spread") {
            const auto v = split(next());
            if (v.size() != 2)
                return usage();
            o.spreadMin = std::atof(v[0].c_str());
            o.spreadMax = std::atof(v[1].c_str());
        } else if (a == "--heavy")
            o.heavy = true;
        else if (a == "--unmodelled")
            o.unmodelledPpmPerDegC = std::atof(next().c_str());
        else if (a == "--only")
            o.only = split(next());
        else if (a == "--rate")
            o.rate = std::atof(next().c_str());
        else if (a == "--dwell")
            o.dwell = std::atof(next().c_str());
        else if (a == "--csv")
            o.csv = next();
        else if (a == "--check")
            o.check = true;
        else if (a == "--bands") {
            const auto v = split(next());
            if (v.size() != 4)
                return usage();
            o.insideLo = std::atof(v[0].c_str());
            o.insideHi = std::atof(v[1].c_str());
            o.rmsLo = std::atof(v[2].c_str());
            o.rmsHi = std::atof(v[3].c_str());
        } else if (a == "--estimator") {
            const auto e = rateEstimatorFromString(next());
            if (!e)
                return usage();
            o.estimator = *e;
        } else if (a == "--verbose")
            o.verbose = true;
        else
            return usage();
    }
    if (o.runs < 1 || !(o.rate > 0.0))
        return usage();

    std::vector<std::vector<Score>> perRun(static_cast<std::size_t>(o.runs));
    std::atomic<int> next{0};
    const auto worker = [&] {
        for (int i = next++; i < o.runs; i = next++)
            perRun[static_cast<std::size_t>(i)] = runOne(o, i);
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < std::min<unsigned>(threads(), static_cast<unsigned>(o.runs)); ++t)
        pool.emplace_back(worker);
    worker();
    for (std::thread& t : pool)
        t.join();
    std::vector<Score> all;
    for (const auto& v : perRun)
        all.insert(all.end(), v.begin(), v.end());

    if (!o.csv.empty()) {
        std::ofstream f(o.csv);
        f << "run,what,md_m,error,sigma,normalised,inside95\n";
        for (const Score& s : all)
            f << s.run << ',' << s.what << ',' << s.md << ',' << s.error << ',' << s.sigma << ','
              << s.normalised << ',' << (s.inside ? 1 : 0) << '\n';
    }
    if (o.verbose)
        for (const Score& s : all)
            std::printf("run %3d %-8s md %7.1f error %9.4f sigma %8.4f z %6.2f %s\n", s.run,
                        s.what.c_str(), s.md, s.error, s.sigma, s.normalised,
                        s.inside ? "in" : "OUT");

    bool ok = true;
    std::printf("%s: %d runs, seed %llu%s%s%s\n", o.kind.c_str(), o.runs,
                static_cast<unsigned long long>(o.seed), o.idealised ? ", idealised tool" : "",
                o.heavy ? ", t(5) draws" : "",
                o.spreadMax > o.spreadMin ? ", magnitudes spread" : "");
    for (const char* what : {"method-plan", "method-tvd"}) {
        const Summary s = summarise(all, what);
        if (s.n > 0)
            std::printf(
                "  %-11s n %4d  rms error %.4f m (minimum curvature between stations, not "
                "stated by any tool model)\n",
                what, s.n, s.rmsError);
    }
    for (const char* what : {"azimuth", "plan", "tvd"}) {
        const Summary s = summarise(all, what);
        if (s.n == 0)
            continue;
        std::printf(
            "  %-8s n %4d  inside 95 %% %5.1f %%  rms normalised %5.3f  beyond 3σ %4.1f %%"
            "  rms error %.4f %s\n",
            what, s.n, 100.0 * s.inside, s.rms, 100.0 * s.beyond3, s.rmsError,
            std::strcmp(what, "azimuth") == 0 ? "deg" : "m");
        if (s.inside < o.insideLo || s.inside > o.insideHi || s.rms < o.rmsLo || s.rms > o.rmsHi) {
            ok = false;
            if (o.check)
                std::printf("  %s outside the bands %.0f–%.0f %% inside, rms %.2f–%.2f\n", what,
                            100.0 * o.insideLo, 100.0 * o.insideHi, o.rmsLo, o.rmsHi);
        }
    }
    // The in-run / out-run differences: inside ±2σ (95.4 % expected), and rms difference / rms σ.
    for (const char* what : {"daz", "dinc"}) {
        const Summary s = summarise(all, what);
        if (s.n == 0)
            continue;
        const double ratio = s.rmsSigma > 0.0 ? s.rmsError / s.rmsSigma : 0.0;
        std::printf(
            "  %-8s n %4d  inside 2σ %5.1f %%  rms normalised %5.3f  rms difference %.4f deg / "
            "rms σ %.4f deg = %5.3f  beyond 3σ %4.1f %%\n",
            what, s.n, 100.0 * s.inside, s.rms, s.rmsError, s.rmsSigma, ratio, 100.0 * s.beyond3);
        if (s.inside < o.insideLo || s.inside > o.insideHi || ratio < o.rmsLo || ratio > o.rmsHi) {
            ok = false;
            if (o.check)
                std::printf("  %s outside the bands %.0f–%.0f %% inside, ratio %.2f–%.2f\n", what,
                            100.0 * o.insideLo, 100.0 * o.insideHi, o.rmsLo, o.rmsHi);
        }
    }
    return o.check && !ok ? 1 : 0;
}
