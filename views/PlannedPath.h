#pragma once
// A survey plan as the views draw it beside (or without) a run (issue 16): the planned path by
// minimum curvature through the plan's rows (vertical above its first row, as processLog takes a
// run without a tie-on), and the points of the predicted accuracy on it with their 1σ NEV
// covariance (core::PredictedPoint). Pure functions, no VTK; the outlines are
// UncertaintyGeometry's.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "core/planning/SurveyPlanner.h"
#include "core/trajectory/MinimumCurvature.h"
#include "core/trajectory/SurveyStation.h"

namespace apsida::core {
struct ProcessedRun;
}

namespace apsida::views {

struct PlannedPath {
    std::vector<core::TrajectoryPoint> trajectory;  ///< through the plan's rows
    /// Where the predicted ellipses go: on the planned path at the predicted points' MDs (every
    /// planned station; a continuous plan's points thinned as ellipsePoints thins a run's).
    std::vector<core::TrajectoryPoint> points;
    std::vector<Eigen::Matrix3d> covariance;  ///< 1σ NEV [m²], one per point
};

/// The plan's path and its ellipse points; empty when the rows make no path.
PlannedPath plannedPath(const std::vector<core::SurveyStation>& rows, const core::SurveyPlan& plan);

/// The exaggeration one legend states for the run's ellipses and the plan's alike:
/// core::ellipseDisplayScale of the largest semi-major axis of both over the diagonal of the box
/// around both paths and the wellhead (either may be null; with the plan null it is
/// runExaggeration's).
double sharedExaggeration(const core::ProcessedRun* run, const PlannedPath* plan);

}  // namespace apsida::views
