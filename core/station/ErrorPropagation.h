#pragma once
// σ² = J Σ Jᵀ for an angle that is a function of the station state, with J by central differences
// (steps scaled per state component; differences of angles wrapped).

#include <functional>

#include "core/station/StationState.h"

namespace apsida::core {

using AngleOfState = std::function<double(const StateVector&)>;

/// The Jacobian of an angle [rad] with respect to the state, by central differences.
Eigen::Matrix<double, 1, kStateSize> angleJacobian(const AngleOfState& angle, const StateVector& x);

/// The predicted 1σ [rad] of angle(x) for a state with covariance P.
double angleSigma(const AngleOfState& angle, const StateVector& x, const StateCovariance& p);

}  // namespace apsida::core
