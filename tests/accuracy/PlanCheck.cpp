// apsida_plan_check: does the survey programme the planner recommends keep its promise? For a
// planned well and a tolerance: the recommended programme (core::planSurvey) and the programmes
// one notch cheaper (the next cheaper station programme, positions × dwell; one station fewer),
// each run N times in the simulator with a new tool drawn per run from the tool model
// (core/simulation, its own code path), processed as a user processes them (core::processLog with
// the tool model), and scored against the simulator's truth: the TRUE horizontal error at TD
// relative to the first station (the probe's true positions at the depths the log read). A
// programme keeps its promise when at least 93 of 100 runs fall within the tolerance.
//
//   apsida_plan_check PLAN.csv --latitude DEG --tolerance-h M [--mode point|continuous]
//                     [--runs N] [--seed S] [--rate HZ] [--check] [--min-share P] [--ladder]
//   apsida_plan_check --paper [--rate HZ]      the paper's well and programme: the prediction
//
// It prints one row per programme: its stations, dwell, rig time, the predicted 95 % horizontal
// figure (ellipse + minimum curvature's error), the predicted chance within the tolerance
// (chanceWithinHorizontal), the count within it, and the rms true error; --ladder adds every dwell
// the planner tries at its spacing and every spacing at its dwell. With --check, exit 1 when the
// recommended programme's share is below --min-share (0.93), when a cheaper notch the planner
// predicts well below the share reaches it in simulation, or when any programme's simulated share
// is off its predicted chance by more than 3 binomial σ + 5 points. Runs go
// on APSIDA_MC_THREADS threads (default all cores), each seeded by its index.

#include <Eigen/Core>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "core/base/Units.h"
#include "core/planning/ProgrammeSimulation.h"
#include "core/planning/SurveyPlanner.h"
#include "core/processing/Processing.h"
#include "core/processing/RunUncertainty.h"

namespace {

using namespace apsida::core;
using units::degToRad;

struct Options {
    std::string plan;
    double latitude = 60.0;
    double tolerance = 0.0;
    SurveyMode mode = SurveyMode::Point;
    int runs = 100;
    std::uint64_t seed = 1;
    double rate = 0.0;  ///< 0: the tool's
    bool check = false;
    double minShare = 0.93;
    bool paper = false;
    bool ladder = false;  ///< every dwell at the recommended spacing, every spacing at its dwell
};

unsigned threads() {
    const char* env = std::getenv("APSIDA_MC_THREADS");
    const int forced = env ? std::atoi(env) : 0;
    return forced > 0 ? static_cast<unsigned>(forced)
                      : std::max(1u, std::thread::hardware_concurrency());
}

std::optional<std::vector<SurveyStation>> readPlan(const std::string& path) {
    std::ifstream in(path);
    if (!in)
        return std::nullopt;
    std::vector<SurveyStation> out;
    std::string line;
    bool header = false;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#')
            continue;
        if (!header) {
            header = true;
            continue;
        }
        std::replace(line.begin(), line.end(), ',', ' ');
        std::istringstream row(line);
        double md = 0, inc = 0, az = 0;
        if (!(row >> md >> inc >> az))
            return std::nullopt;
        out.push_back({md, degToRad(inc), degToRad(az)});
    }
    return out;
}

struct Programme {
    std::string name;
    std::vector<double> depths;
    StationProgramme station;
    double speed = 0.0;  ///< continuous: > 0
    double predicted = 0.0;
    double predictedShare = 0.0;  ///< P(horizontal error ≤ tolerance) under the prediction
    double rigTime = 0.0;         ///< [s]
};

struct Outcome {
    int within = 0, scored = 0;
    double sumSquares = 0.0;
};

/// The true horizontal error at TD relative to the first station of one simulated run.
std::optional<double> runOnce(const std::vector<SurveyStation>& plan, const Programme& p,
                              const ToolModel& tool, double latitude, std::uint64_t seed) {
    Result<Scenario> sc =
        p.speed > 0.0
            ? continuousProgrammeScenario(plan, p.depths, p.station, p.speed, tool, latitude, seed)
            : pointProgrammeScenario(plan, p.depths, p.station, tool, latitude, seed);
    if (!sc)
        return std::nullopt;
    Result<Simulation> sim = sc->simulate();
    if (!sim)
        return std::nullopt;
    ProcessingSettings settings;
    settings.tool = tool;
    settings.run.latitude = latitude;
    Result<ProcessedRun> r = processLog(sim->log, settings);
    if (!r || r->trajectory.size() < 2)
        return std::nullopt;
    const SensorErrors& e = sim->truth.errors;
    const auto truthAt = [&](double logged) {
        return sc->profile.position((logged - e.depthOffset) / (1.0 + e.depthScale));
    };
    const TrajectoryPoint& f = r->trajectory.front();
    const TrajectoryPoint& l = r->trajectory.back();
    const Eigen::Vector3d computed(l.north - f.north, l.east - f.east,
                                   l.verticalDepth - f.verticalDepth);
    const Eigen::Vector3d truth =
        truthAt(l.station.measuredDepth) - truthAt(f.station.measuredDepth);
    return (computed - truth).head<2>().norm();
}

