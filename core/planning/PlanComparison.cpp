#include "core/planning/PlanComparison.h"

#include <algorithm>
#include <cmath>

#include "core/processing/Processing.h"

namespace apsida::core {

namespace {

/// Linear interpolation by MD over n > 0 rows (mdAt(i) increasing), clamped at the ends.
template <typename MdAt, typename ValueAt>
auto interpolate(std::size_t n, double md, MdAt mdAt, ValueAt valueAt) {
    using V = decltype(valueAt(std::size_t{0}));
    if (n == 0 || md <= mdAt(0))
        return V(valueAt(0));
    for (std::size_t i = 1; i < n; ++i) {
        const double a = mdAt(i - 1), b = mdAt(i);
        if (md <= b) {
            const double f = b > a ? (md - a) / (b - a) : 1.0;
            return V((1.0 - f) * valueAt(i - 1) + f * valueAt(i));
        }
    }
    return V(valueAt(n - 1));
}

struct Figures {
    double semiMajor = 0.0, semiMinor = 0.0, vertical95 = 0.0;
};

Figures figuresOf(const Eigen::Matrix3d& covariance) {
    const PointAccuracy a = pointAccuracy(covariance, 0.0, 0.0);
    return {a.horizontal.semiMajor, a.horizontal.semiMinor, a.vertical95};
}

struct Sides {
    const ProgrammeEvaluation& plan;
    const ProcessedRun& run;

    [[nodiscard]] PlanComparisonPoint at(double md) const {
        const auto& p = plan.accuracy;
        const Figures predicted = figuresOf(interpolate(
            p.size(), md, [&](std::size_t i) { return p[i].measuredDepth; },
            [&](std::size_t i) -> Eigen::Matrix3d { return p[i].covariance; }));
        const auto& t = run.trajectory;
        const Figures achieved = figuresOf(interpolate(
            t.size(), md, [&](std::size_t i) { return t[i].station.measuredDepth; },
            [&](std::size_t i) -> Eigen::Matrix3d { return run.positionCovariance[i]; }));
        PlanComparisonPoint out;
        out.measuredDepth = md;
        out.semiMajor = {predicted.semiMajor, achieved.semiMajor};
        out.semiMinor = {predicted.semiMinor, achieved.semiMinor};
        out.vertical95 = {predicted.vertical95, achieved.vertical95};

        // σ_A: the planned stops' and the run's survey points' that have an azimuth.
        std::vector<double> stopMd, stopSigma, pointMd, pointSigma;
        for (const PlannedStop& s : plan.stops)
            if (s.formula != AzimuthFormula::Vertical) {
                stopMd.push_back(s.measuredDepth);
                stopSigma.push_back(s.sigmaAzimuth);
            }
        for (const SurveyPoint& s : run.run.survey)
            if (s.azimuthDefined) {
                pointMd.push_back(s.station.measuredDepth);
                pointSigma.push_back(s.azimuthSigma);
            }
        if (!stopMd.empty() && !pointMd.empty()) {
            const double sp = interpolate(
                stopMd.size(), md, [&](std::size_t i) { return stopMd[i]; },
                [&](std::size_t i) { return stopSigma[i]; });
            const double sa = interpolate(
                pointMd.size(), md, [&](std::size_t i) { return pointMd[i]; },
                [&](std::size_t i) { return pointSigma[i]; });
            out.sigmaAzimuth = PredictedAchieved{sp, sa};
        }
        return out;
    }
};

}  // namespace

Result<PlanComparison> comparePlanWithRun(const SurveyPlan& plan, const ProcessedRun& run,
                                          std::optional<double> toleranceHorizontal,
                                          std::optional<double> toleranceVertical) {
    const ProgrammeEvaluation& e = plan.programme;
    if (e.accuracy.empty() || e.stops.empty())
        return Error{"the plan has no predicted accuracy"};
    if (run.trajectory.empty() || run.positionCovariance.size() != run.trajectory.size())
        return Error{"the run states no accuracy"};
    const double runTop = run.trajectory.front().station.measuredDepth;
    const double runTd = run.trajectory.back().station.measuredDepth;
    const double planTop = e.accuracy.front().measuredDepth;
    const double planTd = e.accuracy.back().measuredDepth;
    if (runTd < planTop || runTop > planTd)
        return Error{"the run's MD range misses the plan's"};

    const Sides sides{e, run};
    PlanComparison out;
    out.td = sides.at(std::min(runTd, planTd));
    out.td.measuredDepth = runTd;
    for (const PlannedStop& s : e.stops)
        if (s.measuredDepth >= runTop - 1e-6 && s.measuredDepth <= runTd + 1e-6)
            out.stations.push_back(sides.at(s.measuredDepth));
    out.reachedPlanTd = runTd >= planTd - 1.0;

    double worst = -1.0;
    if (toleranceHorizontal && *toleranceHorizontal > 0.0) {
        worst = out.td.semiMajor.achieved / *toleranceHorizontal;
        out.binding = Binding::Horizontal;
    }
    if (toleranceVertical && *toleranceVertical > 0.0) {
        const double r = out.td.vertical95.achieved / *toleranceVertical;
        if (r > worst) {
            worst = r;
            out.binding = Binding::Vertical;
        }
    }
    out.verdict = worst < 0.0    ? PlanVerdict::NoTolerance
                  : worst <= 1.0 ? PlanVerdict::Met
                                 : PlanVerdict::NotMet;
    return out;
}

}  // namespace apsida::core
