#include "core/station/AzimuthFormulas.h"

#include <algorithm>
#include <cmath>

#include "core/base/Units.h"

namespace apsida::core {

double azimuthSin(const StateVector& x) {
    const StationGeometry g = stationGeometry(x);
    const double sinA = std::clamp(g.s / g.horizontalRate, -1.0, 1.0);
    const double cosSign = (g.c / std::cos(g.inclination)) < 0.0 ? -1.0 : 1.0;
    return units::wrapTwoPi(std::atan2(sinA, cosSign * std::sqrt(1.0 - sinA * sinA)));
}

double azimuthTg(const StateVector& x) {
    const StationGeometry g = stationGeometry(x);
    return units::wrapTwoPi(std::atan2(g.s, g.c / std::cos(g.inclination)));
}

double azimuthMl(const StateVector& x, const Eigen::Matrix2d& weight) {
    const StationGeometry g = stationGeometry(x);
    const double r = g.horizontalRate;
    const double cT = std::cos(g.inclination);
    const Eigen::Vector2d obs(g.s, g.c);
    const auto cost = [&](double a) {
        const Eigen::Vector2d res = obs - Eigen::Vector2d(r * std::sin(a), r * cT * std::cos(a));
        return res.dot(weight * res);
    };
    // Global: the best of a coarse scan (the cost may have two minima when cos θ is small) …
    constexpr int kScan = 72;
    double best = 0.0, bestCost = cost(0.0);
    for (int i = 1; i < kScan; ++i) {
        const double a = 2.0 * units::kPi * i / kScan;
        if (const double f = cost(a); f < bestCost) {
            best = a;
            bestCost = f;
        }
    }
    // … then Newton on the derivative, kept inside the scan cell.
    double a = best;
    const double half = units::kPi / kScan;
    for (int it = 0; it < 50; ++it) {
        const Eigen::Vector2d res = obs - Eigen::Vector2d(r * std::sin(a), r * cT * std::cos(a));
        const Eigen::Vector2d d1(-r * std::cos(a), r * cT * std::sin(a));  // ∂res/∂A
        const Eigen::Vector2d d2(r * std::sin(a), r * cT * std::cos(a));   // ∂²res/∂A²
        const double grad = 2.0 * res.dot(weight * d1);
        const double hess = 2.0 * (d1.dot(weight * d1) + res.dot(weight * d2));
        double stepA = hess > 0.0 ? -grad / hess : (grad > 0.0 ? -half : half) * 0.25;
        stepA = std::clamp(stepA, -half, half);
        a += stepA;
        if (std::abs(stepA) < 1e-15)
            break;
    }
    return units::wrapTwoPi(a);
}

double earthRateCheck(const StateVector& x, double azimuth) {
    const StationGeometry g = stationGeometry(x);
    const double sA = std::sin(azimuth), cA = std::cos(azimuth);
    const double cT = std::cos(g.inclination);
    const double measured = (g.s * sA + g.c * cT * cA) / (sA * sA + cT * cT * cA * cA);
    return measured - g.horizontalRate;
}

}  // namespace apsida::core
