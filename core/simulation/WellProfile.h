#pragma once
// The well's true path for the simulator: inclination θ(md) and azimuth A(md) interpolated smoothly
// from points, their first and second derivatives along the measured depth, and the position that
// the tangent integrates to (conventions §1: the down-hole tangent is t = −z, in NED terms
// (sin θ cos A, sin θ sin A, cos θ)).
//
// * θ and the unwrapped A are interpolated as cubic Hermite curves between knots: a natural cubic
//   spline (C2, the default) or the monotone PCHIP of Fritsch–Carlson (C1, no overshoot; for random
//   wells with large changes between points).
// * Optional smoothing (shared/reference/bystrinskoye-profile.csv asks for "a spline or a 40 m
//   window"): the piecewise-linear profile is sampled every metre, averaged over a centred window
//   that shrinks symmetrically at the ends (so the end points stay), and the averages every 10 m
//   become the knots.
// * Above the first point and below the last the attitude of that point is held (a straight line,
//   derivatives zero): the path stays continuous. The position is integrated from MD 0.
// * Position: the tangent is integrated by 3-point Gauss–Legendre on sub-steps of at most 1 m laid
//   inside each knot interval (the integrand is smooth there), so the table of positions agrees
//   with the tangent far below 1 mm over 3 km; between table entries the same rule is applied on
//   the remaining part.

#include <Eigen/Core>
#include <span>
#include <vector>

#include "core/base/Result.h"

namespace apsida::core {

/// One point of a planned or true profile.
struct ProfilePoint {
    double measuredDepth = 0.0;  ///< MD from the rotary table [m], ≥ 0, strictly increasing
    double inclination = 0.0;    ///< θ [rad], 0…π
    double azimuth = 0.0;        ///< true azimuth A [rad]; unwrapped along the list internally
};

enum class ProfileInterpolation {
    NaturalSpline,  ///< C2 cubic spline, natural ends
    Monotone,       ///< PCHIP (Fritsch–Carlson), C1, never overshoots the points
};

struct ProfileOptions {
    ProfileInterpolation interpolation = ProfileInterpolation::NaturalSpline;
    /// Width of the centred moving average applied before interpolation [m]; 0 = none.
    double smoothingWindow = 0.0;
};

/// The attitude at one measured depth and its derivatives along MD.
struct ProfileAttitude {
    double inclination = 0.0;           ///< θ [rad]
    double azimuth = 0.0;               ///< A [rad], [0, 2π)
    double inclinationRate = 0.0;       ///< dθ/dMD [rad/m]
    double azimuthRate = 0.0;           ///< dA/dMD [rad/m]
    double inclinationCurvature = 0.0;  ///< d²θ/dMD² [rad/m²]
    double azimuthCurvature = 0.0;      ///< d²A/dMD² [rad/m²]
};

class WellProfile {
  public:
    /// At least two points, MD ≥ 0 and strictly increasing, θ within [0, π].
    static Result<WellProfile> fromPoints(std::span<const ProfilePoint> points,
                                          const ProfileOptions& options = {});

    [[nodiscard]] ProfileAttitude attitude(double measuredDepth) const;
    /// Down-hole unit tangent (north, east, down) at MD.
    [[nodiscard]] Eigen::Vector3d tangent(double measuredDepth) const;
    /// Position (north, east, TVD down) [m] from MD 0 of the profile, consistent with tangent().
    [[nodiscard]] Eigen::Vector3d position(double measuredDepth) const;

    [[nodiscard]] double firstDepth() const { return knots_.front(); }
    [[nodiscard]] double lastDepth() const { return knots_.back(); }
    /// The points the profile was made from, as given.
    [[nodiscard]] const std::vector<ProfilePoint>& points() const { return points_; }

  private:
    WellProfile() = default;
    /// Index i of the knot interval [knots_[i], knots_[i+1]] holding md (clamped).
    [[nodiscard]] std::size_t interval(double md) const;
    [[nodiscard]] Eigen::Vector3d integrateTangent(double from, double to) const;

    std::vector<ProfilePoint> points_;
    std::vector<double> knots_;                   ///< MD of the knots [m]
    std::vector<double> inclination_;             ///< θ at the knots [rad]
    std::vector<double> inclinationD_;            ///< dθ/dMD at the knots [rad/m]
    std::vector<double> azimuth_;                 ///< unwrapped A at the knots [rad]
    std::vector<double> azimuthD_;                ///< dA/dMD at the knots [rad/m]
    std::vector<double> tableDepth_;              ///< MD of the position table, from 0 [m]
    std::vector<Eigen::Vector3d> tablePosition_;  ///< (N, E, TVD) there [m]
};

}  // namespace apsida::core
