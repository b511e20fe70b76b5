#include "SyntheticStation.h"

#include "core/base/Conventions.h"
#include "core/base/EarthModel.h"
#include "core/base/Units.h"

namespace apsida::test {

using namespace apsida::core;

std::vector<double> idealIncrements() {
    const double q = units::kPi / 2.0;
    return {0.0, q, 2.0 * q, 3.0 * q, 4.0 * q};
}

std::vector<double> equalTimes(std::size_t count, double dwell) {
    std::vector<double> t(count);
    for (std::size_t k = 0; k < count; ++k)
        t[k] = 100.0 + dwell * static_cast<double>(k);
    return t;
}

std::vector<PositionMean> makeStation(const StationTruth& truth,
                                      const std::vector<double>& increments,
                                      const std::vector<double>& times, const StationNoise& noise,
                                      std::mt19937_64& rng) {
    std::normal_distribution<double> gauss(0.0, 1.0);
    const EarthModel earth(truth.latitude);
    const double floor = 1e-30;
    std::vector<PositionMean> out;
    for (std::size_t k = 0; k < increments.size(); ++k) {
        const double psi = truth.toolface + increments[k];
        const Eigen::Matrix3d c = conventions::bodyToEnu(truth.azimuth, truth.inclination, psi);
        const Eigen::Vector3d force = conventions::specificForceBody(c, earth.gravityRatio());
        const double earthX =
            conventions::earthRateBody(c, EarthModel::earthRate(), truth.latitude).x();
        const double drift =
            truth.bias + truth.trend * (times[k] - times.front()) + truth.gSensitivity.dot(force);
        PositionMean p;
        p.frameAngle = truth.frameAngle + increments[k] + noise.frameSigma * gauss(rng);
        p.time = times[k];
        p.rate = (1.0 + truth.gyroScale) * (earthX + drift) + noise.rateSigma * gauss(rng);
        p.rateVariance = std::max(floor, noise.rateSigma * noise.rateSigma);
        for (int i = 0; i < 3; ++i) {
            p.specificForce(i) = (1.0 + truth.accelScale) * force(i) + truth.accelBias(i) +
                                 noise.accelSigma * gauss(rng);
        }
        p.specificForceVariance.setConstant(std::max(floor, noise.accelSigma * noise.accelSigma));
        p.samples = 400;
        out.push_back(p);
    }
    return out;
}

double trueHousingToolface(const StationTruth& truth) {
    return units::degToRad(conventions::tradeToolfaceDeg(
        conventions::housingToolface(truth.toolface, truth.frameAngle)));
}

double trueHousingHeading(const StationTruth& truth) {
    return units::degToRad(conventions::housingHeadingDeg(
        truth.azimuth, conventions::housingToolface(truth.toolface, truth.frameAngle)));
}

double angleDiff(double a, double b) {
    return units::wrapPi(a - b);
}

}  // namespace apsida::test
