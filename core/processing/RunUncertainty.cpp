#include "core/processing/RunUncertainty.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "core/base/Conventions.h"
#include "core/base/Units.h"
#include "core/station/ErrorPropagation.h"
#include "core/station/StationSolver.h"
#include "core/station/StationState.h"

namespace apsida::core {
namespace {

/// One error of the tool (conventions §8) and where it acts: on the stations' state (an index),
/// on a continuous span's own integration (a ContinuousToolTerm), on the accelerometers of the
/// continuous points.
struct ToolTerm {
    const char* name;
    std::optional<StateIndex> station;
    int continuous = -1;     ///< ContinuousToolTerm, or −1
    int accelerometer = -1;  ///< 0 b_z, 1 s_x, 2 s_y, 3 s_z; −1 none
    double sigma = 0.0;
    /// +1: the state holds the value used (the latitude), so the error responds with the slope;
    /// −1: the state holds a correction (nominal 0), so the error responds with its negative.
    double sign = -1.0;
};

std::vector<ToolTerm> toolTerms(const ToolModel& t) {
    return {
        {"gyro-scale", kGyroScale, kTermScale, -1, t.gyro.scaleFactorSigma, -1.0},
        {"latitude", kLatitude, kTermLatitude, -1, t.latitudeSigma, +1.0},
        {"misalignment-y", kMisalignmentY, kTermMisalignmentY, -1, t.gyro.misalignmentYSigma, -1.0},
        {"misalignment-z", std::nullopt, kTermMisalignmentZ, -1, t.gyro.misalignmentZSigma, -1.0},
        {"g-sensitivity-x", kGSensitivityX, kTermGSensitivityX, -1, t.gyro.gSensitivitySigma, -1.0},
        {"g-sensitivity-y", kGSensitivityY, kTermGSensitivityY, -1, t.gyro.gSensitivitySigma, -1.0},
        {"g-sensitivity-z", std::nullopt, kTermGSensitivityZ, -1, t.gyro.gSensitivitySigma, -1.0},
        {"temperature", std::nullopt, kTermTemperature, -1, t.gyro.temperatureCoefficient, -1.0},
        {"accelerometer-bias-z", kAccelBiasZ, -1, 0, t.accelerometers.biasSigma, -1.0},
        {"accelerometer-scale-x", kAccelScaleX, -1, 1, t.accelerometers.scaleFactorSigma, -1.0},
        {"accelerometer-scale-y", kAccelScaleY, -1, 2, t.accelerometers.scaleFactorSigma, -1.0},
        {"accelerometer-scale-z", kAccelScaleZ, -1, 3, t.accelerometers.scaleFactorSigma, -1.0},
    };
}

/// What the budget needs of one solved station.
struct StationInfo {
    bool azimuthDefined = false;
    Eigen::Matrix<double, 1, kStateSize> azimuthSlope, inclinationSlope;
    double azimuthOwn = 0.0;      ///< σ of its own (measured) part [rad]
    double inclinationOwn = 0.0;  ///< [rad]
    double driftSigma = 0.0;      ///< of its drift estimate at its middle [rad/s]
};

StationInfo stationInfo(const StationReport& st) {
    const StationResult& r = *st.result;
    StationInfo info;
    const StateCovariance& p = r.covariance;
    // The measured part: the tool's indices left out (they have no cross terms with the rest).
    StateCovariance own = p;
    for (StateIndex j : kToolErrors) {
        own.row(j).setZero();
        own.col(j).setZero();
    }
    const AngleOfState inclination = [](const StateVector& s) {
        return conventions::inclinationFromAccel(correctedForce(s));
    };
    info.inclinationSlope = angleJacobian(inclination, r.state);
    info.inclinationOwn = std::sqrt(
        std::max(0.0, (info.inclinationSlope * own * info.inclinationSlope.transpose())(0, 0)));
    info.azimuthDefined = r.azimuthDefined;
    if (r.azimuthDefined) {
        info.azimuthSlope = angleJacobian(reportedAzimuth(r), linearisationState(r));
        if (r.quadrantMirrored)
            info.azimuthSlope = -info.azimuthSlope;  // A' = π − A
        info.azimuthOwn = std::sqrt(
            std::max(0.0, (info.azimuthSlope * own * info.azimuthSlope.transpose())(0, 0)) +
            r.quadrantVariance);
    } else {
        info.azimuthSlope.setZero();
    }
    const double middle = 0.5 * (st.segment.startTime + st.segment.endTime);
    info.driftSigma = std::sqrt(std::max(0.0, r.rates.driftVarianceAt(middle)));
    return info;
}

/// The inclination of a continuous point (θ from the accelerometers) responds to their errors
/// through the forward model n = ((1 + s_x) n_x, (1 + s_y) n_y, (1 + s_z) n_z + b_z).
double continuousInclinationSlope(int accelerometer, double theta, double psi) {
    const Eigen::Vector3d n(std::sin(theta) * std::sin(psi), std::sin(theta) * std::cos(psi),
                            std::cos(theta));
    constexpr double h = 1e-6;
    const auto measured = [&](double e) {
        Eigen::Vector3d m = n;
        if (accelerometer == 0)
            m.z() += e;
        else
            m(accelerometer - 1) *= 1.0 + e;
        return conventions::inclinationFromAccel(m);
    };
    return (measured(h) - measured(-h)) / (2.0 * h);
}

/// A span as the budget sees it: its points' survey indices, its stations, its closure.
struct SpanLink {
    const ContinuousResult* result = nullptr;
    std::vector<std::optional<std::size_t>> pointIndex;  ///< survey index of each point
    std::optional<std::size_t> start, end;  ///< indices into the point survey's stations
    bool closed = false;
};

/// The closure's response of a point with sensitivities h to a misfit: g = h·gain.
double gainAt(const ContinuousResult& c, double h0, double w0, double w1) {
    return Eigen::Vector3d(h0, w0, w1).dot(c.closure.gain);
}

/// Where a survey point comes from: a station of the point survey, or a span's point (or the
/// station that takes a span's fused azimuth at its start or end).
struct Origin {
    std::optional<std::size_t> station;
    std::optional<std::size_t> span;
    std::optional<std::size_t> point;  ///< within the span; none with `span`: a fused station
    bool atEnd = false;                ///< the fused station closes the span (t = T)
};

/// The sensitivities (h0, w0, w1, v, tool terms) of a span at a point, or at its start / end.
struct At {
    double h0 = 1.0, w0 = 0.0, w1 = 0.0, v = 0.0;
    std::array<double, kContinuousToolTerms> s{};
    double md = 0.0;
};

At atPoint(const ContinuousPoint& p) {
    return {p.h0, p.w0, p.w1, p.v, p.toolSensitivity, p.measuredDepth};
}

At atStart(const ContinuousResult& c) {
    At a;
    a.md = c.span.startDepth;
    return a;
}

At atEnd(const ContinuousResult& c) {
    return {c.closure.h0,   c.closure.w0, c.closure.w1, c.closure.v, c.closure.toolSensitivity,
            c.span.endDepth};
}

double bridgeResponse(const ContinuousResult& c, const BridgedStretch& b, double md, double h0,
                      double kappa) {
    const double sign = c.downward ? 1.0 : -1.0;
    const double x = sign * (md - b.fromDepth), length = sign * (b.toDepth - b.fromDepth);
    if (x <= 0.0)
        return 0.0;
    if (x < length)
        return kappa * x;
    return kappa * length * (b.h0AtEnd != 0.0 ? h0 / b.h0AtEnd : 1.0);
}

/// The name of station k's own azimuth source (0-based k; the alignment split finds it by it).
std::string stationAzimuthSource(std::size_t k) {
    return "station " + std::to_string(k + 1) + " azimuth";
}

OneAxisErrorSource zeroSource(std::string name, std::size_t n) {
    return {std::move(name), std::vector<double>(n, 0.0), std::vector<double>(n, 0.0), 0.0, false};
}

/// The budget at `survey`, points of the run: with `bothPasses` the spans of either direction, and
/// the stations keep their own azimuths (the comparison's), else the spans of the survey's
/// direction, a station that bounds one taking its fused azimuth (the survey's).
Result<OneAxisBudget> budgetAt(const RunSurvey& runSurvey, const ToolModel& tool,
                               const std::vector<SurveyPoint>& survey, bool bothPasses,
                               const OneAxisSettings& settings) {
    const std::size_t n = survey.size();
    if (n == 0)
        return Error{"the run has no survey points", {MessageKind::RunNoSurveyPoints}};
    const PointSurvey& ps = runSurvey.point;

    // The stations' slopes and own errors.
    std::vector<std::optional<StationInfo>> info(ps.stations.size());
    for (std::size_t i = 0; i < ps.stations.size(); ++i)
        if (ps.stations[i].ok && ps.stations[i].result)
            info[i] = stationInfo(ps.stations[i]);

    // Each survey point's origin; the spans of the survey's direction and their points.
    std::vector<Origin> origin(n);
    std::vector<SpanLink> spans;
    for (const ContinuousSpanReport& c : runSurvey.continuous) {
        if (!c.solved || (!bothPasses && c.result->downward != runSurvey.surveyDownward))
            continue;
        SpanLink link;
        link.result = &*c.result;
        link.start = c.startStation;
        link.end = c.endStation;
        link.closed = c.result->closure.closed;
        link.pointIndex.assign(c.result->points.size(), std::nullopt);
        spans.push_back(std::move(link));
    }
    for (std::size_t i = 0; i < n; ++i) {
        const SurveyPoint& p = survey[i];
        if (p.source == SurveySource::Station) {
            for (std::size_t k = 0; k < ps.stations.size(); ++k) {
                const StationReport& st = ps.stations[k];
                if (!info[k])
                    continue;
                const double middle = 0.5 * (st.segment.startTime + st.segment.endTime);
                if (std::abs(st.segment.depth - p.station.measuredDepth) < 1e-9 &&
                    std::abs(middle - p.time) < 1e-6) {
                    origin[i].station = k;
                    break;
                }
            }
            if (!origin[i].station)
                return Error{"survey point at " + std::to_string(p.station.measuredDepth) +
                                 " m: no solved station",
                             {MessageKind::SurveyPointWithoutStation, {p.station.measuredDepth}}};
            continue;
        }
        for (std::size_t s = 0; s < spans.size() && !origin[i].span; ++s) {
            const auto& pts = spans[s].result->points;
            for (std::size_t k = 0; k < pts.size(); ++k)
                if (std::abs(pts[k].time - p.time) < 1e-9) {
                    origin[i].span = s;
                    origin[i].point = k;
                    spans[s].pointIndex[k] = i;
                    break;
                }
        }
        if (bothPasses && !origin[i].span)
            return Error{
                "survey point at " + std::to_string(p.station.measuredDepth) + " m: no solved span",
                {MessageKind::SurveyPointWithoutStation, {p.station.measuredDepth}}};
    }
    // A station that closes a span takes the span's fused azimuth (RunSurvey: in the spans'
    // order, a later span's start over an earlier one's end).
    for (std::size_t s = 0; s < spans.size() && !bothPasses; ++s) {
        if (!spans[s].closed)
            continue;
        for (std::size_t i = 0; i < n; ++i) {
            if (origin[i].station == spans[s].start) {
                origin[i].span = s;
                origin[i].atEnd = false;
            } else if (origin[i].station == spans[s].end) {
                origin[i].span = s;
                origin[i].atEnd = true;
            }
        }
    }

    OneAxisBudget b;
    b.survey = surveyStations(survey);
    b.randomAzimuth.assign(n, 0.0);
    b.randomInclination.assign(n, 0.0);

    // The response at survey point i of an error that moves the stations' azimuths by
    // `stationAzimuth` (per station) and the spans' own integration by `spanOpen(span, at)`.
    const auto respond = [&](OneAxisErrorSource& src, const auto& stationAzimuth,
                             const auto& spanOpen) {
        for (std::size_t i = 0; i < n; ++i) {
            const Origin& o = origin[i];
            if (!o.span) {
                if (o.station && survey[i].azimuthDefined)
                    src.azimuth[i] += stationAzimuth(*o.station);
                continue;
            }
            const SpanLink& link = spans[*o.span];
            const ContinuousResult& c = *link.result;
            const At at = o.point ? atPoint(c.points[*o.point]) : o.atEnd ? atEnd(c) : atStart(c);
            const At end = atEnd(c);
            const double g = link.closed ? gainAt(c, at.h0, at.w0, at.w1) : 0.0;
            const double dStart = link.start ? stationAzimuth(*link.start) : 0.0;
            const double dEnd = link.closed && link.end ? stationAzimuth(*link.end) : 0.0;
            const double open = spanOpen(*o.span, at), openEnd = spanOpen(*o.span, end);
            src.azimuth[i] += (at.h0 - g * end.h0) * dStart + g * dEnd + open - g * openEnd;
        }
    };
    const auto noStation = [](std::size_t) { return 0.0; };
    const auto noSpan = [](std::size_t, const At&) { return 0.0; };

    // The tool's errors.
    for (const ToolTerm& t : toolTerms(tool)) {
        if (!(t.sigma > 0.0))
            continue;
        OneAxisErrorSource src = zeroSource(t.name, n);
        src.tool = true;
        const auto stationAzimuth = [&](std::size_t k) {
            return t.station && info[k] && info[k]->azimuthDefined
                       ? t.sign * info[k]->azimuthSlope(*t.station) * t.sigma
                       : 0.0;
        };
        const auto spanOpen = [&](std::size_t, const At& at) {
            return t.continuous >= 0 ? at.s[static_cast<std::size_t>(t.continuous)] * t.sigma : 0.0;
        };
        respond(src, stationAzimuth, spanOpen);
        if (t.accelerometer >= 0) {
            for (std::size_t i = 0; i < n; ++i) {
                const Origin& o = origin[i];
                if (o.station && info[*o.station])
                    src.inclination[i] =
                        t.sign * info[*o.station]->inclinationSlope(*t.station) * t.sigma;
                else if (o.span && o.point) {
                    const ContinuousPoint& p = spans[*o.span].result->points[*o.point];
                    src.inclination[i] = continuousInclinationSlope(t.accelerometer, p.inclination,
                                                                    p.frameToolface) *
                                         t.sigma;
                }
            }
        }
        b.shared.push_back(std::move(src));
    }

    // Each station's own azimuth error and its drift estimate's error; its own inclination.
    for (std::size_t k = 0; k < ps.stations.size(); ++k) {
        if (!info[k])
            continue;
        if (info[k]->azimuthDefined && info[k]->azimuthOwn > 0.0) {
            OneAxisErrorSource src = zeroSource(stationAzimuthSource(k), n);
            respond(
                src, [&](std::size_t j) { return j == k ? info[k]->azimuthOwn : 0.0; }, noSpan);
            b.shared.push_back(std::move(src));
        }
        if (info[k]->driftSigma > 0.0) {
            OneAxisErrorSource src = zeroSource("station " + std::to_string(k + 1) + " drift", n);
            const auto spanOpen = [&](std::size_t s, const At& at) {
                double v = 0.0;
                if (spans[s].start == k)
                    v += at.w0;
                if (spans[s].closed && spans[s].end == k)
                    v += at.w1;
                return v * info[k]->driftSigma;
            };
            respond(src, noStation, spanOpen);
            if (std::any_of(src.azimuth.begin(), src.azimuth.end(),
                            [](double v) { return v != 0.0; }))
                b.shared.push_back(std::move(src));
        }
    }
    for (std::size_t i = 0; i < n; ++i)
        if (origin[i].station && info[*origin[i].station])
            b.randomInclination[i] = info[*origin[i].station]->inclinationOwn;

    // The random walk along each span, one increment per output interval (and the last one, to
    // the closing station), and each bridged stretch.
    for (std::size_t s = 0; s < spans.size(); ++s) {
        const ContinuousResult& c = *spans[s].result;
        const double q = c.noiseDensity2;
        std::vector<At> grid;
        grid.push_back(atStart(c));
        for (const ContinuousPoint& p : c.points)
            grid.push_back(atPoint(p));
        grid.push_back(atEnd(c));
        for (std::size_t k = 1; k < grid.size() && q > 0.0; ++k) {
            const double phi = grid[k - 1].h0 != 0.0 ? grid[k].h0 / grid[k - 1].h0 : 1.0;
            const double increment = grid[k].v - phi * phi * grid[k - 1].v;
            if (!(increment > 0.0))
                continue;
            const double sigma = std::sqrt(q * increment);
            const double at = grid[k].h0;
            OneAxisErrorSource src = zeroSource(
                "span " + std::to_string(s + 1) + " random walk " + std::to_string(k), n);
            // Open: Φ(t, t_k) after the increment (by the points' order along the span).
            const auto spanOpen = [&, k](std::size_t span, const At& here) {
                if (span != s)
                    return 0.0;
                const double along = c.downward ? here.md - grid[k].md : grid[k].md - here.md;
                return along >= -1e-9 && at != 0.0 ? sigma * here.h0 / at : 0.0;
            };
            respond(src, noStation, spanOpen);
            b.shared.push_back(std::move(src));
        }
        for (std::size_t j = 0; j < c.bridges.size(); ++j) {
            OneAxisErrorSource src =
                zeroSource("span " + std::to_string(s + 1) + " bridge " + std::to_string(j + 1), n);
            const auto spanOpen = [&, j](std::size_t span, const At& here) {
                return span == s ? bridgeResponse(c, c.bridges[j], here.md, here.h0,
                                                  c.bridgedTurnRateSigma)
                                 : 0.0;
            };
            respond(src, noStation, spanOpen);
            b.shared.push_back(std::move(src));
        }
    }

    // The cable depth's scale factor.
    if (tool.depth.scaleFactorSigma > 0.0) {
        OneAxisErrorSource src = zeroSource("depth-scale", n);
        src.tool = true;
        src.depthScale = tool.depth.scaleFactorSigma;
        b.shared.push_back(std::move(src));
    }

    if (!settings.sharedScaleFactor || !settings.correlatedSpans) {
        // Every point independent with its whole σ (the comparison the tests make: it
        // underestimates the plan error).
        const auto sigmas = pointSigmas(b);
        for (std::size_t i = 0; i < n; ++i) {
            b.randomAzimuth[i] = sigmas[i].azimuth;
            b.randomInclination[i] = sigmas[i].inclination;
        }
        b.shared.clear();
    }
    return b;
}

}  // namespace

Result<OneAxisBudget> oneAxisBudget(const ProcessedRun& run, const ToolModel& tool,
                                    const OneAxisSettings& settings) {
    return budgetAt(run.run, tool, run.run.survey, false, settings);
}

Result<OneAxisBudget> oneAxisBudgetAtPoints(const RunSurvey& run, const ToolModel& tool,
                                            const std::vector<SurveyPoint>& points) {
    return budgetAt(run, tool, points, true, {});
}

std::vector<PointSigma> pointSigmas(const OneAxisBudget& b) {
    std::vector<PointSigma> out;
    for (std::size_t i = 0; i < b.survey.size(); ++i) {
        double va = b.randomAzimuth[i] * b.randomAzimuth[i];
        double vi = b.randomInclination[i] * b.randomInclination[i];
        double ta = 0.0, ti = 0.0;
        for (const OneAxisErrorSource& s : b.shared) {
            const double a = s.azimuth[i] * s.azimuth[i], c = s.inclination[i] * s.inclination[i];
            va += a;
            vi += c;
            if (s.tool) {
                ta += a;
                ti += c;
            }
        }
        out.push_back({std::sqrt(va), std::sqrt(vi), std::sqrt(ta), std::sqrt(ti)});
    }
    return out;
}

Result<OneAxisAlignmentSplit> oneAxisAlignmentSplit(const ProcessedRun& run,
                                                    const ToolModel& tool) {
    Result<OneAxisBudget> budget = oneAxisBudget(run, tool);
    if (!budget)
        return budget.failure();
    const std::size_t stations = run.run.point.stations.size();
    const auto isAlignment = [stations](const OneAxisErrorSource& src) {
        for (std::size_t k = 0; k < stations; ++k)
            if (src.name == stationAzimuthSource(k))
                return true;
        return false;
    };
    OneAxisBudget alignment = *budget, rest = *budget;
    std::fill(alignment.randomAzimuth.begin(), alignment.randomAzimuth.end(), 0.0);
    std::fill(alignment.randomInclination.begin(), alignment.randomInclination.end(), 0.0);
    alignment.shared.clear();
    rest.shared.clear();
    for (const OneAxisErrorSource& src : budget->shared)
        (isAlignment(src) ? alignment : rest).shared.push_back(src);
    Result<OneAxisUncertainty> a = propagateOneAxis(alignment);
    if (!a)
        return a.failure();
    Result<OneAxisUncertainty> r = propagateOneAxis(rest);
    if (!r)
        return r.failure();
    return OneAxisAlignmentSplit{std::move(a->covariance), std::move(r->covariance)};
}

Result<OneAxisUncertainty> oneAxisUncertainty(const ProcessedRun& run, const ToolModel& tool,
                                              const OneAxisSettings& settings) {
    auto budget = oneAxisBudget(run, tool, settings);
    if (!budget)
        return budget.failure();
    return propagateOneAxis(*budget);
}

}  // namespace apsida::core
