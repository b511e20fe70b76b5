#include "core/station/StationState.h"

#include <cmath>

#include "core/base/Conventions.h"
#include "core/base/EarthModel.h"

namespace apsida::core {

Eigen::Vector3d correctedForce(const StateVector& x) {
    return {x(kForceX) / (1.0 + x(kAccelScaleX)), x(kForceY) / (1.0 + x(kAccelScaleY)),
            (x(kForceZ) - x(kAccelBiasZ)) / (1.0 + x(kAccelScaleZ))};
}

StationGeometry stationGeometry(const StateVector& x) {
    StationGeometry g;
    const Eigen::Vector3d force = correctedForce(x);
    const double scale = 1.0 + x(kGyroScale);
    // The g-sensitivity the calibration left: δK·n at ψ1 goes into ω1, its turn by 90° into ω2
    // (n_x(ψ1 + 90°) = n_y(ψ1), n_y(ψ1 + 90°) = −n_x(ψ1)).
    const double g1 = x(kGSensitivityX) * force.x() + x(kGSensitivityY) * force.y();
    const double g2 = x(kGSensitivityX) * force.y() - x(kGSensitivityY) * force.x();
    const double a = (x(kOmega1) - g1) / scale;  // ω1 + m_y ω2
    const double b = (x(kOmega2) - g2) / scale;  // ω2 − m_y ω1
    const double m = x(kMisalignmentY);
    g.omega1 = (a - m * b) / (1.0 + m * m);
    g.omega2 = (b + m * a) / (1.0 + m * m);
    g.inclination = conventions::inclinationFromAccel(force);
    g.toolface = conventions::frameToolfaceFromAccel(force);
    const double omega = EarthModel::earthRate();
    g.horizontalRate = omega * std::cos(x(kLatitude));
    g.verticalRate = omega * std::sin(x(kLatitude));
    const double sP = std::sin(g.toolface), cP = std::cos(g.toolface);
    g.s = -g.omega1 * cP + g.omega2 * sP;
    g.c = g.omega1 * sP + g.omega2 * cP - g.verticalRate * std::sin(g.inclination);
    return g;
}

}  // namespace apsida::core
