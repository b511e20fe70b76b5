#include "core/station/AccelerometerFit.h"

#include <Eigen/Dense>
#include <cmath>
#include <string>

namespace apsida::core {

namespace {
enum Unknown : Eigen::Index { kA = 0, kC = 1, kBiasX = 2, kBiasY = 3, kUnknowns = 4 };
}

Result<AccelerometerFit> fitAccelerometers(std::span<const PositionMean> positions) {
    if (positions.size() < 3) {
        return Error{
            "the accelerometer fit needs at least three positions, got " +
                std::to_string(positions.size()),
            {MessageKind::AccelerometerPositionCount, {static_cast<double>(positions.size())}}};
    }
    const auto rows = static_cast<Eigen::Index>(2 * positions.size());
    Eigen::MatrixXd h = Eigen::MatrixXd::Zero(rows, kUnknowns);
    Eigen::VectorXd y(rows);
    double sumWeightZ = 0.0, sumZ = 0.0;
    for (std::size_t k = 0; k < positions.size(); ++k) {
        const PositionMean& p = positions[k];
        const Eigen::Vector3d& var = p.specificForceVariance;
        if (!(var.minCoeff() > 0.0) || !var.allFinite() || !p.specificForce.allFinite()) {
            return Error{
                "position " + std::to_string(k + 1) +
                    " has no usable accelerometer means or no positive variance",
                {MessageKind::PositionAccelerometerUnusable, {static_cast<double>(k + 1)}}};
        }
        const double d = p.frameAngle - positions.front().frameAngle;
        const double cd = std::cos(d), sd = std::sin(d);
        const double wx = 1.0 / std::sqrt(var.x()), wy = 1.0 / std::sqrt(var.y());
        const auto rx = static_cast<Eigen::Index>(2 * k), ry = rx + 1;
        h(rx, kA) = cd * wx;
        h(rx, kC) = sd * wx;
        h(rx, kBiasX) = wx;
        y(rx) = p.specificForce.x() * wx;
        h(ry, kA) = -sd * wy;
        h(ry, kC) = cd * wy;
        h(ry, kBiasY) = wy;
        y(ry) = p.specificForce.y() * wy;
        sumWeightZ += 1.0 / var.z();
        sumZ += p.specificForce.z() / var.z();
    }
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(h);
    if (qr.rank() < kUnknowns) {
        return Error{"the frame positions are not spread enough in angle to fit the accelerometers",
                     {MessageKind::AccelerometerSpreadTooSmall}};
    }
    const Eigen::Vector4d x = qr.solve(y);
    const Eigen::Matrix4d cov = (h.transpose() * h).ldlt().solve(Eigen::Matrix4d::Identity());

    AccelerometerFit fit;
    fit.specificForceFirst = Eigen::Vector3d(x(kA), x(kC), sumZ / sumWeightZ);
    fit.covariance.topLeftCorner<2, 2>() = cov.topLeftCorner<2, 2>();
    fit.covariance(2, 2) = 1.0 / sumWeightZ;
    fit.transverseBias = Eigen::Vector2d(x(kBiasX), x(kBiasY));
    // Residuals in g0 (unweighted) for the report.
    double sumSq = 0.0;
    for (std::size_t k = 0; k < positions.size(); ++k) {
        const PositionMean& p = positions[k];
        const double d = p.frameAngle - positions.front().frameAngle;
        const double mx = x(kA) * std::cos(d) + x(kC) * std::sin(d) + x(kBiasX);
        const double my = x(kC) * std::cos(d) - x(kA) * std::sin(d) + x(kBiasY);
        sumSq += (p.specificForce.x() - mx) * (p.specificForce.x() - mx) +
                 (p.specificForce.y() - my) * (p.specificForce.y() - my);
    }
    fit.residualRms = std::sqrt(sumSq / static_cast<double>(rows));
    return fit;
}

}  // namespace apsida::core
