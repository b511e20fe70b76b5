#include "core/planning/SurveyPlanner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>

#include "core/planning/ProgrammeSimulation.h"
#include "core/processing/Processing.h"
#include "core/processing/RunUncertainty.h"
#include "core/simulation/WellProfile.h"
#include "core/trajectory/MinimumCurvature.h"
#include "core/uncertainty/OneAxisUncertainty.h"

namespace apsida::core {

namespace {

Result<WellProfile> planProfile(const std::vector<SurveyStation>& plan) {
    if (plan.size() < 2)
        return Error{"a plan needs at least 2 rows", {MessageKind::PlanTooFewRows}};
    return planWellProfile(plan);
}

/// Does one station of this programme at `at` have a firm quadrant with one more position?
bool firmWithExtraPosition(const SurveyStation& at, const StationProgramme& programme,
                           const ToolModel& tool, const PlanSettings& settings) {
    StationProgramme more = programme;
    ++more.positions;
    const Result<StationPrediction> p =
        predictStation(at, more, settings.latitude, tool, settings.prediction);
    return p && !p->quadrantWeak;
}

/// Minimum curvature through the planned attitudes at `depths` against the planned path, from the
/// first depth to the last (N, E, TVD) [m].
Result<Eigen::Vector3d> methodError(const WellProfile& profile, const std::vector<double>& depths) {
    std::vector<SurveyStation> planned;
    for (double md : depths) {
        const ProfileAttitude a = profile.attitude(md);
        planned.push_back({md, a.inclination, a.azimuth});
    }
    Result<std::vector<TrajectoryPoint>> mc = minimumCurvature(planned);
    if (!mc)
        return Error{mc.error()};
    const TrajectoryPoint& f = mc->front();
    const TrajectoryPoint& l = mc->back();
    const Eigen::Vector3d computed(l.north - f.north, l.east - f.east,
                                   l.verticalDepth - f.verticalDepth);
    return Eigen::Vector3d(computed -
                           (profile.position(depths.back()) - profile.position(depths.front())));
}

/// The verdict of an evaluation whose stops, accuracy and method error are set.
void judge(ProgrammeEvaluation& out, const PlanSettings& settings) {
    const PointAccuracy& td = out.accuracy.back().accuracy;
    out.horizontal95 = td.horizontal.semiMajor + out.methodError.head<2>().norm();
    out.vertical95 = td.vertical95 + std::abs(out.methodError.z());
    out.worstSigmaAzimuth = 0.0;
    out.worstSigmaAzimuthDepth = 0.0;
    for (const PlannedStop& s : out.stops)
        if (s.formula != AzimuthFormula::Vertical && s.sigmaAzimuth > out.worstSigmaAzimuth) {
            out.worstSigmaAzimuth = s.sigmaAzimuth;
            out.worstSigmaAzimuthDepth = s.measuredDepth;
        }
    // Each tolerance given as predicted / tolerance; the binding one is the nearest to (or the
    // farthest over) its tolerance, the first of horizontal, TVD, azimuth on a tie.
    out.ratio = 0.0;
    out.binding = Binding::None;
    const auto consider = [&out](const std::optional<double>& tolerance, double predicted,
                                 Binding which) {
        if (!tolerance)
            return;
        const double r = predicted / *tolerance;
        if (out.binding == Binding::None || r > out.ratio) {
            out.ratio = r;
            out.binding = which;
        }
    };
    consider(settings.toleranceHorizontal, out.horizontal95, Binding::Horizontal);
    consider(settings.toleranceVertical, out.vertical95, Binding::Vertical);
    consider(settings.toleranceAzimuth, out.worstSigmaAzimuth, Binding::Azimuth);
    out.meets = out.ratio <= 1.0;
}

/// Φ of the standard normal.
double normalCdf(double x) {
    return 0.5 * std::erfc(-x / std::sqrt(2.0));
}

}  // namespace

double chanceWithinHorizontal(const ProgrammeEvaluation& evaluation, double tolerance) {
    if (evaluation.accuracy.empty() || !(tolerance > 0.0))
        return 0.0;
    const Ellipse& h = evaluation.accuracy.back().accuracy.horizontal;
    const double s1 = h.semiMajor / kEllipseScale95, s2 = h.semiMinor / kEllipseScale95;
    // The bias in the ellipse's axes: x along the major axis (azimuth `orientation`), y across.
    const double c = std::cos(h.orientation), s = std::sin(h.orientation);
    const Eigen::Vector2d b = evaluation.methodError.head<2>();  // north, east
    const double bx = c * b.x() + s * b.y(), by = -s * b.x() + c * b.y();
    const double r = tolerance;
    // P = ∫ N(x; bx, s1) · P(|y| ≤ √(r² − x²)) dx over |x| ≤ r, x = r sin t (no root at the ends).
    const double tiny = 1e-12 * r;
    const auto across = [&](double x) {
        const double half = std::sqrt(std::max(0.0, r * r - x * x));
        if (s2 <= tiny)
            return std::abs(by) <= half ? 1.0 : 0.0;
        return normalCdf((half - by) / s2) - normalCdf((-half - by) / s2);
    };
    if (s1 <= tiny)
        return std::abs(bx) <= r ? across(bx) : 0.0;
    // Simpson over t ∈ [−π/2, π/2], the density's span only (±10 σ) where it is narrower.
    const double lo = std::asin(std::clamp((bx - 10.0 * s1) / r, -1.0, 1.0));
    const double hi = std::asin(std::clamp((bx + 10.0 * s1) / r, -1.0, 1.0));
    if (!(hi > lo))
        return 0.0;
    constexpr int n = 4000;  // even
    const double step = (hi - lo) / n;
    double sum = 0.0;
    for (int i = 0; i <= n; ++i) {
        const double t = lo + i * step;
        const double x = r * std::sin(t);
        const double z = (x - bx) / s1;
        const double f = std::exp(-0.5 * z * z) / (s1 * std::sqrt(2.0 * units::kPi)) * across(x) *
                         r * std::cos(t);
        sum += (i == 0 || i == n ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0)) * f;
    }
    return std::clamp(sum * step / 3.0, 0.0, 1.0);
}

