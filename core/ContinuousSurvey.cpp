#include "ContinuousSurvey.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "SignalFilter.h"

namespace apsida::core {

namespace {

/// The inputs of the azimuth equation at one instant.
struct Inputs {
    double time, inclination, toolface, inclinationRate, rate;
};

Inputs mid(const Inputs& a, const Inputs& b) {
    return {0.5 * (a.time + b.time), 0.5 * (a.inclination + b.inclination),
            0.5 * (a.toolface + b.toolface), 0.5 * (a.inclinationRate + b.inclinationRate),
            0.5 * (a.rate + b.rate)};
}

/// The sensitivities of the azimuth to the errors the closure estimates, from the start of the
/// span. The azimuth error obeys δȦ = F δA + δb / (sin θ sin ψ), F = ∂Ȧ/∂A through the Earth-rate
/// term Ω·x(A, θ, ψ): an initial error does not stay constant (it decays for 0 < A < 180° with the
/// gyro on the high side, grows for 180° < A < 360°, at a rate Ω cos φ / tan θ), and a drift error
/// is propagated by the same dynamics. Φ(t, s) = exp ∫_s^t F is the transition.
struct Integrals {
    double h0 = 1.0;  ///< Φ(t, t0): the azimuth error from the initial azimuth error
    double w0 = 0.0;  ///< ∫ Φ(t, s) (1 − u) / (sin θ sin ψ) ds: from the drift error at the start
    double w1 = 0.0;  ///< ∫ Φ(t, s) u / (sin θ sin ψ) ds: from the drift error at the end
    double v = 0.0;  ///< ∫ Φ(t, s)² / (sin θ sin ψ)² ds: the random walk's, per unit density²
};

std::string format(const char* f, double a, double b = 0.0, double c = 0.0) {
    char buf[200];
    std::snprintf(buf, sizeof buf, f, a, b, c);
    return buf;
}

double medianStep(const std::vector<double>& t, std::size_t begin, std::size_t end) {
    std::vector<double> steps;
    for (std::size_t i = begin + 1; i < end; i += std::max<std::size_t>(1, (end - begin) / 1000))
        steps.push_back(t[i] - t[i - 1]);
    if (steps.empty())
        return 0.0;
    std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2),
                     steps.end());
    return steps[steps.size() / 2];
}

}  // namespace

bool isHeldSpan(const RawSamples& s, const SampleSpan& span, const ContinuousSettings& cfg) {
    if (span.end <= span.begin + 2)
        return false;
    const double length = std::abs(s.depth[span.end - 1] - s.depth[span.begin]);
    if (!(length >= cfg.minimumLength))
        return false;
    std::vector<double> psi, housing;
    std::size_t held = 0, usable = 0;
    const std::size_t stride = std::max<std::size_t>(1, (span.end - span.begin) / 20000);
    for (std::size_t i = span.begin; i < span.end; i += stride) {
        if (!std::isfinite(s.accelX[i]) || !std::isfinite(s.accelY[i]))
            continue;
        const double p = std::atan2(s.accelX[i], s.accelY[i]);
        ++usable;
        held += std::abs(std::sin(p)) >= cfg.heldSinToolface ? 1 : 0;
        psi.push_back(p);
        if (i < s.frameAngle.size() && std::isfinite(s.frameAngle[i]))
            housing.push_back(p - s.frameAngle[i]);
    }
    if (usable == 0 || static_cast<double>(held) < cfg.heldShare * static_cast<double>(usable))
        return false;
    auto spread = [](std::vector<double>& v) {  // 5…95 % of the unwrapped angles
        unwrapAngles(v);
        std::sort(v.begin(), v.end());
        return v[v.size() - 1 - v.size() / 20] - v[v.size() / 20];
    };
    const double psiSpread = spread(psi);
    if (!(psiSpread <= cfg.heldSpread))
        return false;
    const double housingSpread = housing.empty() ? 0.0 : spread(housing);
    return !(housingSpread > cfg.heldHousingTurn && psiSpread > 0.5 * housingSpread);
}

