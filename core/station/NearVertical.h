#pragma once
// Near-vertical stations and the housing mark (conventions §5): the paper's Φ0 (eq. 13) and the
// exact attitude from the accelerometer up vector and the two Earth-rate components.

#include "core/station/StationState.h"

namespace apsida::core {

/// The paper's whipstock angle Φ0 = atan2(ω1 − Ω sin φ n̂_x, ω2 − Ω sin φ n̂_y) [rad].
double paperWhipstockAngle(const StateVector& x);

/// Housing-mark heading by the paper's small-tilt form, H ≈ F_1 − Φ0, in [0, 2π).
double housingHeadingPaper(const StateVector& x);

struct ExactAttitude {
    double azimuth = 0.0;         ///< A [rad], meaningful away from vertical
    double inclination = 0.0;     ///< θ [rad]
    double toolface = 0.0;        ///< ψ1 [rad]
    double housingHeading = 0.0;  ///< H = A − ψ_h, clockwise from true north, [0, 2π)
};

/// The exact attitude for any θ away from 90°: Ω_b = (ω1, ω2, (Ω sin φ − ω1 u_x − ω2 u_y)/u_z),
/// north = (Ω_b − Ω sin φ u)/(Ω cos φ), east = north × up.
ExactAttitude exactAttitude(const StateVector& x);

/// The housing mark's gravity toolface in the trade's sense, TF = (−ψ_h) mod 360 with
/// ψ_h = ψ1 − F_1, in [0, 2π).
double housingToolface(const StateVector& x);

}  // namespace apsida::core
