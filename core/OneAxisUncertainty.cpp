#include "OneAxisUncertainty.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "AzimuthFormulas.h"
#include "StationState.h"
#include "Units.h"

namespace apsida::core {
namespace {

/// The station report a survey point came from (same depth, same middle time).
const StationReport* stationOf(const PointSurvey& point, const SurveyPoint& p) {
    for (const StationReport& st : point.stations) {
        if (!st.ok || !st.result)
            continue;
        const double middle = 0.5 * (st.segment.startTime + st.segment.endTime);
        if (std::abs(st.segment.depth - p.station.measuredDepth) < 1e-9 &&
            std::abs(middle - p.time) < 1e-6)
            return &st;
    }
    return nullptr;
}

/// ∂A/∂x_index of the station's formula at its state, numerically; of the azimuth reported, so
/// with the opposite sign when the station took the mirror branch (A' = π − A).
double azimuthDerivative(const StationResult& r, Eigen::Index index) {
    const auto formula = [&r](const StateVector& x) {
        return r.formula == AzimuthFormula::Tg ? azimuthTg(x) : azimuthSin(x);
    };
    const double step = index == kGyroScale ? 1e-6 : 1e-7;
    StateVector plus = r.state, minus = r.state;
    plus(index) += step;
    minus(index) -= step;
    const double slope = units::wrapPi(formula(plus) - formula(minus)) / (2.0 * step);
    return r.quadrantMirrored ? -slope : slope;
}

/// ∂(ΔN, ΔE, ΔV)/∂(A, θ) of the course a → b, by a's angles (first) or b's (second).
using CourseJacobian = Eigen::Matrix<double, 3, 2>;

CourseJacobian courseDerivative(const SurveyStation& a, const SurveyStation& b, bool byFirst) {
    constexpr double kStep = 1e-6;
    CourseJacobian j;
    for (int c = 0; c < 2; ++c) {
        SurveyStation ap = a, am = a, bp = b, bm = b;
        SurveyStation& p = byFirst ? ap : bp;
        SurveyStation& m = byFirst ? am : bm;
        (c == 0 ? p.azimuth : p.inclination) += kStep;
        (c == 0 ? m.azimuth : m.inclination) -= kStep;
        j.col(c) = (minimumCurvatureStep(ap, bp) - minimumCurvatureStep(am, bm)) / (2.0 * kStep);
    }
    return j;
}

/// The spans: maximal runs of continuous points with the stations that bound them (a station
/// between two spans goes with the first), numbered from 0; −1 for a point outside every span.
std::vector<int> spanGroups(const std::vector<SurveySource>& sources) {
    const std::size_t n = sources.size();
    std::vector<int> group(n, -1);
    int groups = 0;
    for (std::size_t i = 0; i < n;) {
        if (sources[i] != SurveySource::Continuous) {
            ++i;
            continue;
        }
        std::size_t end = i;
        while (end < n && sources[end] == SurveySource::Continuous)
            ++end;
        const std::size_t first = i > 0 && group[i - 1] < 0 ? i - 1 : i;
        const std::size_t last = end < n ? end : n - 1;
        for (std::size_t k = first; k <= last; ++k)
            group[k] = groups;
        ++groups;
        i = end;
    }
    return group;
}

}  // namespace

Result<OneAxisBudget> oneAxisBudget(const ProcessedRun& run, const OneAxisSettings& settings) {
    const std::vector<SurveyPoint>& survey = run.run.survey;
    const std::size_t n = survey.size();
    if (n == 0)
        return Error{"the run has no survey points"};
    OneAxisBudget b;
    b.survey = surveyStations(survey);
    b.randomAzimuth.assign(n, 0.0);
    b.randomInclination.assign(n, 0.0);
    OneAxisErrorSource scale{"gyro-scale", std::vector<double>(n, 0.0),
                             std::vector<double>(n, 0.0)};
    OneAxisErrorSource latitude{"latitude", std::vector<double>(n, 0.0),
                                std::vector<double>(n, 0.0)};

    std::vector<SurveySource> sources;
    for (const SurveyPoint& p : survey)
        sources.push_back(p.source);
    const std::vector<int> group =
        settings.correlatedSpans ? spanGroups(sources) : std::vector<int>(n, -1);
    const int groups = group.empty() ? 0 : *std::max_element(group.begin(), group.end()) + 1;
    std::vector<OneAxisErrorSource> spans(static_cast<std::size_t>(groups));
    for (int g = 0; g < groups; ++g)
        spans[static_cast<std::size_t>(g)] = {"span " + std::to_string(g + 1) + " azimuth",
                                              std::vector<double>(n, 0.0),
                                              std::vector<double>(n, 0.0)};
    // The span's inclination error is a source of its own: the accelerometers' residual bias has
    // nothing to do with the closure's azimuth error (one source for both would make them fully
    // correlated and the plan ellipse flat). Its size: the σ_θ of the span's start station (the
    // accelerometers' fit there), which RunSurvey gives every continuous point.
    std::vector<OneAxisErrorSource> spanTilts(static_cast<std::size_t>(groups));
    for (int g = 0; g < groups; ++g)
        spanTilts[static_cast<std::size_t>(g)] = {"span " + std::to_string(g + 1) + " inclination",
                                                  std::vector<double>(n, 0.0),
                                                  std::vector<double>(n, 0.0)};

    for (std::size_t i = 0; i < n; ++i) {
        const SurveyPoint& p = survey[i];
        const double sigmaA = p.azimuthDefined ? p.azimuthSigma : 0.0;
        double sigmaTheta = p.inclinationSigma;
        double sharedScale = 0.0, sharedLatitude = 0.0;
        if (p.source == SurveySource::Station) {
            const StationReport* st = stationOf(run.run.point, p);
            if (!st)
                return Error{"survey point at " + std::to_string(p.station.measuredDepth) +
                             " m: no solved station"};
            const StationResult& r = *st->result;
            sigmaTheta = r.inclination.sigma;
            if (settings.sharedScaleFactor && r.azimuthDefined) {
                sharedScale = azimuthDerivative(r, kGyroScale) *
                              std::sqrt(std::max(0.0, r.covariance(kGyroScale, kGyroScale)));
                sharedLatitude = azimuthDerivative(r, kLatitude) *
                                 std::sqrt(std::max(0.0, r.covariance(kLatitude, kLatitude)));
            }
        }
        const int g = group[i];
        if (g >= 0) {
            spans[static_cast<std::size_t>(g)].azimuth[i] = sigmaA;
            if (p.source == SurveySource::Station)
                b.randomInclination[i] = sigmaTheta;
            else
                spanTilts[static_cast<std::size_t>(g)].inclination[i] = p.inclinationSigma;
            continue;
        }
        // Independent: what the shared parts leave of the whole σ.
        const double shared2 = sharedScale * sharedScale + sharedLatitude * sharedLatitude;
        b.randomAzimuth[i] = std::sqrt(std::max(0.0, sigmaA * sigmaA - shared2));
        b.randomInclination[i] = sigmaTheta;
        scale.azimuth[i] = sharedScale;
        latitude.azimuth[i] = sharedLatitude;
    }
    if (settings.sharedScaleFactor) {
        b.shared.push_back(std::move(scale));
        b.shared.push_back(std::move(latitude));
    }
    for (OneAxisErrorSource& s : spans)
        b.shared.push_back(std::move(s));
    for (OneAxisErrorSource& s : spanTilts)
        b.shared.push_back(std::move(s));
    return b;
}

Result<OneAxisBudget> oneAxisBudgetFromSurvey(std::span<const SurveyStation> survey,
                                              std::span<const double> sigmaAzimuth,
                                              std::span<const double> sigmaInclination,
                                              std::span<const SurveySource> sources,
                                              bool correlatedSpans) {
    const std::size_t n = survey.size();
    if (n == 0)
        return Error{"no survey points"};
    if (sigmaAzimuth.size() != n || (!sigmaInclination.empty() && sigmaInclination.size() != n) ||
        (!sources.empty() && sources.size() != n))
        return Error{"the σ columns do not match the survey"};
    OneAxisBudget b;
    b.survey.assign(survey.begin(), survey.end());
    b.randomAzimuth.assign(sigmaAzimuth.begin(), sigmaAzimuth.end());
    b.randomInclination.assign(n, 0.0);
    if (!sigmaInclination.empty())
        b.randomInclination.assign(sigmaInclination.begin(), sigmaInclination.end());
    std::vector<SurveySource> src(n, SurveySource::Station);
    if (!sources.empty())
        src.assign(sources.begin(), sources.end());
    const std::vector<int> group = correlatedSpans ? spanGroups(src) : std::vector<int>(n, -1);
    for (std::size_t i = 0; i < n; ++i) {
        const int g = group[i];
        if (g < 0)
            continue;
        const auto index = static_cast<std::size_t>(g);
        while (b.shared.size() <= index)
            b.shared.push_back({"span " + std::to_string(b.shared.size() + 1) + " azimuth",
                                std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)});
        b.shared[index].azimuth[i] = b.randomAzimuth[i];
        b.randomAzimuth[i] = 0.0;
    }
    // A span's continuous points share their inclination error too (their σ_θ is the start
    // station's), as a source of its own; the stations keep theirs independent.
    const std::size_t azimuthSources = b.shared.size();
    for (std::size_t g = 0; g < azimuthSources; ++g)
        b.shared.push_back({"span " + std::to_string(g + 1) + " inclination",
                            std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)});
    for (std::size_t i = 0; i < n; ++i) {
        const int g = group[i];
        if (g < 0 || src[i] != SurveySource::Continuous)
            continue;
        b.shared[azimuthSources + static_cast<std::size_t>(g)].inclination[i] =
            b.randomInclination[i];
        b.randomInclination[i] = 0.0;
    }
    return b;
}

