#pragma once
// sin and cos of an angle a small step from one whose sin and cos are known (the continuous
// solver's per-sample trigonometry, core/continuous/ContinuousSurvey.cpp): by the addition theorem
// with sin δ, cos δ from their series, a multiplication chain in place of a libm call.

#include <cmath>

namespace apsida::core {

/// sin and cos of an angle.
struct SinCos {
    double s, c;
};

inline SinCos sinCos(double x) {
    return {std::sin(x), std::cos(x)};
}

/// sin and cos of `angle`, which lies `delta` from the angle of `base`: by the addition theorem
/// with sin δ, cos δ from their series when |δ| ≤ 10⁻³ (truncation below 10⁻¹⁷), else directly.
/// Each use adds at most a few units in the last place to the base's own error, so a chain of
/// them is refreshed by sinCos now and then (the solver: every 64 samples).
inline SinCos sinCosNear(const SinCos& base, double angle, double delta) {
    if (!(std::abs(delta) <= 1e-3))
        return sinCos(angle);
    constexpr double kSixth = 1.0 / 6.0, kTwelfth = 1.0 / 12.0;
    const double d2 = delta * delta;
    const double sd = delta - delta * d2 * kSixth;  // δ⁵/120 < 10⁻¹⁷
    const double cd = 1.0 - d2 * (0.5 - d2 * (0.5 * kTwelfth));
    return {base.s * cd + base.c * sd, base.c * cd - base.s * sd};
}

}  // namespace apsida::core