double chanceWithinVertical(const ProgrammeEvaluation& evaluation, double tolerance) {
    if (evaluation.accuracy.empty() || !(tolerance > 0.0))
        return 0.0;
    const double sigma = evaluation.accuracy.back().accuracy.vertical95 / kNormalScale95;
    const double b = evaluation.methodError.z();
    if (sigma <= 1e-12 * tolerance)
        return std::abs(b) <= tolerance ? 1.0 : 0.0;
    return normalCdf((tolerance - b) / sigma) - normalCdf((-tolerance - b) / sigma);
}

double gyroAllanDeviation(const GyroDataSheet& gyro, double tau) {
    const double white = gyro.angleRandomWalk * gyro.angleRandomWalk / tau;
    // First-order Gauss–Markov of steady-state σ and correlation time T: AVAR(τ) =
    // (2σ²T/τ)·[1 − (T/2τ)(3 − 4e^(−τ/T) + e^(−2τ/T))]; its root peaks at 0.62σ near τ = 1.9 T.
    const double s2 = gyro.instabilitySigma * gyro.instabilitySigma;
    const double t = gyro.instabilityTime;
    double gm = 0.0;
    if (s2 > 0.0 && t > 0.0) {
        const double x = tau / t;
        gm = 2.0 * s2 / x * (1.0 - (3.0 - 4.0 * std::exp(-x) + std::exp(-2.0 * x)) / (2.0 * x));
    }
    return std::sqrt(white + std::max(0.0, gm));
}

