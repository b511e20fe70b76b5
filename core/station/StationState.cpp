#include "core/station/StationState.h"

#include <cmath>

#include "core/base/Conventions.h"
#include "core/base/EarthModel.h"

namespace apsida::core {

StationGeometry stationGeometry(const StateVector& x) {
    StationGeometry g;
    const double scale = 1.0 + x(kGyroScale);
    g.omega1 = x(kOmega1) / scale;
    g.omega2 = x(kOmega2) / scale;
    const Eigen::Vector3d force = x.segment<3>(kForceX);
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
