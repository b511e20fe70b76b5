#pragma once
// Azimuth of an inclined station from its state (conventions §4): the sin formula (paper eq. 5),
// the tg formula (paper eq. 7) and maximum likelihood with the known horizontal Earth rate;
// the horizontal Earth-rate QC value. Pure functions; all angles in radians, azimuths in [0, 2π).

#include <Eigen/Core>

#include "core/station/StationState.h"

namespace apsida::core {

/// sin A = S / (Ω cos φ), the quadrant from the sign of C / cos θ.
double azimuthSin(const StateVector& x);

/// A = atan2(S, C / cos θ).
double azimuthTg(const StateVector& x);

/// The A minimising r(A)ᵀ W r(A), r = (S − R sin A, C − R cos θ cos A). W is the inverse
/// covariance of (S, C), or the identity.
double azimuthMl(const StateVector& x, const Eigen::Matrix2d& weight);

/// Measured minus expected horizontal Earth rate at azimuth A [rad/s]:
/// R̂ = (S sin A + C cos θ cos A) / (sin²A + cos²θ cos²A), minus Ω cos φ.
double earthRateCheck(const StateVector& x, double azimuth);

}  // namespace apsida::core
