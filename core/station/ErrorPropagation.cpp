#include "core/station/ErrorPropagation.h"

#include <algorithm>
#include <cmath>

#include "core/base/EarthModel.h"
#include "core/base/Units.h"

namespace apsida::core {

namespace {
double stepFor(Eigen::Index i) {
    switch (i) {
        case kOmega1:
        case kOmega2:
            return 1e-6 * EarthModel::earthRate();
        case kForceX:
        case kForceY:
        case kForceZ:
        case kAccelBiasZ:
            return 1e-6;
        case kGSensitivityX:
        case kGSensitivityY:
            return 1e-6 * EarthModel::earthRate();
        default:
            return 1e-6;  // scale factors (1), latitude, frame angle and misalignment (rad)
    }
}
}  // namespace

Eigen::Matrix<double, 1, kStateSize> angleJacobian(const AngleOfState& angle,
                                                   const StateVector& x) {
    Eigen::Matrix<double, 1, kStateSize> j;
    for (Eigen::Index i = 0; i < kStateSize; ++i) {
        const double h = stepFor(i);
        StateVector plus = x, minus = x;
        plus(i) += h;
        minus(i) -= h;
        j(i) = units::wrapPi(angle(plus) - angle(minus)) / (2.0 * h);
    }
    return j;
}

double angleSigma(const AngleOfState& angle, const StateVector& x, const StateCovariance& p) {
    const auto j = angleJacobian(angle, x);
    return std::sqrt(std::max(0.0, (j * p * j.transpose())(0, 0)));
}

}  // namespace apsida::core