Result<OneAxisUncertainty> propagateOneAxis(const OneAxisBudget& budget) {
    const std::size_t n = budget.survey.size();
    if (n == 0)
        return Error{"no survey points"};
    if (budget.randomAzimuth.size() != n || budget.randomInclination.size() != n)
        return Error{"the random errors do not match the survey"};
    for (const OneAxisErrorSource& s : budget.shared)
        if (s.azimuth.size() != n || s.inclination.size() != n)
            return Error{"the source '" + s.name + "' does not match the survey"};
    for (std::size_t i = 1; i < n; ++i)
        if (!(budget.survey[i].measuredDepth > budget.survey[i - 1].measuredDepth))
            return Error{"measured depth does not increase at point " + std::to_string(i + 1)};

    // Course j joins point j − 1 to point j (j ≥ 1).
    std::vector<CourseJacobian> byStart(n, CourseJacobian::Zero()),
        byEnd(n, CourseJacobian::Zero());
    for (std::size_t j = 1; j < n; ++j) {
        byStart[j] = courseDerivative(budget.survey[j - 1], budget.survey[j], true);
        byEnd[j] = courseDerivative(budget.survey[j - 1], budget.survey[j], false);
    }

    OneAxisUncertainty out;
    out.covariance.assign(n, Eigen::Matrix3d::Zero());
    // Independent errors: point i moves every point below it by (byEnd_i + byStart_{i+1}) ε_i,
    // point i itself by byEnd_i ε_i.
    Eigen::Matrix3d closedCourses = Eigen::Matrix3d::Zero();  // Σ over points fully above k
    for (std::size_t k = 1; k < n; ++k) {
        const Eigen::Vector2d var(budget.randomAzimuth[k] * budget.randomAzimuth[k],
                                  budget.randomInclination[k] * budget.randomInclination[k]);
        // Point k − 1 is now fully inside (both its courses lie above k).
        const std::size_t i = k - 1;
        const Eigen::Vector2d vi(budget.randomAzimuth[i] * budget.randomAzimuth[i],
                                 budget.randomInclination[i] * budget.randomInclination[i]);
        const CourseJacobian gi = (i > 0 ? byEnd[i] : CourseJacobian::Zero()) + byStart[k];
        closedCourses += gi * vi.asDiagonal() * gi.transpose();
        out.covariance[k] = closedCourses + byEnd[k] * var.asDiagonal() * byEnd[k].transpose();
    }
    // Shared errors: one displacement per source, accumulated down the survey.
    for (const OneAxisErrorSource& s : budget.shared) {
        Eigen::Vector3d e = Eigen::Vector3d::Zero();
        for (std::size_t k = 1; k < n; ++k) {
            const Eigen::Vector2d a(s.azimuth[k - 1], s.inclination[k - 1]);
            const Eigen::Vector2d b(s.azimuth[k], s.inclination[k]);
            e += byStart[k] * a + byEnd[k] * b;
            out.covariance[k] += e * e.transpose();
        }
    }
    return out;
}

Result<OneAxisUncertainty> oneAxisUncertainty(const ProcessedRun& run,
                                              const OneAxisSettings& settings) {
    auto budget = oneAxisBudget(run, settings);
    if (!budget)
        return Error{budget.error()};
    return propagateOneAxis(*budget);
}

}  // namespace apsida::core