double allanDwell(const GyroDataSheet& gyro, double lo, double hi) {
    double best = lo, bestValue = gyroAllanDeviation(gyro, lo);
    for (double tau = lo; tau <= hi + 1e-9; tau += 1.0) {
        const double v = gyroAllanDeviation(gyro, tau);
        if (v < bestValue) {
            bestValue = v;
            best = tau;
        }
    }
    return best;
}

std::vector<double> stationDepths(double first, double last, double spacing) {
    std::vector<double> out{first};
    if (spacing > 0.0)
        for (double md = first + spacing; md < last - 0.25 * spacing; md += spacing)
            out.push_back(md);
    if (last > first)
        out.push_back(last);
    return out;
}

Result<ProgrammeEvaluation> evaluatePointProgramme(const std::vector<SurveyStation>& plan,
                                                   const std::vector<double>& depths,
                                                   const StationProgramme& programme,
                                                   const ToolModel& tool,
                                                   const PlanSettings& settings) {
    Result<WellProfile> profile = planProfile(plan);
    if (!profile)
        return profile.failure();
    if (depths.size() < 2)
        return Error{"a point survey needs at least 2 stations",
                     {MessageKind::PlanPointTooFewStations}};
    const OperationalLimits& lim = tool.limits;

    ProgrammeEvaluation out;
    ProcessedRun run;
    std::vector<SurveyStation> planned;
    double clock = 0.0;
    for (std::size_t i = 0; i < depths.size(); ++i) {
        const double md = depths[i];
        if (i > 0) {
            if (!(md > depths[i - 1]))
                return Error{"station depths must increase",
                             {MessageKind::PlanDepthsNotIncreasing}};
            const double travel = (md - depths[i - 1]) / lim.maxSpeed;
            clock += travel;
            out.rigTime += travel;
        }
        const ProfileAttitude a = profile->attitude(md);
        const SurveyStation at{md, a.inclination, a.azimuth};
        planned.push_back(at);
        Result<StationPrediction> p =
            predictStation(at, programme, settings.latitude, tool, settings.prediction, clock);
        if (!p)
            return Error{"station at " + std::to_string(md) + " m: " + p.error()};
        clock = p->endTime;
        out.rigTime += p->endTime - p->startTime;

        PlannedStop stop;
        stop.measuredDepth = md;
        stop.programme = programme;
        stop.formula = p->result.formula;
        stop.sigmaAzimuth = p->result.azimuthDefined ? p->result.azimuth.sigma : 0.0;
        stop.sigmaInclination = p->result.inclination.sigma;
        stop.quadrantWeak = p->quadrantWeak;
        stop.quadrantSigmas = p->quadrantSigmas;
        stop.note = i == 0                   ? StopNote::Initial
                    : i + 1 == depths.size() ? StopNote::Closing
                                             : StopNote::None;
        if (p->quadrantWeak)
            stop.note = firmWithExtraPosition(at, programme, tool, settings)
                            ? StopNote::QuadrantExtra
                            : StopNote::QuadrantNeighbour;
        out.stops.push_back(stop);

        StationReport report;
        report.segment.depth = md;
        report.segment.startTime = p->positions.front().time - 0.5 * p->positions.front().duration;
        report.segment.endTime = p->positions.back().time + 0.5 * p->positions.back().duration;
        report.ok = true;
        report.quadrantWeak = p->quadrantWeak;
        report.positions = p->positions;
        report.result = p->result;
        SurveyPoint sp;
        sp.station = {md, p->result.inclination.value,
                      p->result.azimuthDefined ? p->result.azimuth.value : a.azimuth};
        sp.source = SurveySource::Station;
        sp.azimuthSigma = stop.sigmaAzimuth;
        sp.inclinationSigma = stop.sigmaInclination;
        sp.azimuthDefined = p->result.azimuthDefined;
        sp.time = 0.5 * (report.segment.startTime + report.segment.endTime);
        run.run.point.stations.push_back(std::move(report));
        run.run.survey.push_back(sp);
    }

    Result<OneAxisUncertainty> u = oneAxisUncertainty(run, tool);
    if (!u)
        return Error{u.error()};
    for (std::size_t i = 0; i < depths.size(); ++i)
        out.accuracy.push_back(
            {depths[i], pointAccuracy(u->covariance[i], planned[i].inclination, planned[i].azimuth),
             u->covariance[i]});

    Result<Eigen::Vector3d> method = methodError(*profile, depths);
    if (!method)
        return Error{method.error()};
    out.methodError = *method;
    judge(out, settings);
    return out;
}

