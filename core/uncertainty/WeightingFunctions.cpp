#include "core/uncertainty/WeightingFunctions.h"

#include <cmath>
#include <sstream>
#include <string>

#include "core/base/EarthModel.h"

namespace apsida::core {
namespace {

constexpr double kCosineLimit = 1e-9;

Error cannotEvaluate(WeightingFunction function, const WeightContext& c, const std::string& why) {
    std::ostringstream s;
    s << weightingFunctionName(function) << " cannot be evaluated at MD " << c.station.measuredDepth
      << " m (inclination " << units::radToDeg(c.station.inclination) << " deg): " << why;
    return Error{s.str()};
}

Weight inclinationWeight(double v) {
    Weight w;
    w.dia = Eigen::Vector3d(0.0, v, 0.0);
    return w;
}

Weight azimuthWeight(double v) {
    Weight w;
    w.dia = Eigen::Vector3d(0.0, 0.0, v);
    return w;
}

/// The extended-misalignment factor max(1, √(10 m / ΔMD)); 1 at the first station, which ends no
/// course.
double extendedFactor(const WeightContext& c) {
    if (!c.previous)
        return 1.0;
    const double course = c.station.measuredDepth - c.previous->measuredDepth;
    return std::max(1.0, std::sqrt(10.0 / course));
}

/// XYM3 / XYM4 with the factor f, and their substitutes at a vertical station (ISCWSA Rev 4).
Weight misalignment34(bool three, double f, const WeightContext& c) {
    const double inc = c.station.inclination;
    const double az = c.station.azimuth;
    const double sinI = std::sin(inc);
    const double absCos = std::abs(std::cos(inc));
    Weight w;
    if (std::abs(sinI) < kVerticalSine) {
        w.singularNev = three ? Eigen::Vector3d(f, 0.0, 0.0) : Eigen::Vector3d(0.0, f, 0.0);
        return w;
    }
    if (three)
        w.dia = Eigen::Vector3d(0.0, absCos * std::cos(az), -absCos * std::sin(az) / sinI) * f;
    else
        w.dia = Eigen::Vector3d(0.0, absCos * std::sin(az), absCos * std::cos(az) / sinI) * f;
    return w;
}

}  // namespace

Result<Weight> evaluateWeight(WeightingFunction function, const WeightContext& c) {
    using F = WeightingFunction;
    const double inc = c.station.inclination;
    const double az = c.station.azimuth;
    const double sinI = std::sin(inc);
    const double cosI = std::cos(inc);
    const double sinA = std::sin(az);
    const double cosA = std::cos(az);
    const double g = c.tool.gravity;
    const double cosLat = std::cos(c.latitude);
    const double horizontalRate = EarthModel::earthRate() * cosLat;  // Ωh [rad/s]
    // The canted XY accelerometers of SPE 90408 model 4: the tool turns over above 90° (k = −1).
    const double k = inc <= units::kPi / 2.0 ? 1.0 : -1.0;
    const double cantedCos = std::cos(inc - k * c.tool.accelerometerCant);
    const double cantedTan = std::tan(inc - k * c.tool.accelerometerCant);

    const auto needCos = [&](double v, const char* what) -> std::optional<Error> {
        if (std::abs(v) < kCosineLimit)
            return cannotEvaluate(function, c, std::string(what) + " is zero");
        return std::nullopt;
    };
    if (std::abs(cosLat) < kCosineLimit)
        return cannotEvaluate(function, c, "cos(latitude) is zero");

    switch (function) {
        case F::DepthReference: {
            Weight w;
            w.dia = Eigen::Vector3d(1.0, 0.0, 0.0);
            return w;
        }
        case F::DepthScale: {
            Weight w;
            w.dia = Eigen::Vector3d(c.station.measuredDepth, 0.0, 0.0);
            return w;
        }
        case F::DepthStretch: {
            Weight w;
            w.dia = Eigen::Vector3d(c.station.measuredDepth * c.station.verticalDepth, 0.0, 0.0);
            return w;
        }
        case F::Xym1:
            return inclinationWeight(std::abs(sinI));
        case F::Xym2:
            return azimuthWeight(-1.0);
        case F::Xym3:
            return misalignment34(true, 1.0, c);
        case F::Xym4:
            return misalignment34(false, 1.0, c);
        case F::Xym3E:
            return misalignment34(true, extendedFactor(c), c);
        case F::Xym4E:
            return misalignment34(false, extendedFactor(c), c);
        case F::Sag:
            return inclinationWeight(sinI);
        case F::SagE:
            return inclinationWeight(std::pow(std::max(0.0, sinI), 0.25));
        case F::XclAzimuth:
        case F::XclHighside: {
            Weight w;
            w.courseNev = Eigen::Vector3d::Zero();
            if (!c.previous)
                return w;  // the first station ends no course
            const WeightStation& p = *c.previous;
            const double course = c.station.measuredDepth - p.measuredDepth;
            const double floor = c.tool.xclTortuosity * course;
            if (function == F::XclAzimuth) {
                // Azimuth change across the course, as a lateral angle; undefined from a vertical
                // station, where only the tortuosity floor remains.
                const bool vertical = std::abs(std::sin(p.inclination)) < kVerticalSine ||
                                      std::abs(sinI) < kVerticalSine;
                const double turn = vertical ? 0.0 : std::abs(sinI * units::wrapPi(az - p.azimuth));
                *w.courseNev = Eigen::Vector3d(-sinA, cosA, 0.0) * course * std::max(turn, floor);
            } else {
                const double build = std::abs(inc - p.inclination);
                *w.courseNev = Eigen::Vector3d(cosI * cosA, cosI * sinA, -sinI) * course *
                               std::max(build, floor);
            }
            return w;
        }
        case F::AxyBias:
            if (auto e = needCos(cantedCos, "cos(I - k cant)"))
                return *e;
            return inclinationWeight(1.0 / (g * cantedCos));
        case F::AxyScale:
            if (auto e = needCos(cantedCos, "cos(I - k cant)"))
                return *e;
            return inclinationWeight(cantedTan);
        case F::AxyMisalignment:
        case F::AxyzMisalignment:
            return inclinationWeight(1.0);
        case F::AxyGravityBias:
            if (auto e = needCos(cantedCos, "cos(I - k cant)"))
                return *e;
            return inclinationWeight(cantedTan / g);
        case F::AxyzXyBias:
            return inclinationWeight(cosI / g);
        case F::AxyzZBias:
            return inclinationWeight(sinI / g);
        case F::AxyzScale:
            return inclinationWeight(1.3 * sinI * cosI);
        case F::GxyB1:
            if (auto e = needCos(cosI, "cos I"))
                return *e;
            return azimuthWeight(sinA / (horizontalRate * cosI));
        case F::GxyB2:
            return azimuthWeight(cosA / horizontalRate);
        case F::GxyRandomNoise:
        case F::GxyRandomNoiseRaw: {
            if (auto e = needCos(cosI, "cos I"))
                return *e;
            const double nrf = function == F::GxyRandomNoise ? c.tool.noiseReductionFactor : 1.0;
            return azimuthWeight(nrf * std::sqrt(1.0 - cosA * cosA * sinI * sinI) /
                                 (horizontalRate * cosI));
        }
        case F::GxyG1:
            return azimuthWeight(cosA * sinI / horizontalRate);
        case F::GxyG2:
            return azimuthWeight(cosA * cosI / horizontalRate);
        case F::GxyG3:
            return azimuthWeight(sinA / horizontalRate);
        case F::GxyG4:
            if (auto e = needCos(cosI, "cos I"))
                return *e;
            return azimuthWeight(sinA * sinI / cosI / horizontalRate);
        case F::GxyScale:
            if (auto e = needCos(cosI, "cos I"))
                return *e;
            return azimuthWeight(std::tan(c.latitude) * sinA * sinI / cosI);
        case F::GxyMisalignment:
            if (auto e = needCos(cosI, "cos I"))
                return *e;
            return azimuthWeight(1.0 / (cosLat * cosI));
        case F::GxyzXyB1:
            return azimuthWeight(sinA * cosI / horizontalRate);
        case F::GxyzXyB2:
            return azimuthWeight(cosA / horizontalRate);
        case F::GxyzXyRandomNoise:
            return azimuthWeight(std::sqrt(1.0 - sinA * sinA * sinI * sinI) / horizontalRate);
        case F::GxyzXyG1:
            return azimuthWeight(cosA * sinI / horizontalRate);
        case F::GxyzXyG2:
            return azimuthWeight(cosA * cosI / horizontalRate);
        case F::GxyzXyG3:
            return azimuthWeight(sinA * cosI * cosI / horizontalRate);
        case F::GxyzXyG4:
            return azimuthWeight(sinA * sinI * cosI / horizontalRate);
        case F::GxyzZB:
        case F::GxyzZRandomNoise:
            return azimuthWeight(sinA * sinI / horizontalRate);
        case F::GxyzZG1:
            return azimuthWeight(sinA * sinI * sinI / horizontalRate);
        case F::GxyzZG2:
            return azimuthWeight(sinA * cosI * sinI / horizontalRate);
        case F::GxyzScale:
            return azimuthWeight(std::tan(c.latitude) * sinA * sinI * cosI);
        case F::GxyzMisalignment:
            return azimuthWeight(1.0 / cosLat);
        case F::ExternalReference:
            return azimuthWeight(1.0);
        case F::GxyDrift:
        case F::GxyRandomWalk:
        case F::GzDrift:
        case F::GzRandomWalk:
        case F::GxyzDrift:
        case F::GxyzRandomWalk:
            return cannotEvaluate(function, c,
                                  "a continuous-mode recurrence, not a pointwise weight");
    }
    return cannotEvaluate(function, c, "unknown weighting function");
}

Result<double> recurrenceStep(WeightingFunction function, double state, const WeightContext& c) {
    using F = WeightingFunction;
    if (!isRecurrence(function))
        return cannotEvaluate(function, c, "not a continuous-mode recurrence");
    if (!c.tool.runningSpeed || !(*c.tool.runningSpeed > 0.0))
        return cannotEvaluate(function, c, "the model gives no running speed");
    if (!c.previous)
        return state;  // the survey starts here: no course run yet
    const double time =
        (c.station.measuredDepth - c.previous->measuredDepth) / *c.tool.runningSpeed;
    const double meanInc = 0.5 * (c.station.inclination + c.previous->inclination);
    double factor = 1.0;  // the gyro's sensitivity to azimuth at the mean inclination
    if (function == F::GxyDrift || function == F::GxyRandomWalk)
        factor = std::sin(meanInc);
    else if (function == F::GzDrift || function == F::GzRandomWalk)
        factor = std::cos(meanInc);
    if (std::abs(factor) < kCosineLimit)
        return cannotEvaluate(function, c,
                              function == F::GzDrift || function == F::GzRandomWalk
                                  ? "cos of the mean inclination is zero"
                                  : "sin of the mean inclination is zero");
    if (function == F::GxyDrift || function == F::GzDrift || function == F::GxyzDrift)
        return state + time / factor;
    return std::sqrt(state * state + time / (factor * factor));
}

}  // namespace apsida::core
