#pragma once
// A plan's predicted accuracy beside a processed run's achieved one (issue 16, item 2): at the
// run's TD and at each planned station depth the run reached, the 95 % horizontal semi-major and
// semi-minor axes, the 95 % TVD half-width and the azimuth σ, predicted (the plan) and achieved
// (the run's stated apsida-1ax accuracy), and whether the run met the plan's tolerance. Values
// only; the front ends word them.
//
// Both sides are interpolated by MD the way the views interpolate the covariance: the 1σ NEV
// covariance linear in MD between the points around the depth (a convex mix of two covariances is
// one), its ellipse and TVD half-width then taken as pointAccuracy takes them; σ_A linear in MD
// between the points around it. Both are relative to the first station of their own survey.

#include <optional>
#include <vector>

#include "core/planning/SurveyPlanner.h"

namespace apsida::core {

struct ProcessedRun;

/// One figure predicted and achieved.
struct PredictedAchieved {
    double predicted = 0.0;
    double achieved = 0.0;
};

struct PlanComparisonPoint {
    double measuredDepth = 0.0;              ///< [m]
    PredictedAchieved semiMajor, semiMinor;  ///< 95 % horizontal ellipse [m]
    PredictedAchieved vertical95;            ///< 95 % TVD half-width [m]
    /// 1σ azimuth [rad]; none where either side has no azimuth there (a vertical station).
    std::optional<PredictedAchieved> sigmaAzimuth;
};

enum class PlanVerdict {
    NoTolerance,  ///< the plan was made without a tolerance
    Met,          ///< the achieved accuracy at the run's TD is within every tolerance given
    NotMet,       ///< it exceeds one of them
};

struct PlanComparison {
    /// At the run's TD (the plan's prediction clamped to the plan's MD range).
    PlanComparisonPoint td;
    /// At each planned station depth within the run's MD range, in MD order.
    std::vector<PlanComparisonPoint> stations;
    bool reachedPlanTd = false;  ///< the run's TD is at or below the plan's (within 1 m)
    PlanVerdict verdict = PlanVerdict::NoTolerance;
    /// Which tolerance the verdict turned on: the larger achieved / tolerance (Horizontal or
    /// Vertical; None without tolerance).
    Binding binding = Binding::None;
};

/// Compares the plan with the run. Errors: the run states no accuracy (no covariance), or the plan
/// has no predicted points, or the run's MD range misses the plan's.
Result<PlanComparison> comparePlanWithRun(const SurveyPlan& plan, const ProcessedRun& run,
                                          std::optional<double> toleranceHorizontal,
                                          std::optional<double> toleranceVertical);

}  // namespace apsida::core
