#pragma once
// The frames, angles and static sensor equations of the one-axis gyro inclinometer, written once.
// Source: shared/spec/conventions.md §1 (frames), §2 (sensor equations), §5 (trade toolface).
//
//   ENU: E east, N north, U up.  Body (frame) axes x, y, z: z along the probe axis pointing
//   up-hole, x the gyro input axis, y at the high side when the frame toolface ψ = 0; ψ grows by a
//   right-hand turn about z (counter-clockwise looking down-hole). A is the true azimuth
//   (clockwise from north), θ the inclination (0 = vertical).

#include <Eigen/Core>
#include <cmath>

#include "core/base/Units.h"

namespace apsida::core::conventions {

/// Attitude matrix C (body → ENU): its columns are the body axes x, y, z in ENU (§1).
/// @param azimuth true azimuth A [rad]; @param inclination θ [rad]; @param frameToolface ψ [rad].
inline Eigen::Matrix3d bodyToEnu(double azimuth, double inclination, double frameToolface) {
    const double sA = std::sin(azimuth), cA = std::cos(azimuth);
    const double sT = std::sin(inclination), cT = std::cos(inclination);
    const double sP = std::sin(frameToolface), cP = std::cos(frameToolface);
    const Eigen::Vector3d x0(cA, -sA, 0.0);
    const Eigen::Vector3d y0(cT * sA, cT * cA, sT);   // high side
    const Eigen::Vector3d z(-sT * sA, -sT * cA, cT);  // up-hole; the down-hole tangent is −z
    Eigen::Matrix3d c;
    c.col(0) = cP * x0 + sP * y0;
    c.col(1) = -sP * x0 + cP * y0;
    c.col(2) = z;
    return c;
}

/// Earth rate in ENU, Ω·(0, cos φ, sin φ) [rad/s]. @param latitude φ [rad].
inline Eigen::Vector3d earthRateEnu(double earthRate, double latitude) {
    return earthRate * Eigen::Vector3d(0.0, std::cos(latitude), std::sin(latitude));
}

/// Specific force in body axes in units of g0 at rest, (g/g0)·(sin θ sin ψ, sin θ cos ψ, cos θ).
inline Eigen::Vector3d specificForceBody(const Eigen::Matrix3d& bodyToEnu, double gravityRatio) {
    return gravityRatio * bodyToEnu.transpose() * Eigen::Vector3d::UnitZ();
}

/// Inclination θ [rad] from the specific force in body axes (any unit): atan2(√(nx²+ny²), nz).
inline double inclinationFromAccel(const Eigen::Vector3d& specificForce) {
    return std::atan2(std::hypot(specificForce.x(), specificForce.y()), specificForce.z());
}

/// Frame toolface ψ [rad] from the specific force in body axes: atan2(nx, ny).
inline double frameToolfaceFromAccel(const Eigen::Vector3d& specificForce) {
    return std::atan2(specificForce.x(), specificForce.y());
}

/// The trade's gravity toolface in degrees [0, 360), clockwise from the high side looking
/// down-hole, of a body toolface ψ [rad] (ψ counts the other way): TF = (−ψ) mod 360 (§5).
inline double tradeToolfaceDeg(double toolfaceRad) {
    return units::wrap360(-units::radToDeg(toolfaceRad));
}

/// Housing toolface ψ_h = ψ − F (§1): the frame angle F is measured from the housing.
inline double housingToolface(double frameToolface, double frameAngle) {
    return frameToolface - frameAngle;
}

/// Housing-mark heading H = (A − ψ_h) mod 360 = (A + TF) mod 360 [deg] (§5).
inline double housingHeadingDeg(double azimuth, double housingToolfaceRad) {
    return units::wrap360(units::radToDeg(azimuth - housingToolfaceRad));
}

/// The three Earth-rate components sensed along body x, y, z (§2 without drift) [rad/s].
inline Eigen::Vector3d earthRateBody(const Eigen::Matrix3d& bodyToEnu, double earthRate,
                                     double latitude) {
    return bodyToEnu.transpose() * earthRateEnu(earthRate, latitude);
}

}  // namespace apsida::core::conventions
