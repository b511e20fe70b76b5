#pragma once
// The trajectory between survey stations by minimum curvature (conventions §7): the dogleg in its
// well-conditioned form, the ratio factor, north/east/TVD, dogleg severity, and points on the arc
// between stations (not on the chord).

#include <Eigen/Core>
#include <optional>
#include <span>
#include <vector>

#include "core/base/RawLog.h"
#include "core/base/Result.h"
#include "core/trajectory/SurveyStation.h"

namespace apsida::core {

struct TrajectoryPoint {
    SurveyStation station;
    double verticalDepth = 0.0;  ///< TVD [m], down
    double north = 0.0;          ///< [m]
    double east = 0.0;           ///< [m]
    double dogleg = 0.0;         ///< β from the previous point [rad]; 0 at the first
    /// Dogleg severity from the previous point [rad/m]; 0 at the first (and over zero length).
    double doglegSeverity = 0.0;

    /// The dogleg severity per course length [m] (the trade's 10 m, 30 m, 100 ft): the dogleg
    /// [rad] the curvature gives over that length. Degrees per course length are the edge's.
    [[nodiscard]] double doglegPer(double courseLength) const {
        return doglegSeverity * courseLength;
    }

    /// Horizontal displacement from the wellhead [m] and its direction [rad, 0…2π).
    [[nodiscard]] double displacement() const;
    [[nodiscard]] double displacementAzimuth() const;
};

/// β = 2 asin √(sin²(Δθ/2) + sin θ1 sin θ2 sin²(ΔA/2)) [rad].
double doglegAngle(const SurveyStation& a, const SurveyStation& b);

/// The displacement from a to b (north, east, TVD) [m].
Eigen::Vector3d minimumCurvatureStep(const SurveyStation& a, const SurveyStation& b);

/// The trajectory through the stations, MD strictly increasing. The first point sits at the
/// tie-on's TVD, north and east when one is given at its MD; a tie-on above the first station is
/// joined to it by minimum curvature, from the tie-on's inclination and azimuth where given, else
/// along the first station's direction. Without a tie-on the first point is at 0, 0, 0.
/// Errors: fewer than one station, MD not increasing, a tie-on below the first station.
Result<std::vector<TrajectoryPoint>> minimumCurvature(std::span<const SurveyStation> stations,
                                                      const std::optional<TieOn>& tieOn = {});

/// The point at md on the arc between two consecutive trajectory points (a.md ≤ md ≤ b.md).
TrajectoryPoint interpolateOnArc(const TrajectoryPoint& a, const TrajectoryPoint& b, double md);

}  // namespace apsida::core
