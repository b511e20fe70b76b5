#include "core/trajectory/MinimumCurvature.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/base/Units.h"

namespace apsida::core {

namespace {

/// The unit tangent (north, east, down) of a station's direction.
Eigen::Vector3d tangent(double inclination, double azimuth) {
    return {std::sin(inclination) * std::cos(azimuth), std::sin(inclination) * std::sin(azimuth),
            std::cos(inclination)};
}

/// The ratio factor RF = 2/β tan(β/2), its series below 1e-4 rad.
double ratioFactor(double beta) {
    if (beta < 1e-4)
        return 1.0 + beta * beta / 12.0;
    return 2.0 / beta * std::tan(beta / 2.0);
}

}  // namespace

double TrajectoryPoint::displacement() const {
    return std::hypot(north, east);
}

double TrajectoryPoint::displacementAzimuth() const {
    return units::wrapTwoPi(std::atan2(east, north));
}

double doglegAngle(const SurveyStation& a, const SurveyStation& b) {
    const double dInc = std::sin((b.inclination - a.inclination) / 2.0);
    const double dAz = std::sin((b.azimuth - a.azimuth) / 2.0);
    const double h = dInc * dInc + std::sin(a.inclination) * std::sin(b.inclination) * dAz * dAz;
    return 2.0 * std::asin(std::sqrt(std::clamp(h, 0.0, 1.0)));
}

Eigen::Vector3d minimumCurvatureStep(const SurveyStation& a, const SurveyStation& b) {
    const double dmd = b.measuredDepth - a.measuredDepth;
    const double rf = ratioFactor(doglegAngle(a, b));
    return dmd / 2.0 * rf * (tangent(a.inclination, a.azimuth) + tangent(b.inclination, b.azimuth));
}

Result<std::vector<TrajectoryPoint>> minimumCurvature(std::span<const SurveyStation> stations,
                                                      const std::optional<TieOn>& tieOn) {
    if (stations.empty())
        return Error{"no survey stations"};
    for (std::size_t i = 1; i < stations.size(); ++i) {
        if (!(stations[i].measuredDepth > stations[i - 1].measuredDepth))
            return Error{"measured depth does not increase at station " + std::to_string(i + 1)};
    }
    std::vector<TrajectoryPoint> out;
    out.reserve(stations.size());
    TrajectoryPoint first;
    first.station = stations.front();
    if (tieOn) {
        if (tieOn->measuredDepth > stations.front().measuredDepth + 1e-9)
            return Error{"the tie-on lies below the first station"};
        const SurveyStation tie{tieOn->measuredDepth,
                                tieOn->inclination.value_or(stations.front().inclination),
                                tieOn->azimuth.value_or(stations.front().azimuth)};
        const Eigen::Vector3d d = minimumCurvatureStep(tie, stations.front());
        first.north = tieOn->north + d.x();
        first.east = tieOn->east + d.y();
        first.verticalDepth = tieOn->verticalDepth + d.z();
        const double dmd = stations.front().measuredDepth - tie.measuredDepth;
        if (dmd > 0.0) {
            first.dogleg = doglegAngle(tie, stations.front());
            first.doglegSeverity = first.dogleg / dmd;
        }
    }
    out.push_back(first);
    for (std::size_t i = 1; i < stations.size(); ++i) {
        const TrajectoryPoint& prev = out.back();
        TrajectoryPoint p;
        p.station = stations[i];
        const Eigen::Vector3d d = minimumCurvatureStep(prev.station, p.station);
        p.north = prev.north + d.x();
        p.east = prev.east + d.y();
        p.verticalDepth = prev.verticalDepth + d.z();
        p.dogleg = doglegAngle(prev.station, p.station);
        p.doglegSeverity = p.dogleg / (p.station.measuredDepth - prev.station.measuredDepth);
        out.push_back(p);
    }
    return out;
}

TrajectoryPoint interpolateOnArc(const TrajectoryPoint& a, const TrajectoryPoint& b, double md) {
    const double length = b.station.measuredDepth - a.station.measuredDepth;
    const double u =
        length > 0.0 ? std::clamp((md - a.station.measuredDepth) / length, 0.0, 1.0) : 0.0;
    const Eigen::Vector3d t1 = tangent(a.station.inclination, a.station.azimuth);
    const Eigen::Vector3d t2 = tangent(b.station.inclination, b.station.azimuth);
    const double beta = doglegAngle(a.station, b.station);
    // The tangent turns at a constant rate in the plane of t1 and t2 (slerp).
    Eigen::Vector3d t;
    if (beta < 1e-9) {
        t = ((1.0 - u) * t1 + u * t2).normalized();
    } else {
        t = (std::sin((1.0 - u) * beta) * t1 + std::sin(u * beta) * t2) / std::sin(beta);
    }
    TrajectoryPoint p;
    p.station.measuredDepth = a.station.measuredDepth + u * length;
    p.station.inclination = std::acos(std::clamp(t.z(), -1.0, 1.0));
    p.station.azimuth = std::hypot(t.x(), t.y()) > 1e-12
                            ? units::wrapTwoPi(std::atan2(t.y(), t.x()))
                            : a.station.azimuth;
    const Eigen::Vector3d d = minimumCurvatureStep(a.station, p.station);
    p.north = a.north + d.x();
    p.east = a.east + d.y();
    p.verticalDepth = a.verticalDepth + d.z();
    p.dogleg = doglegAngle(a.station, p.station);
    p.doglegSeverity = u * length > 0.0 ? p.dogleg / (u * length) : 0.0;
    return p;
}

}  // namespace apsida::core
