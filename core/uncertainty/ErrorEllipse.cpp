#include "core/uncertainty/ErrorEllipse.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/base/Units.h"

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

Eigen::Matrix2d planeCovariance(const Eigen::Matrix3d& nev, const Eigen::Vector3d& u,
                                const Eigen::Vector3d& v) {
    const Eigen::Matrix3d c = 0.5 * (nev + nev.transpose());
    Eigen::Matrix<double, 3, 2> basis;
    basis.col(0) = u;
    basis.col(1) = v;
    const Eigen::Matrix2d p = basis.transpose() * c * basis;
    return 0.5 * (p + p.transpose());
}

Eigen::Vector3d highSideNev(double inclination, double azimuth) {
    const double ci = std::cos(inclination);
    return {ci * std::cos(azimuth), ci * std::sin(azimuth), -std::sin(inclination)};
}

Eigen::Vector3d rightSideNev(double azimuth) {
    return {-std::sin(azimuth), std::cos(azimuth), 0.0};
}

std::vector<Eigen::Vector2d> ellipseOutline(const Eigen::Matrix2d& covariance, double k,
                                            int count) {
    // Symmetric square root of a 2×2 PSD matrix: (C + √det·I) / √(tr C + 2√det).
    const Eigen::Matrix2d c = 0.5 * (covariance + covariance.transpose());
    const double det = std::max(0.0, c(0, 0) * c(1, 1) - c(0, 1) * c(1, 0));
    const double s = std::sqrt(det);
    const double t = std::sqrt(std::max(0.0, c.trace() + 2.0 * s));
    Eigen::Matrix2d root = Eigen::Matrix2d::Zero();
    if (t > 0.0)
        root = (c + s * Eigen::Matrix2d::Identity()) / t;
    std::vector<Eigen::Vector2d> out;
    out.reserve(static_cast<std::size_t>(std::max(count, 0)));
    for (int j = 0; j < count; ++j) {
        const double psi = 2.0 * units::kPi * j / count;
        out.emplace_back(k * root * Eigen::Vector2d(std::cos(psi), std::sin(psi)));
    }
    return out;
}

PointAccuracy pointAccuracy(const Eigen::Matrix3d& nev, double inclination, double azimuth) {
    const Eigen::Matrix3d c = 0.5 * (nev + nev.transpose());
    PointAccuracy a;
    a.horizontal = ellipseOf(c.topLeftCorner<2, 2>(), kEllipseScale95);
    a.orientationDefined =
        a.horizontal.semiMajor - a.horizontal.semiMinor > 1e-6 * a.horizontal.semiMajor + 1e-9;
    const Eigen::Matrix2d p =
        planeCovariance(c, highSideNev(inclination, azimuth), rightSideNev(azimuth));
    a.highSide = kEllipseScale95 * std::sqrt(std::max(0.0, p(0, 0)));
    a.lateral = kEllipseScale95 * std::sqrt(std::max(0.0, p(1, 1)));
    a.sigmaVertical = std::sqrt(std::max(0.0, c(2, 2)));
    a.vertical95 = kNormalScale95 * a.sigmaVertical;
    return a;
}

double ellipseDisplayScale(double largestSemiMajor, double extent, double share) {
    if (!(largestSemiMajor > 0.0) || !(extent > 0.0) || !(share > 0.0))
        return 1.0;
    const double limit = share * extent / largestSemiMajor * (1.0 + 1e-12);
    double best = 1.0;
    for (double decade = 1.0; decade <= limit; decade *= 10.0)
        for (double m : {1.0, 2.0, 5.0})
            if (m * decade <= limit)
                best = m * decade;
    return best;
}

}  // namespace apsida::core
