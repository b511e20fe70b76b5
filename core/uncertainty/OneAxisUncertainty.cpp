#include "core/uncertainty/OneAxisUncertainty.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/base/Units.h"

namespace apsida::core {
namespace {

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

}  // namespace

std::vector<int> spanGroups(std::span<const SurveySource> sources) {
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

Result<OneAxisBudget> oneAxisBudgetFromSurvey(std::span<const OneAxisSurveyPoint> survey,
                                              bool correlatedSpans, double depthScale) {
    const std::size_t n = survey.size();
    if (n == 0)
        return Error{"no survey points"};
    OneAxisBudget b;
    std::vector<SurveySource> src;
    OneAxisErrorSource tool{"tool", std::vector<double>(n, 0.0), std::vector<double>(n, 0.0), 0.0,
                            true};
    for (std::size_t i = 0; i < n; ++i) {
        const OneAxisSurveyPoint& p = survey[i];
        b.survey.push_back(p.station);
        const double ta = std::min(p.sigmaAzimuthTool, p.sigmaAzimuth);
        const double ti = std::min(p.sigmaInclinationTool, p.sigmaInclination);
        tool.azimuth[i] = ta;
        tool.inclination[i] = ti;
        b.randomAzimuth.push_back(std::sqrt(p.sigmaAzimuth * p.sigmaAzimuth - ta * ta));
        b.randomInclination.push_back(std::sqrt(p.sigmaInclination * p.sigmaInclination - ti * ti));
        src.push_back(p.source);
    }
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
    const bool anyTool =
        std::any_of(tool.azimuth.begin(), tool.azimuth.end(), [](double v) { return v > 0.0; }) ||
        std::any_of(tool.inclination.begin(), tool.inclination.end(),
                    [](double v) { return v > 0.0; });
    if (anyTool)
        b.shared.push_back(std::move(tool));
    // The cable's scale factor: a source of its own, independent of the tool's angle errors (in
    // one source the two would cancel or add by the sign of their sensitivities).
    if (depthScale > 0.0)
        b.shared.push_back({"depth-scale", std::vector<double>(n, 0.0), std::vector<double>(n, 0.0),
                            depthScale, true});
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
    // The courses' displacements (for the depth's scale factor).
    std::vector<Eigen::Vector3d> course(n, Eigen::Vector3d::Zero());
    for (std::size_t j = 1; j < n; ++j)
        course[j] = minimumCurvatureStep(budget.survey[j - 1], budget.survey[j]);
    // Shared errors: one displacement per source, accumulated down the survey.
    for (const OneAxisErrorSource& s : budget.shared) {
        Eigen::Vector3d e = Eigen::Vector3d::Zero();
        for (std::size_t k = 1; k < n; ++k) {
            const Eigen::Vector2d a(s.azimuth[k - 1], s.inclination[k - 1]);
            const Eigen::Vector2d b(s.azimuth[k], s.inclination[k]);
            e += byStart[k] * a + byEnd[k] * b + s.depthScale * course[k];
            out.covariance[k] += e * e.transpose();
        }
    }
    return out;
}

}  // namespace apsida::core