double continuousSpeedLimit(const ToolModel& tool) {
    const OperationalLimits& l = tool.limits;
    return std::max(l.minSpeed, std::min(l.maxSpeed, 0.01 * l.sampleRate));
}

std::vector<double> bridgeEnds(const std::vector<SurveyStation>& plan, double minimumInclination) {
    std::vector<double> out;
    Result<WellProfile> profile = planProfile(plan);
    if (!profile)
        return out;
    bool below = false;
    for (double md = profile->firstDepth(); md <= profile->lastDepth(); md += 1.0) {
        const double theta = profile->attitude(md).inclination;
        if (theta < minimumInclination)
            below = true;
        else if (below && theta >= 1.5 * minimumInclination) {
            out.push_back(md);
            below = false;
        }
    }
    return out;
}

Result<ProgrammeEvaluation> evaluateContinuousProgramme(const std::vector<SurveyStation>& plan,
                                                        const std::vector<double>& depths,
                                                        const StationProgramme& programme,
                                                        double speed, const ToolModel& tool,
                                                        const PlanSettings& settings) {
    Result<WellProfile> profile = planProfile(plan);
    if (!profile)
        return profile.failure();
    if (depths.size() < 2)
        return Error{"a continuous survey needs an initial and a closing station",
                     {MessageKind::PlanContinuousNeedsStations}};
    Result<Scenario> sc = continuousProgrammeScenario(plan, depths, programme, speed, tool,
                                                      settings.latitude, settings.predictionSeed);
    if (!sc)
        return Error{sc.error()};
    Result<Simulation> sim = sc->simulate();
    if (!sim)
        return Error{sim.error()};
    ProcessingSettings ps;
    ps.tool = tool;
    ps.run.latitude = settings.latitude;
    ps.run.point.station.estimator = settings.prediction.station.estimator;
    ps.run.point.station.formula = settings.prediction.station.formula;
    Result<ProcessedRun> run = processLog(sim->log, ps);
    if (!run)
        return Error{"the programme's simulated run: " + run.error()};
    if (run->accuracy.size() != run->trajectory.size() || run->trajectory.size() < 2)
        return Error{"the programme's simulated run states no accuracy: " +
                     std::string(kindCode(run->uncertaintyNote.empty()
                                              ? MessageKind::None
                                              : run->uncertaintyNote.front().kind))};

    ProgrammeEvaluation out;
    const std::vector<double> ends = bridgeEnds(plan, ContinuousSettings{}.minimumInclination);
    for (std::size_t i = 0; i < depths.size(); ++i) {
        const StationReport* found = nullptr;
        for (const StationReport& st : run->run.point.stations)
            if (st.ok && st.result && std::abs(st.segment.depth - depths[i]) < 5.0)
                found = &st;
        if (!found)
            return Error{"the programme's simulated run lost its station at " +
                         std::to_string(depths[i]) + " m"};
        PlannedStop stop;
        stop.measuredDepth = depths[i];
        stop.programme = programme;
        stop.formula = found->result->formula;
        stop.sigmaAzimuth = found->result->azimuthDefined ? found->result->azimuth.sigma : 0.0;
        stop.sigmaInclination = found->result->inclination.sigma;
        stop.quadrantWeak = found->quadrantWeak;
        const bool afterBridge = std::any_of(
            ends.begin(), ends.end(), [&](double e) { return std::abs(e - depths[i]) < 1.0; });
        stop.note = i == 0                   ? StopNote::Initial
                    : i + 1 == depths.size() ? StopNote::Closing
                    : afterBridge            ? StopNote::AfterBridge
                                             : StopNote::Intermediate;
        out.stops.push_back(stop);
        if (i > 0)
            out.spans.push_back({depths[i - 1], depths[i], speed});
    }
    const double first = run->trajectory.front().station.measuredDepth;
    std::vector<double> mds;
    for (std::size_t i = 0; i < run->trajectory.size(); ++i) {
        const double md = run->trajectory[i].station.measuredDepth;
        out.accuracy.push_back({md, run->accuracy[i], run->positionCovariance[i]});
        if (mds.empty() || md > mds.back())
            mds.push_back(std::clamp(md, first, profile->lastDepth()));
    }
    Result<Eigen::Vector3d> method = methodError(*profile, mds);
    if (!method)
        return Error{method.error()};
    out.methodError = *method;
    const auto& t = sim->log.samples.time;
    out.rigTime = t.empty() ? 0.0 : t.back() - t.front();
    judge(out, settings);
    return out;
}

