#include "core/station/NearVertical.h"

#include <Eigen/Geometry>
#include <cmath>

#include "core/base/Conventions.h"
#include "core/base/Units.h"

namespace apsida::core {

namespace {
Eigen::Vector3d upVector(const StateVector& x) {
    return correctedForce(x).normalized();
}
}  // namespace

double paperWhipstockAngle(const StateVector& x) {
    const StationGeometry g = stationGeometry(x);
    const Eigen::Vector3d u = upVector(x);
    return std::atan2(g.omega1 - g.verticalRate * u.x(), g.omega2 - g.verticalRate * u.y());
}

double housingHeadingPaper(const StateVector& x) {
    return units::wrapTwoPi(x(kFrameAngle) - paperWhipstockAngle(x));
}

ExactAttitude exactAttitude(const StateVector& x) {
    const StationGeometry g = stationGeometry(x);
    const Eigen::Vector3d up = upVector(x);
    const Eigen::Vector3d rateBody(
        g.omega1, g.omega2, (g.verticalRate - g.omega1 * up.x() - g.omega2 * up.y()) / up.z());
    const Eigen::Vector3d north = (rateBody - g.verticalRate * up) / g.horizontalRate;
    const Eigen::Vector3d east = north.cross(up);
    // Rows of the body → ENU matrix are east, north, up in body axes; its columns the body axes.
    const double xE = east.x(), xN = north.x(), yE = east.y(), yN = north.y();
    const double zE = east.z(), zN = north.z();
    ExactAttitude a;
    a.inclination = conventions::inclinationFromAccel(up);
    a.toolface = conventions::frameToolfaceFromAccel(up);
    a.azimuth = units::wrapTwoPi(std::atan2(-zE, -zN));  // the down-hole tangent is −z
    // x_N − y_E = (1 + cos θ) sin(ψ − A), x_E + y_N = (1 + cos θ) cos(ψ − A): exact at any θ <
    // 180°.
    const double psiMinusA = std::atan2(xN - yE, xE + yN);
    a.housingHeading = units::wrapTwoPi(x(kFrameAngle) - psiMinusA);
    return a;
}

double housingToolface(const StateVector& x) {
    const double psi = conventions::frameToolfaceFromAccel(correctedForce(x));
    return units::degToRad(
        conventions::tradeToolfaceDeg(conventions::housingToolface(psi, x(kFrameAngle))));
}

}  // namespace apsida::core
