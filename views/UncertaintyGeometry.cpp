#include "UncertaintyGeometry.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "core/uncertainty/ErrorEllipse.h"

namespace apsida::views {

double largestSemiMajor(const std::vector<core::TrajectoryPoint>& trajectory,
                        const std::vector<Eigen::Matrix3d>& covariance,
                        const std::vector<std::size_t>& points) {
    // The largest eigenvalue of the 3×3 covariance bounds every plane's: one number for all views.
    double largest = 0.0;
    for (std::size_t i : points) {
        if (i >= covariance.size() || i >= trajectory.size())
            continue;
        const Eigen::Matrix3d c = 0.5 * (covariance[i] + covariance[i].transpose());
        const Eigen::Matrix3d::Scalar lambda = c.eigenvalues().real().maxCoeff();
        largest = std::max(largest, core::kEllipseScale95 * std::sqrt(std::max(0.0, lambda)));
    }
    return largest;
}

double runExaggeration(const core::ProcessedRun& run) {
    if (run.positionCovariance.size() != run.trajectory.size() || run.trajectory.empty())
        return 1.0;
    Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
    for (const core::TrajectoryPoint& p : run.trajectory) {
        const Eigen::Vector3d w(p.east, p.north, -p.verticalDepth);
        lo = lo.cwiseMin(w);
        hi = hi.cwiseMax(w);
    }
    return core::ellipseDisplayScale(
        largestSemiMajor(run.trajectory, run.positionCovariance, ellipsePoints(run.run.survey)),
        (hi - lo).norm(), kViewEllipseShare);
}

std::vector<std::size_t> ellipsePoints(const std::vector<core::SurveyPoint>& survey,
                                       std::size_t maxContinuous) {
    std::vector<std::size_t> continuous, out;
    for (std::size_t i = 0; i < survey.size(); ++i)
        if (survey[i].source == core::SurveySource::Continuous)
            continuous.push_back(i);
    const std::size_t every =
        maxContinuous == 0
            ? continuous.size() + 1
            : std::max<std::size_t>(1, (continuous.size() + maxContinuous - 1) / maxContinuous);
    std::size_t seen = 0;
    for (std::size_t i = 0; i < survey.size(); ++i) {
        const bool station = survey[i].source == core::SurveySource::Station;
        const bool kept = station || (seen++ % every == 0);
        if (kept || i + 1 == survey.size())
            out.push_back(i);
    }
    return out;
}

Eigen::Matrix3d covarianceAt(const std::vector<Eigen::Matrix3d>& covariance, const DensePath& path,
                             std::size_t k) {
    if (covariance.empty() || k >= path.segment.size())
        return Eigen::Matrix3d::Zero();
    const std::size_t i = std::min(path.segment[k], covariance.size() - 1);
    if (i == 0)
        return covariance.front();
    const double f = path.fraction[k];
    return (1.0 - f) * covariance[i - 1] + f * covariance[i];
}

std::vector<std::array<double, 2>> planOutline(const core::TrajectoryPoint& point,
                                               const Eigen::Matrix3d& covariance, double k,
                                               int count) {
    // The outline's axes are north, east (the NEV block).
    std::vector<std::array<double, 2>> out;
    for (const Eigen::Vector2d& d :
         core::ellipseOutline(covariance.topLeftCorner<2, 2>(), k, count))
        out.push_back({point.east + d[1], point.north + d[0]});
    return out;
}

std::vector<std::array<double, 2>> sectionOutline(const core::TrajectoryPoint& point,
                                                  const Eigen::Matrix3d& covariance,
                                                  double sectionAzimuth, double k, int count) {
    const Eigen::Vector3d along(std::cos(sectionAzimuth), std::sin(sectionAzimuth), 0.0);
    const Eigen::Vector3d down(0.0, 0.0, 1.0);
    const double x = point.north * along[0] + point.east * along[1];
    std::vector<std::array<double, 2>> out;
    for (const Eigen::Vector2d& d :
         core::ellipseOutline(core::planeCovariance(covariance, along, down), k, count))
        out.push_back({x + d[0], -(point.verticalDepth + d[1])});
    return out;
}

std::vector<std::array<double, 3>> perpendicularRing(const core::TrajectoryPoint& point,
                                                     const Eigen::Matrix3d& covariance, double k,
                                                     int count) {
    const double inc = point.station.inclination, az = point.station.azimuth;
    const Eigen::Vector3d high = core::highSideNev(inc, az), right = core::rightSideNev(az);
    std::vector<std::array<double, 3>> out;
    for (const Eigen::Vector2d& d :
         core::ellipseOutline(core::planeCovariance(covariance, high, right), k, count)) {
        const Eigen::Vector3d nev = d[0] * high + d[1] * right;
        out.push_back({point.east + nev[1], point.north + nev[0], -(point.verticalDepth + nev[2])});
    }
    return out;
}

}  // namespace apsida::views