namespace {

/// The dwells tried: those of the list within the tool's shortest dwell and the Allan dwell, the
/// shortest always, the Allan dwell last.
std::vector<double> dwellsTried(const std::vector<double>& list, double lo, double allan) {
    std::vector<double> dwells(1, lo);
    for (double d : list)
        if (d > lo && d <= allan)
            dwells.push_back(d);
    if (dwells.back() < allan)
        dwells.push_back(allan);
    return dwells;
}

/// The positions tried: the user's, or the settings' list (those ≥ 4; 5 if none is).
std::vector<int> positionsTried(const PlanSettings& settings) {
    if (settings.positions)
        return {*settings.positions};
    std::vector<int> out;
    for (int k : settings.positionsTried)
        if (k >= 4 && std::find(out.begin(), out.end(), k) == out.end())
            out.push_back(k);
    if (out.empty())
        out.push_back(5);
    return out;
}

/// The stations of a continuous programme with `intermediate` stations spread evenly between the
/// initial and the closing one, and a station after each bridged stretch.
std::vector<double> continuousDepths(const std::vector<SurveyStation>& plan, int intermediate) {
    const double first = plan.front().measuredDepth, last = plan.back().measuredDepth;
    std::vector<double> depths{first, last};
    for (int k = 1; k <= intermediate; ++k)
        depths.push_back(first + (last - first) * k / (intermediate + 1));
    for (double e : bridgeEnds(plan, ContinuousSettings{}.minimumInclination))
        if (e > first + 20.0 && e < last - 20.0)
            depths.push_back(e);
    std::sort(depths.begin(), depths.end());
    std::vector<double> out;
    for (double d : depths)
        if (out.empty() || d - out.back() >= 20.0)
            out.push_back(d);
    if (out.back() != last)
        out.back() = last;
    return out;
}

/// One programme tried: its outer step (a spacing, or a number of intermediate stations) and its
/// station programme (the index in stationProgrammesTried).
struct Tried {
    std::size_t outer, dwell;
    ProgrammeEvaluation eval;
};

struct Search {
    std::vector<Tried> tried;
    std::optional<std::size_t> best;  ///< the first that meets, or the least ratio
};

/// The search both modes make: outer steps from the cheapest, at each the station programmes from
/// the cheapest until one meets; it stops at the first outer step where one meets. `frontier`: for
/// each number of positions the programme of its longest dwell. A longer dwell, up to the Allan
/// dwell the dwells are capped at, never predicts worse at the same positions, so where none of
/// the frontier meets at an outer step no programme there does, and the step is passed after
/// those few (an impossible tolerance took 315 evaluations on the 2.7 km well, 8 s; now 35).
template <class Evaluate>
Result<Search> searchProgrammes(std::size_t outerCount, std::size_t dwellCount,
                                const std::vector<std::size_t>& frontier, Evaluate evaluate) {
    Search out;
    const auto record = [&out](std::size_t o, std::size_t d, ProgrammeEvaluation e) {
        out.tried.push_back({o, d, std::move(e)});
        const ProgrammeEvaluation& t = out.tried.back().eval;
        if (!out.best || t.meets || t.ratio < out.tried[*out.best].eval.ratio)
            out.best = out.tried.size() - 1;
        return t.meets;
    };
    for (std::size_t o = 0; o < outerCount && !(out.best && out.tried[*out.best].eval.meets); ++o) {
        std::map<std::size_t, ProgrammeEvaluation> known;
        bool any = frontier.empty();
        for (std::size_t f : frontier) {
            Result<ProgrammeEvaluation> e = evaluate(o, f);
            if (!e)
                return e.failure();
            any = any || e->meets;
            known.emplace(f, std::move(e).value());
        }
        if (!any) {
            for (auto& [d, e] : known)
                record(o, d, std::move(e));
            continue;
        }
        for (std::size_t d = 0; d < dwellCount; ++d) {
            ProgrammeEvaluation e;
            if (const auto k = known.find(d); k != known.end()) {
                e = std::move(k->second);
            } else {
                Result<ProgrammeEvaluation> r = evaluate(o, d);
                if (!r)
                    return r.failure();
                e = std::move(r).value();
            }
            if (record(o, d, std::move(e)))
                break;
        }
    }
    return out;
}

/// For each number of positions among `programmes`, the index of its longest dwell.
std::vector<std::size_t> longestDwellOfEach(const std::vector<StationProgramme>& programmes) {
    std::map<int, std::size_t> longest;
    for (std::size_t i = 0; i < programmes.size(); ++i) {
        const auto at = longest.find(programmes[i].positions);
        if (at == longest.end() || programmes[i].dwell > programmes[at->second].dwell)
            longest[programmes[i].positions] = i;
    }
    std::vector<std::size_t> out;
    for (const auto& [k, i] : longest)
        out.push_back(i);
    return out;
}

Result<SurveyPlan> planContinuous(const std::vector<SurveyStation>& plan, const ToolModel& tool,
                                  const PlanSettings& settings, SurveyPlan out) {
    const OperationalLimits& lim = tool.limits;
    const std::vector<StationProgramme> programmes =
        stationProgrammesTried(positionsTried(settings),
                               dwellsTried(settings.continuousDwells, lim.minDwell,
                                           std::min(lim.maxDwell, out.allanDwell)),
                               lim);
    out.speed = continuousSpeedLimit(tool);
    const auto search = searchProgrammes(
        static_cast<std::size_t>(settings.maxIntermediate) + 1, programmes.size(),
        longestDwellOfEach(programmes), [&](std::size_t m, std::size_t di) {
            return evaluateContinuousProgramme(plan, continuousDepths(plan, static_cast<int>(m)),
                                               programmes[di], out.speed, tool, settings);
        });
    if (!search)
        return search.failure();
    const std::vector<Tried>& tried = search->tried;
    out.programmesEvaluated = tried.size();
    const std::optional<std::size_t> best = search->best;
    const Tried& chosen = tried[*best];
    out.programme = chosen.eval;
    out.meets = chosen.eval.meets;
    if (!out.meets)
        out.limit = Limit::Dwell;
    for (const Tried& t : tried)
        if (t.outer == chosen.outer && t.dwell + 1 == chosen.dwell) {
            out.cheaperStation = t.eval;
            out.cheaperStationProgramme = programmes[t.dwell];
        }
    for (const Tried& t : tried)
        if (t.outer + 1 == chosen.outer && t.dwell == chosen.dwell)
            out.fewerStations = t.eval;
    if (!out.fewerStations && chosen.outer > 0) {
        Result<ProgrammeEvaluation> e = evaluateContinuousProgramme(
            plan, continuousDepths(plan, static_cast<int>(chosen.outer) - 1),
            chosen.eval.stops.front().programme, out.speed, tool, settings);
        if (e)
            out.fewerStations = std::move(e).value();
    }
    return out;
}

}  // namespace

