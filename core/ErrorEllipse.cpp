#include "ErrorEllipse.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "Units.h"

namespace apsida::core {

double ellipseScale(double probability) {
    if (!(probability > 0.0 && probability < 1.0))
        return std::numeric_limits<double>::quiet_NaN();
    return std::sqrt(-2.0 * std::log1p(-probability));
}

Ellipse ellipseOf(const Eigen::Matrix2d& covariance, double k) {
    const double a = covariance(0, 0);
    const double d = covariance(1, 1);
    const double b = 0.5 * (covariance(0, 1) + covariance(1, 0));
    const double mean = 0.5 * (a + d);
    const double radius = std::hypot(0.5 * (a - d), b);
    Ellipse e;
    e.semiMajor = k * std::sqrt(std::max(0.0, mean + radius));
    e.semiMinor = k * std::sqrt(std::max(0.0, mean - radius));
    if (radius > 0.0) {
        double angle = 0.5 * std::atan2(2.0 * b, a - d);
        if (angle < 0.0)
            angle += units::kPi;
        e.orientation = angle >= units::kPi ? angle - units::kPi : angle;
    }
    return e;
}

ErrorEllipses errorEllipses(const Eigen::Matrix3d& nev, double inclination, double azimuth,
                            double k) {
    const Eigen::Matrix3d c = 0.5 * (nev + nev.transpose());
    const double sa = std::sin(azimuth), ca = std::cos(azimuth);
    const double si = std::sin(inclination), ci = std::cos(inclination);
    const Eigen::Vector3d along(ca, sa, 0.0);
    const Eigen::Vector3d down(0.0, 0.0, 1.0);
    const Eigen::Vector3d highSide(ci * ca, ci * sa, -si);
    const Eigen::Vector3d right(-sa, ca, 0.0);
    auto project = [&c](const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
        Eigen::Matrix<double, 3, 2> basis;
        basis.col(0) = u;
        basis.col(1) = v;
        return Eigen::Matrix2d(basis.transpose() * c * basis);
    };
    ErrorEllipses out;
    out.horizontal = ellipseOf(c.topLeftCorner<2, 2>(), k);
    out.vertical = ellipseOf(project(along, down), k);
    out.perpendicular = ellipseOf(project(highSide, right), k);
    return out;
}

}  // namespace apsida::core
