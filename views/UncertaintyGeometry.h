#pragma once
// The position uncertainty as the views draw it (pure functions, no VTK): which survey points get
// an ellipse, the covariance between survey points, and the outlines — the horizontal ellipse in
// plan, the ellipse in a vertical section plane, and the ring normal to the hole in 3D (world
// axes east, north, −TVD as TrajectoryScene). The covariance is ProcessedRun::positionCovariance
// (apsida-1ax, 1σ NEV [m²]); k scales it to a confidence (core/uncertainty/ErrorEllipse.h).

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <vector>

#include "WellPath.h"
#include "core/processing/Processing.h"
#include "core/processing/RunSurvey.h"
#include "core/trajectory/MinimumCurvature.h"

namespace apsida::views {

/// Outlines drawn per ellipse.
inline constexpr int kEllipseOutlinePoints = 48;

/// The views keep the largest ellipse within this share of the well's extent (the passport, on
/// its smaller plot, within 8 %): core::ellipseDisplayScale.
inline constexpr double kViewEllipseShare = 0.04;

/// A bound on the 95 % semi-major axis of every plane's ellipse at the given points: k95·√λmax of
/// the 3×3 covariance [m] (one exaggeration then serves plan, section and 3D alike).
double largestSemiMajor(const std::vector<core::TrajectoryPoint>& trajectory,
                        const std::vector<Eigen::Matrix3d>& covariance,
                        const std::vector<std::size_t>& points);

/// The exaggeration the views use for a run: core::ellipseDisplayScale of largestSemiMajor at its
/// ellipse points over the diagonal of the box around the path and the wellhead.
double runExaggeration(const core::ProcessedRun& run);

/// The survey points that get an ellipse: every station, the continuous points thinned to at most
/// `maxContinuous` evenly spaced ones, and always the last point. Increasing indices.
std::vector<std::size_t> ellipsePoints(const std::vector<core::SurveyPoint>& survey,
                                       std::size_t maxContinuous = 20);

/// The covariance at dense-path point k: linear in MD between the survey points around it (a
/// convex mix of two covariances is one). `covariance` has one per trajectory point; zero when it
/// is empty or k is off the path.
Eigen::Matrix3d covarianceAt(const std::vector<Eigen::Matrix3d>& covariance, const DensePath& path,
                             std::size_t k);

/// The horizontal ellipse around the point in plan coordinates (east, north) [m].
std::vector<std::array<double, 2>> planOutline(const core::TrajectoryPoint& point,
                                               const Eigen::Matrix3d& covariance, double k,
                                               int count = kEllipseOutlinePoints);

/// The ellipse in the vertical plane along sectionAzimuth [rad], in section coordinates
/// (displacement along the azimuth, −TVD) [m].
std::vector<std::array<double, 2>> sectionOutline(const core::TrajectoryPoint& point,
                                                  const Eigen::Matrix3d& covariance,
                                                  double sectionAzimuth, double k,
                                                  int count = kEllipseOutlinePoints);

/// The ellipse in the plane normal to the hole, in world coordinates (east, north, −TVD) [m];
/// point j of neighbouring rings correspond (core::ellipseOutline), so rings can be joined.
std::vector<std::array<double, 3>> perpendicularRing(const core::TrajectoryPoint& point,
                                                     const Eigen::Matrix3d& covariance, double k,
                                                     int count = kEllipseOutlinePoints);

}  // namespace apsida::views