Outcome simulate(const std::vector<SurveyStation>& plan, const Programme& p, const ToolModel& tool,
                 const Options& o) {
    std::vector<std::optional<double>> errors(static_cast<std::size_t>(o.runs));
    std::atomic<int> next{0};
    const auto work = [&]() {
        for (int i = next++; i < o.runs; i = next++)
            errors[static_cast<std::size_t>(i)] = runOnce(plan, p, tool, degToRad(o.latitude),
                                                          o.seed + static_cast<std::uint64_t>(i));
    };
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < threads(); ++t)
        pool.emplace_back(work);
    for (std::thread& t : pool)
        t.join();
    Outcome out;
    for (const auto& e : errors) {
        if (!e)
            continue;
        ++out.scored;
        out.within += *e <= o.tolerance ? 1 : 0;
        out.sumSquares += *e * *e;
    }
    return out;
}

Programme programmeOf(const std::string& name, const ProgrammeEvaluation& e, double tolerance) {
    Programme p;
    p.name = name;
    for (const PlannedStop& s : e.stops)
        p.depths.push_back(s.measuredDepth);
    p.station = e.stops.front().programme;
    p.speed = e.spans.empty() ? 0.0 : e.spans.front().speed;
    p.predicted = e.horizontal95;
    p.predictedShare = chanceWithinHorizontal(e, tolerance);
    p.rigTime = e.rigTime;
    return p;
}

int paperCase(const Options& o) {
    // The paper's well (resources/plans/bystrinskoye-690.csv) and programme: an initial station
    // at 10 m, continuous at 1 m/s to 690 m (the paper's depth), a closing station there; five
    // positions of 40 s.
    const std::vector<SurveyStation> plan = {
        {0, degToRad(5), degToRad(135)},    {60, degToRad(6), degToRad(137)},
        {150, degToRad(9), degToRad(142)},  {250, degToRad(14), degToRad(148)},
        {350, degToRad(19), degToRad(153)}, {450, degToRad(23), degToRad(156)},
        {550, degToRad(26), degToRad(158)}, {690, degToRad(27), degToRad(159)}};
    const std::vector<double> depths{10.0, 690.0};
    const StationProgramme programme{5, 40.0};
    ToolModel tool = defaultToolModel();
    if (o.rate > 0.0)
        tool.limits.sampleRate = o.rate;
    PlanSettings s;
    s.latitude = degToRad(61.1);
    Result<ProgrammeEvaluation> e =
        evaluateContinuousProgramme(plan, depths, programme, 1.0, tool, s);
    if (!e) {
        std::fprintf(stderr, "apsida_plan_check: %s\n", e.error().c_str());
        return 1;
    }
    // The same simulated run the prediction is (its seed), its budget split: the stations' own
    // azimuth errors (the alignment) and every other source.
    Result<Scenario> sc = continuousProgrammeScenario(plan, depths, programme, 1.0, tool,
                                                      s.latitude, s.predictionSeed);
    Result<Simulation> sim = sc ? sc->simulate() : Result<Simulation>(Error{sc.error()});
    if (!sim) {
        std::fprintf(stderr, "apsida_plan_check: %s\n", sim.error().c_str());
        return 1;
    }
    ProcessingSettings ps;
    ps.tool = tool;
    ps.run.latitude = s.latitude;
    Result<ProcessedRun> run = processLog(sim->log, ps);
    Result<OneAxisAlignmentSplit> split =
        run ? oneAxisAlignmentSplit(*run, tool) : Result<OneAxisAlignmentSplit>(Error{run.error()});
    if (!split || split->alignment.empty()) {
        std::fprintf(stderr, "apsida_plan_check: the paper's run: %s\n",
                     split ? "no survey" : split.error().c_str());
        return 1;
    }
    const SurveyStation& last = run->trajectory.back().station;
    const PointAccuracy total = e->accuracy.back().accuracy;
    const PointAccuracy without = pointAccuracy(split->rest.back(), last.inclination, last.azimuth);
    const PointAccuracy alignment =
        pointAccuracy(split->alignment.back(), last.inclination, last.azimuth);
    const double sumCheck =
        (split->rest.back() + split->alignment.back() - run->positionCovariance.back()).norm();

    const PlannedStop& initial = e->stops.front();
    Result<WellProfile> profile = planWellProfile(plan);
    if (!profile)
        return 1;
    const double reach = (profile->position(690.0) - profile->position(10.0)).head<2>().norm();
    std::printf(
        "paper's well, paper's programme (station at 10 m, 1 m/s to 690 m, closing station; "
        "5 x 40 s), %g Hz:\n",
        tool.limits.sampleRate);
    std::printf(
        "  predicted 95 %% horizontal at %.1f m: %.3f m x %.3f m (semi-axes), TVD +-%.3f m\n",
        e->accuracy.back().measuredDepth, total.horizontal.semiMajor, total.horizontal.semiMinor,
        total.vertical95);
    std::printf(
        "  without the stations' alignment (their own azimuth errors): %.3f m x %.3f m, TVD "
        "+-%.3f m; the paper: <= 1.1 m\n",
        without.horizontal.semiMajor, without.horizontal.semiMinor, without.vertical95);
    std::printf(
        "  the alignment alone (initial and closing stations' own azimuth errors, as the closure "
        "weights them): %.3f m x %.3f m\n",
        alignment.horizontal.semiMajor, alignment.horizontal.semiMinor);
    std::printf(
        "  sqrt(without^2 + alignment^2) of the semi-major axes: %.3f m against the total %.3f m "
        "(the covariances add exactly: |rest + alignment - stated| = %.2e m^2)\n",
        std::hypot(without.horizontal.semiMajor, alignment.horizontal.semiMajor),
        total.horizontal.semiMajor, sumCheck);
    std::printf(
        "  open-ended, for comparison: sigma A of the initial station %.3f deg turning the whole "
        "horizontal reach of %.1f m with nothing to close it: %.3f m at 95 %%\n",
        units::radToDeg(initial.sigmaAzimuth), reach,
        kEllipseScale95 * initial.sigmaAzimuth * reach);
    return sumCheck <= 1e-9 * std::max(1.0, run->positionCovariance.back().norm()) ? 0 : 1;
}

