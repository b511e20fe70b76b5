#pragma once
// The continuous solver's per-sample trigonometry (core/continuous/ContinuousSurvey.cpp), where
// the angles move little from one sample to the next: sin and cos of an angle a small step from
// one whose sin and cos are known, by the addition theorem with sin δ, cos δ from their series;
// and the angles of a group of vectors from the angle of the group's first, by the series of the
// arc tangent of each one's turn from it. Multiplication chains in place of libm calls.

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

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

/// The largest |t| atanSeries takes: 0.05 (2.9°).
constexpr double kAtanSeriesBound = 0.05;

/// atan t for |t| ≤ kAtanSeriesBound by its series to t¹³ (the rest below 4·10⁻²⁰ of t).
inline double atanSeries(double t) {
    const double t2 = t * t;
    constexpr double k3 = 1.0 / 3.0, k5 = 1.0 / 5.0, k7 = 1.0 / 7.0, k9 = 1.0 / 9.0,
                     k11 = 1.0 / 11.0, k13 = 1.0 / 13.0;
    return t - t * t2 * (k3 - t2 * (k5 - t2 * (k7 - t2 * (k9 - t2 * (k11 - t2 * k13)))));
}

/// The most vectors anglesNear takes at once.
constexpr std::size_t kAnglesGroup = 64;

/// out[i] = atan2(y[i], x[i]) for i < count ≤ kAnglesGroup, of vectors that turn little from one
/// to the next: the first by std::atan2, each other as that angle plus the arc tangent of its
/// turn from the first, t = (x₀ y − y₀ x) / (x₀ x + y₀ y), by atanSeries where |t| ≤ 0.05, else
/// (and for a non-finite or zero vector) by std::atan2. Within a few 10⁻¹⁶ rad of std::atan2 —
/// or 2π from it where a group crosses ±π, which an unwrapped angle takes alike. The first loop
/// has no call and no branch, so the compiler runs it on several vectors at a time.
inline void anglesNear(const double* y, const double* x, std::size_t count, double* out) {
    if (count == 0)
        return;
    const double y0 = y[0], x0 = x[0];
    const double ref = std::atan2(y0, x0);
    std::array<double, kAnglesGroup> turn;
    for (std::size_t i = 0; i < count; ++i) {
        const double cross = x0 * y[i] - y0 * x[i], dot = x0 * x[i] + y0 * y[i];
        const double t = dot > 0.0 ? cross / dot : std::numeric_limits<double>::infinity();
        turn[i] = t;
        out[i] = ref + atanSeries(t);
    }
    out[0] = ref;
    for (std::size_t i = 1; i < count; ++i)
        if (!(std::abs(turn[i]) <= kAtanSeriesBound))
            out[i] = std::atan2(y[i], x[i]);
}

}  // namespace apsida::core