std::vector<StationProgramme> stationProgrammesTried(const std::vector<int>& positions,
                                                     const std::vector<double>& dwells,
                                                     const OperationalLimits& limits) {
    std::vector<StationProgramme> out;
    for (int k : positions)
        for (double d : dwells)
            out.push_back({k, d});
    std::stable_sort(
        out.begin(), out.end(), [&limits](const StationProgramme& a, const StationProgramme& b) {
            const double ta = stationRigTime(a, limits), tb = stationRigTime(b, limits);
            if (ta != tb)
                return ta < tb;
            return a.positions < b.positions;
        });
    return out;
}

Result<SurveyPlan> planSurvey(const std::vector<SurveyStation>& plan, const ToolModel& tool,
                              const PlanSettings& settings) {
    if (plan.size() < 2)
        return Error{"a plan needs at least 2 rows", {MessageKind::PlanTooFewRows}};
    const OperationalLimits& lim = tool.limits;
    SurveyPlan out;
    out.mode = settings.mode;
    out.allanDwell = allanDwell(tool.gyro, lim.minDwell, lim.maxDwell);
    if (settings.mode == SurveyMode::Continuous)
        return planContinuous(plan, tool, settings, std::move(out));

    const std::vector<StationProgramme> programmes = stationProgrammesTried(
        positionsTried(settings),
        dwellsTried(settings.dwells, lim.minDwell, std::min(lim.maxDwell, out.allanDwell)), lim);
    std::vector<double> spacings =
        settings.spacing ? std::vector<double>{*settings.spacing} : settings.spacings;

    const double first = plan.front().measuredDepth, last = plan.back().measuredDepth;
    // The fewest stations that meet (the widest spacing), at the cheapest station programme that
    // meets there; with none that meets, the least ratio.
    const auto search = searchProgrammes(
        spacings.size(), programmes.size(), longestDwellOfEach(programmes),
        [&](std::size_t si, std::size_t di) {
            return evaluatePointProgramme(plan, stationDepths(first, last, spacings[si]),
                                          programmes[di], tool, settings);
        });
    if (!search)
        return search.failure();
    const std::vector<Tried>& tried = search->tried;
    out.programmesEvaluated = tried.size();
    const std::optional<std::size_t> best = search->best;
    const Tried& chosen = tried[*best];
    out.programme = chosen.eval;
    out.meets = chosen.eval.meets;
    out.spacing = spacings[chosen.outer];
    if (!out.meets) {
        // Which limit stops it: at the closest spacing the method's error alone, or the dwell.
        const double methodH = chosen.eval.methodError.head<2>().norm();
        const bool methodOver = chosen.eval.binding != Binding::Azimuth &&
                                settings.toleranceHorizontal &&
                                methodH > 0.5 * *settings.toleranceHorizontal;
        out.limit = methodOver ? Limit::Spacing : Limit::Dwell;
    }
    // One notch cheaper.
    for (const Tried& t : tried) {
        if (t.outer == chosen.outer && t.dwell + 1 == chosen.dwell) {
            out.cheaperStation = t.eval;
            out.cheaperStationProgramme = programmes[t.dwell];
        }
    }
    if (chosen.outer > 0) {
        const std::vector<double> depths = stationDepths(first, last, spacings[chosen.outer - 1]);
        Result<ProgrammeEvaluation> e = evaluatePointProgramme(
            plan, depths, chosen.eval.stops.front().programme, tool, settings);
        if (e) {
            out.fewerStations = std::move(e).value();
            out.fewerStationsSpacing = spacings[chosen.outer - 1];
        }
    }
    return out;
}

}  // namespace apsida::core