int usage() {
    std::fprintf(stderr,
                 "usage: apsida_plan_check PLAN.csv --latitude DEG --tolerance-h M "
                 "[--mode point|continuous] [--runs N] [--seed S] [--rate HZ] [--check] "
                 "[--min-share P] [--ladder]\n       apsida_plan_check --paper [--rate HZ]\n");
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
        if (a == "--latitude")
            o.latitude = std::atof(next().c_str());
        else if (a == "--tolerance-h")
            o.tolerance = std::atof(next().c_str());
        else if (a == "--mode")
            o.mode = next() == "continuous" ? SurveyMode::Continuous : SurveyMode::Point;
        else if (a == "--runs")
            o.runs = std::atoi(next().c_str());
        else if (a == "--seed")
            o.seed = std::strtoull(next().c_str(), nullptr, 10);
        else if (a == "--rate")
            o.rate = std::atof(next().c_str());
        else if (a == "--check")
            o.check = true;
        else if (a == "--min-share")
            o.minShare = std::atof(next().c_str());
        else if (a == "--paper")
            o.paper = true;
        else if (a == "--ladder")
            o.ladder = true;
        else if (!a.empty() && a[0] != '-' && o.plan.empty())
            o.plan = a;
        else
            return usage();
    }
    if (o.paper)
        return paperCase(o);
    if (o.plan.empty() || !(o.tolerance > 0.0) || o.runs < 1)
        return usage();
    const auto plan = readPlan(o.plan);
    if (!plan || plan->size() < 2) {
        std::fprintf(stderr, "apsida_plan_check: %s: not a plan\n", o.plan.c_str());
        return 2;
    }
    ToolModel tool = defaultToolModel();
    if (o.rate > 0.0)
        tool.limits.sampleRate = o.rate;
    PlanSettings s;
    s.latitude = degToRad(o.latitude);
    s.mode = o.mode;
    s.toleranceHorizontal = o.tolerance;
    Result<SurveyPlan> p = planSurvey(*plan, tool, s);
    if (!p) {
        std::fprintf(stderr, "apsida_plan_check: %s\n", p.error().c_str());
        return 1;
    }
    std::vector<Programme> programmes{programmeOf("recommended", p->programme, o.tolerance)};
    if (p->cheaperStation)
        programmes.push_back(
            programmeOf("cheaper station programme", *p->cheaperStation, o.tolerance));
    if (p->fewerStations)
        programmes.push_back(programmeOf("one station fewer", *p->fewerStations, o.tolerance));
    // The cheapest programme the planner tries (its widest spacing, the fewest positions at the
    // shortest dwell): where its prediction says the share falls well below, the simulation must
    // say so too.
    if (o.mode == SurveyMode::Point) {
        const std::vector<double> depths = stationDepths(
            plan->front().measuredDepth, plan->back().measuredDepth, s.spacings.front());
        Result<ProgrammeEvaluation> cheapest = evaluatePointProgramme(
            *plan, depths,
            StationProgramme{s.positions.value_or(s.positionsTried.front()), tool.limits.minDwell},
            tool, s);
        if (cheapest)
            programmes.push_back(programmeOf("cheapest tried", *cheapest, o.tolerance));
    }
    // The ladder: the planner's own candidates around its choice, so that the predicted chance
    // crosses the asked share and the simulation is seen to cross it where the prediction does.
    if (o.ladder && o.mode == SurveyMode::Point) {
        const double first = plan->front().measuredDepth, last = plan->back().measuredDepth;
        const StationProgramme chosen = p->programme.stops.front().programme;
        for (double dwell : s.dwells) {
            if (dwell < tool.limits.minDwell || dwell > tool.limits.maxDwell ||
                dwell == chosen.dwell)
                continue;
            Result<ProgrammeEvaluation> e =
                evaluatePointProgramme(*plan, stationDepths(first, last, p->spacing),
                                       StationProgramme{chosen.positions, dwell}, tool, s);
            if (e)
                programmes.push_back(programmeOf(
                    "dwell " + std::to_string(static_cast<int>(dwell)) + " s", *e, o.tolerance));
        }
        for (double spacing : s.spacings) {
            if (spacing == p->spacing)
                continue;
            Result<ProgrammeEvaluation> e =
                evaluatePointProgramme(*plan, stationDepths(first, last, spacing), chosen, tool, s);
            if (e)
                programmes.push_back(
                    programmeOf("spacing " + std::to_string(static_cast<int>(spacing)) + " m", *e,
                                o.tolerance));
        }
    }
    std::printf(
        "%s, latitude %g, tolerance %.2f m (95 %% horizontal at TD), %s, %g Hz, %d runs, "
        "seeds from %llu; the planner %s\n",
        o.plan.c_str(), o.latitude, o.tolerance,
        o.mode == SurveyMode::Point ? "point" : "continuous", tool.limits.sampleRate, o.runs,
        static_cast<unsigned long long>(o.seed),
        p->meets ? "meets" : "finds no programme that meets");
    std::printf(
        "| programme | stations | positions × dwell s | rig time h | predicted 95 %% m | "
        "predicted within | simulated within | rms true error m |\n");
    std::printf("|---|---|---|---|---|---|---|---|\n");
    int calibrated = 0, outside = 0;
    bool ok = true;
    for (std::size_t k = 0; k < programmes.size(); ++k) {
        const Programme& pr = programmes[k];
        const Outcome out = simulate(*plan, pr, tool, o);
        const double share = out.scored > 0 ? static_cast<double>(out.within) / o.runs : 0.0;
        std::printf("| %s | %zu | %d × %.0f | %.2f | %.3f | %.1f %% | %d / %d | %.3f |\n",
                    pr.name.c_str(), pr.depths.size(), pr.station.positions, pr.station.dwell,
                    pr.rigTime / 3600.0, pr.predicted, 100.0 * pr.predictedShare, out.within,
                    o.runs, out.scored > 0 ? std::sqrt(out.sumSquares / out.scored) : 0.0);
        // The recommended programme keeps its promise; a cheaper notch whose prediction says it
        // falls below the share must fall below it in simulation too.
        if (k == 0 && p->meets && share < o.minShare)
            ok = false;
        if (k > 0 && pr.predictedShare < o.minShare - 0.05 && share >= o.minShare)
            ok = false;
        // Calibration: the simulated share against the predicted chance, within the binomial
        // spread of N runs (3σ) and 5 points for the prediction's own approximations.
        const double spread =
            3.0 * std::sqrt(pr.predictedShare * (1.0 - pr.predictedShare) / o.runs);
        ++calibrated;
        if (std::abs(share - pr.predictedShare) > spread + 0.05)
            ++outside;
    }
    std::printf(
        "calibration: %d of %d programmes' simulated share within 3 binomial sigma + 5 %% "
        "of the predicted chance\n",
        calibrated - outside, calibrated);
    if (outside > 0)
        ok = false;
    return o.check && !ok ? 1 : 0;
}
