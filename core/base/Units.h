#pragma once
// Unit conversions at the boundary. Inside core everything is SI and radians.

#include <cmath>
#include <numbers>

namespace apsida::core::units {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kDegree = kPi / 180.0;             // rad per degree
inline constexpr double kHour = 3600.0;                    // s per hour
inline constexpr double kDegreePerHour = kDegree / kHour;  // rad/s per °/h
inline constexpr double kStandardGravity = 9.80665;        // g0, m/s² (CGPM 1901, a definition)
inline constexpr double kPpm = 1e-6;

constexpr double degToRad(double deg) {
    return deg * kDegree;
}
constexpr double radToDeg(double rad) {
    return rad / kDegree;
}
constexpr double degphToRadps(double degph) {
    return degph * kDegreePerHour;
}
constexpr double radpsToDegph(double radps) {
    return radps / kDegreePerHour;
}

/// Angle wrapped to [0, 2π).
inline double wrapTwoPi(double rad) {
    double r = std::fmod(rad, 2.0 * kPi);
    if (r < 0.0)
        r += 2.0 * kPi;
    return r >= 2.0 * kPi ? 0.0 : r;
}

/// Angle wrapped to (−π, π].
inline double wrapPi(double rad) {
    double r = wrapTwoPi(rad);
    return r > kPi ? r - 2.0 * kPi : r;
}

/// Degrees wrapped to [0, 360).
inline double wrap360(double deg) {
    double r = std::fmod(deg, 360.0);
    if (r < 0.0)
        r += 360.0;
    return r >= 360.0 ? 0.0 : r;
}

/// Degrees wrapped to (−180, 180].
inline double wrap180(double deg) {
    double r = wrap360(deg);
    return r > 180.0 ? r - 360.0 : r;
}

}  // namespace apsida::core::units
