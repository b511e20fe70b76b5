#pragma once
// The trajectory as the views draw it: points on the minimum-curvature arcs (core's
// interpolateOnArc), not on the chords, and any MD placed on them. Pure functions, no VTK.

#include <vector>

#include "core/trajectory/MinimumCurvature.h"

namespace apsida::views {

/// The trajectory at md, on the arc between the points around it; clamped to the first and the
/// last point outside them. The trajectory must not be empty.
core::TrajectoryPoint trajectoryAt(const std::vector<core::TrajectoryPoint>& trajectory, double md);

/// A dense path along the arcs: every trajectory point, and between two of them points at most
/// `step` of MD apart [m]. `segment[i]` is the index of the trajectory point ending the interval
/// that holds point i (0 for the first).
struct DensePath {
    std::vector<core::TrajectoryPoint> points;
    std::vector<std::size_t> segment;
    std::vector<double> fraction;  ///< where in that interval, 0…1 of its MD
};
DensePath densePath(const std::vector<core::TrajectoryPoint>& trajectory, double step);

}  // namespace apsida::views