Result<ContinuousResult> solveContinuous(const RawSamples& s, const SampleSpan& span,
                                         const StationFix& start,
                                         const std::optional<StationFix>& end,
                                         const EarthModel& earth, const GyroCalibration& gyro,
                                         const ContinuousSettings& cfg) {
    if (!(cfg.filterWindow >= 0.0) || !(cfg.rateSpan > 0.0) || !(cfg.outputStep > 0.0))
        return Error{"continuous settings out of range"};
    if (span.end > s.size() || span.end < span.begin + 3)
        return Error{"the span in motion is too short to integrate"};
    const double dt = medianStep(s.time, span.begin, span.end);
    if (!(dt > 0.0))
        return Error{"no time step in the span"};

    // Work on the span with a margin on each side, so that the filters have no edge inside it.
    const auto margin = static_cast<std::size_t>(std::ceil((cfg.filterWindow + cfg.rateSpan) / dt));
    const std::size_t lo = span.begin > margin ? span.begin - margin : 0;
    const std::size_t hi = std::min(s.size(), span.end + margin);
    const std::size_t n = hi - lo;
    auto slice = [&](const std::vector<double>& v) {
        return std::vector<double>(v.begin() + static_cast<std::ptrdiff_t>(lo),
                                   v.begin() + static_cast<std::ptrdiff_t>(hi));
    };
    std::vector<double> nx = slice(s.accelX), ny = slice(s.accelY), nz = slice(s.accelZ);
    std::vector<double> rate = slice(s.gyroRate), depth = slice(s.depth);
    ContinuousResult out;
    out.span = span;
    for (std::vector<double>* v : {&nx, &ny, &nz, &rate})
        out.filledSamples += fillGaps(*v);
    fillGaps(depth);
    if (!std::isfinite(rate.front()) || !std::isfinite(nx.front()) || !std::isfinite(depth.front()))
        return Error{"no usable gyro, accelerometer or depth sample in the span"};
    for (std::size_t k = 0; k < n; ++k) {  // the start station's fitted transverse biases
        nx[k] -= start.accelBiasX;
        ny[k] -= start.accelBiasY;
    }

    const auto window = static_cast<std::size_t>(std::lround(cfg.filterWindow / dt));
    const auto half =
        std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(0.5 * cfg.rateSpan / dt)));
    // The path's tangential acceleration m̈d (the smoothed depth's second difference over the rate
    // span) taken out of the axial specific force: z points up-hole (t = −z), so a probe speeding
    // up down-hole reads n_z = cos θ − m̈d/g0. Left in, a 5 s speed ramp at 1 m/s tilts θ by up
    // to 0.16° at 5° inclination, and since a span begins and ends a few cm into its ramps, the
    // tilt at either end stays in the azimuth as δθ cos ψ / sin θ: 0.08° rms on the paper's well.
    {
        const std::vector<double> d = smoothZeroPhase(depth, window);
        for (std::size_t k = 0; k < n; ++k) {
            const std::size_t a = k >= half ? k - half : 0, b = std::min(n - 1, k + half);
            const double ta = s.time[lo + a], tk = s.time[lo + k], tb = s.time[lo + b];
            if (!(tb > tk && tk > ta))
                continue;
            const double acc =
                2.0 * ((d[b] - d[k]) / (tb - tk) - (d[k] - d[a]) / (tk - ta)) / (tb - ta);
            nz[k] += acc / units::kStandardGravity;
        }
    }

    // θ and ψ per sample, then smoothed (the angles, never the turning components: §6).
    std::vector<double> theta(n), psi(n);
    for (std::size_t i = 0; i < n; ++i) {
        theta[i] = std::atan2(std::hypot(nx[i], ny[i]), nz[i]);
        psi[i] = std::atan2(nx[i], ny[i]);
    }
    unwrapAngles(psi);
    theta = smoothZeroPhase(theta, window);
    psi = smoothZeroPhase(psi, window);
    const double scale = 1.0 + gyro.scaleFactor;
    auto inputs = [&](std::size_t k) {  // k indexes the slice
        const std::size_t a = k >= half ? k - half : 0, b = std::min(n - 1, k + half);
        const double tk = s.time[lo + k];
        const double thetaRate = (theta[b] - theta[a]) / (s.time[lo + b] - s.time[lo + a]);
        const double w =
            rate[k] / scale - gyro.gSensitivity.dot(Eigen::Vector3d(nx[k], ny[k], nz[k]));
        return Inputs{tk, theta[k], psi[k], thetaRate, w};
    };

    const double omega = EarthModel::earthRate();
    const double cphi = std::cos(earth.latitude()), sphi = std::sin(earth.latitude());
    const double tStart = start.time, tEnd = end ? end->time : start.time;
    auto unit = [&](double t) {
        return end && tEnd > tStart ? std::clamp((t - tStart) / (tEnd - tStart), 0.0, 1.0) : 0.0;
    };
    auto drift = [&](double t) {
        const double u = unit(t);
        return end ? (1.0 - u) * start.drift + u * end->drift : start.drift;
    };
    auto singular = [&](const Inputs& in) {
        return in.inclination < cfg.minimumInclination ||
               std::abs(std::sin(in.toolface)) < cfg.minimumSinToolface;
    };
    // Ȧ = (θ̇ cos ψ + Ω·x(A, θ, ψ) − (ω − Δω)) / (sin θ sin ψ)   (conventions §6)
    auto azimuthRate = [&](const Inputs& in, double a) {
        const double sT = std::sin(in.inclination), cT = std::cos(in.inclination);
        const double sP = std::sin(in.toolface), cP = std::cos(in.toolface);
        const double earthX =
            omega * (-cphi * std::sin(a) * cP + (cphi * cT * std::cos(a) + sphi * sT) * sP);
        return (in.inclinationRate * cP + earthX - (in.rate - drift(in.time))) / (sT * sP);
    };
    auto weight = [](const Inputs& in) {
        return 1.0 / (std::sin(in.inclination) * std::sin(in.toolface));
    };
    // F = ∂Ȧ/∂A: the Earth-rate term's dependence on the azimuth.
    auto slope = [&](const Inputs& in, double a) {
        const double sT = std::sin(in.inclination), cT = std::cos(in.inclination);
        const double sP = std::sin(in.toolface), cP = std::cos(in.toolface);
        return -omega * cphi * (std::cos(a) * cP + cT * std::sin(a) * sP) / (sT * sP);
    };

    // Integrate by RK4 from sample to sample, the inputs linear in between.
    const double sign = depth[span.end - 1 - lo] >= depth[span.begin - lo] ? 1.0 : -1.0;
    out.downward = sign > 0.0;
    double target =
        sign * (std::floor(sign * depth[span.begin - lo] / cfg.outputStep) + 1.0) * cfg.outputStep;
    double azimuth = start.azimuth;
    Integrals acc;
    bool inSingular = false;
    double singularFrom = 0.0;
    struct Raw {
        ContinuousPoint point;
        Integrals at;
    };
    std::vector<Raw> raw;
    Inputs a = inputs(span.begin - lo);
    for (std::size_t k = span.begin - lo; k + 1 < span.end - lo; ++k) {
        const Inputs b = inputs(k + 1);
        const double h = b.time - a.time;
        const bool hold = singular(a) || singular(b);
        double next = azimuth;
        Integrals step = acc;
        if (hold) {
            out.singularSeconds += h;
            if (!inSingular)
                singularFrom = depth[k];
        } else {
            const Inputs m = mid(a, b);
            const double k1 = azimuthRate(a, azimuth);
            const double k2 = azimuthRate(m, azimuth + 0.5 * h * k1);
            const double k3 = azimuthRate(m, azimuth + 0.5 * h * k2);
            const double k4 = azimuthRate(b, azimuth + h * k3);
            next = azimuth + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
            // The sensitivities over the step: s' = F s + g, F averaged over the step (exact
            // transition φ for it), the forcing g by the trapezoid.
            const double wa = weight(a), wb = weight(b);
            const double phi = std::exp(0.5 * h * (slope(a, azimuth) + slope(b, next)));
            step.h0 = phi * acc.h0;
            step.w0 = phi * acc.w0 +
                      0.5 * h * (phi * (1.0 - unit(a.time)) * wa + (1.0 - unit(b.time)) * wb);
            step.w1 = phi * acc.w1 + 0.5 * h * (phi * unit(a.time) * wa + unit(b.time) * wb);
            step.v = phi * phi * acc.v + 0.5 * h * (phi * phi * wa * wa + wb * wb);
        }
        if (hold != inSingular) {
            if (!hold)
                out.flags.push_back(
                    format("singular (inclination or frame toolface) from %.1f m "
                           "to %.1f m: azimuth held, not integrated",
                           singularFrom, depth[k]));
            inSingular = hold;
        }
        // Output points where the depth crosses a multiple of the step.
        while (sign * (depth[k + 1] - target) >= 0.0 && sign * (target - depth[k]) > 0.0) {
            const double f = (target - depth[k]) / (depth[k + 1] - depth[k]);
            Raw r;
            r.point.time = a.time + f * h;
            r.point.measuredDepth = target;
            r.point.inclination = a.inclination + f * (b.inclination - a.inclination);
            r.point.frameToolface = units::wrapTwoPi(a.toolface + f * (b.toolface - a.toolface));
            r.point.azimuthOpen = azimuth + f * (next - azimuth);
            r.point.bridged = hold;
            r.at = {acc.h0 + f * (step.h0 - acc.h0), acc.w0 + f * (step.w0 - acc.w0),
                    acc.w1 + f * (step.w1 - acc.w1), acc.v + f * (step.v - acc.v)};
            raw.push_back(r);
            target += sign * cfg.outputStep;
        }
        azimuth = next;
        acc = step;
        a = b;
    }
    if (inSingular)
        out.flags.push_back(
            format("singular from %.1f m to the end of the span at %.1f m: azimuth "
                   "held, not integrated",
                   singularFrom, depth[span.end - 1 - lo]));

    // Closure: the errors x = (initial azimuth, drift at the start, drift at the end) from the
    // misfit at the closing station, by the least-squares update of their prior covariance.
    const double noise2 = start.noiseDensity * start.noiseDensity;
    Eigen::Vector3d xhat = Eigen::Vector3d::Zero();
    Eigen::Matrix3d p = Eigen::Vector3d(start.azimuthSigma * start.azimuthSigma,
                                        start.driftSigma * start.driftSigma,
                                        end ? end->driftSigma * end->driftSigma : 0.0)
                            .asDiagonal();
    if (end) {
        const Eigen::Vector3d hT(acc.h0, acc.w0, acc.w1);
        const double r = end->azimuthSigma * end->azimuthSigma + noise2 * acc.v;
        const double sInnov = hT.dot(p * hT) + r;
        const double misfit = units::wrapPi(azimuth - end->azimuth);
        const Eigen::Vector3d gain = p * hT / sInnov;
        xhat = gain * misfit;
        p -= gain * hT.transpose() * p;
        out.closure = {true, misfit, std::sqrt(sInnov), xhat(0), xhat(1), xhat(2)};
        if (std::abs(misfit) > 3.0 * std::sqrt(sInnov))
            out.flags.push_back(format("closure misfit %.3f deg is beyond 3 sigma (%.3f deg)",
                                       units::radToDeg(misfit),
                                       units::radToDeg(std::sqrt(sInnov))));
    }
    out.startAzimuth = {units::wrapTwoPi(start.azimuth - xhat(0)),
                        std::sqrt(std::max(0.0, p(0, 0)))};
    const Eigen::Vector3d hEnd(acc.h0, acc.w0, acc.w1);
    out.endAzimuth = {units::wrapTwoPi(azimuth - hEnd.dot(xhat)),
                      std::sqrt(std::max(0.0, hEnd.dot(p * hEnd)) + noise2 * acc.v)};
    for (const Raw& r : raw) {
        ContinuousPoint pt = r.point;
        const Eigen::Vector3d h(r.at.h0, r.at.w0, r.at.w1);
        pt.azimuth = units::wrapTwoPi(pt.azimuthOpen - h.dot(xhat));
        pt.azimuthOpen = units::wrapTwoPi(pt.azimuthOpen);
        pt.azimuthSigma = std::sqrt(std::max(0.0, h.dot(p * h)) + noise2 * r.at.v);
        out.points.push_back(pt);
    }
    return out;
}

}  // namespace apsida::core
