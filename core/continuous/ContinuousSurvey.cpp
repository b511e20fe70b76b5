#include "core/continuous/ContinuousSurvey.h"

#include <Eigen/Dense>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <system_error>
#include <thread>

#include "core/base/SignalFilter.h"
#include "core/continuous/SmallAngle.h"

namespace apsida::core {

namespace {

/// The inputs of the azimuth equation at one instant (and of the tool terms' kernels).
struct Inputs {
    double time, inclination, toolface, inclinationRate, rate;
    double toolfaceRate = 0.0, temperature = 0.0;
};

/// e^x for the tiny exponents of the per-step transition (|x| ≤ 10⁻³: the series to x⁴).
double expSmall(double x) {
    if (!(std::abs(x) <= 1e-3))
        return std::exp(x);
    constexpr double kThird = 1.0 / 3.0;
    return 1.0 + x * (1.0 + x * 0.5 * (1.0 + x * kThird * (1.0 + x * 0.25)));
}

/// sin and cos of the inclination and of the frame toolface of one Inputs.
struct Trig {
    double sT, cT, sP, cP;
};

Trig trigOf(const Inputs& in) {
    return {std::sin(in.inclination), std::cos(in.inclination), std::sin(in.toolface),
            std::cos(in.toolface)};
}

Inputs mid(const Inputs& a, const Inputs& b) {
    return {0.5 * (a.time + b.time),
            0.5 * (a.inclination + b.inclination),
            0.5 * (a.toolface + b.toolface),
            0.5 * (a.inclinationRate + b.inclinationRate),
            0.5 * (a.rate + b.rate),
            0.5 * (a.toolfaceRate + b.toolfaceRate),
            0.5 * (a.temperature + b.temperature)};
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
    /// ∫ Φ(t, s) f_j(s) ds: from each tool term per unit of it, f_j its forcing of δȦ.
    std::array<double, kContinuousToolTerms> s{};
};

/// From this many samples of a slice on, its per-sample stages run on a second thread.
constexpr std::size_t kThreadedSamples = 50000;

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

GyroDataSheet ContinuousSettings::zeroGyroErrors() {
    GyroDataSheet g;
    g.angleRandomWalk = g.biasSigma = g.trendSigma = g.instabilitySigma = 0.0;
    g.temperatureCoefficient = g.gSensitivitySigma = g.scaleFactorSigma = 0.0;
    g.misalignmentYSigma = g.misalignmentZSigma = 0.0;
    return g;
}

std::array<double, kContinuousToolTerms> continuousToolSigmas(const GyroDataSheet& g,
                                                              double latitudeSigma) {
    std::array<double, kContinuousToolTerms> out{};
    out[kTermScale] = g.scaleFactorSigma;
    out[kTermLatitude] = latitudeSigma;
    out[kTermMisalignmentY] = g.misalignmentYSigma;
    out[kTermMisalignmentZ] = g.misalignmentZSigma;
    out[kTermGSensitivityX] = g.gSensitivitySigma;
    out[kTermGSensitivityY] = g.gSensitivitySigma;
    out[kTermGSensitivityZ] = g.gSensitivitySigma;
    out[kTermTemperature] = g.temperatureCoefficient;
    return out;
}

bool isHeldSpan(const RawSamples& s, const SampleSpan& span, const ContinuousSettings& cfg) {
    if (span.end <= span.begin + 2)
        return false;
    const double length = std::abs(s.depth[span.end - 1] - s.depth[span.begin]);
    if (!(length >= cfg.minimumLength))
        return false;
    std::vector<double> psi, housing, frame;
    std::size_t held = 0, usable = 0;
    const std::size_t stride = std::max<std::size_t>(1, (span.end - span.begin) / 20000);
    for (std::size_t i = span.begin; i < span.end; i += stride) {
        if (!std::isfinite(s.accelX[i]) || !std::isfinite(s.accelY[i]))
            continue;
        const double p = std::atan2(s.accelX[i], s.accelY[i]);
        ++usable;
        held += std::abs(std::sin(p)) >= cfg.heldSinToolface ? 1 : 0;
        psi.push_back(p);
        if (i < s.frameAngle.size() && std::isfinite(s.frameAngle[i])) {
            housing.push_back(p - s.frameAngle[i]);
            frame.push_back(s.frameAngle[i]);
        }
    }
    if (usable == 0 || static_cast<double>(held) < cfg.heldShare * static_cast<double>(usable))
        return false;
    auto spread = [](std::vector<double>& v) {  // 5…95 % of the unwrapped angles
        unwrapAngles(v);
        // The two order statistics a sort would put there, without sorting the rest (issue 17).
        const auto hi = v.begin() + static_cast<std::ptrdiff_t>(v.size() - 1 - v.size() / 20);
        const auto lo = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 20);
        std::nth_element(v.begin(), hi, v.end());
        std::nth_element(v.begin(), lo, hi);  // everything before hi is ≤ *hi
        return *hi - *lo;
    };
    const double psiSpread = spread(psi);
    if (!(psiSpread <= cfg.heldSpread))
        return false;
    if (housing.empty())
        return true;
    // The motor parries the housing's twist: F turns with it, by about as much (the hold error
    // aside). Locked to the housing, F stays put while ψ follows the housing. (Comparing ψ's
    // spread with the housing's instead refused a held span whenever the housing turned little
    // more than heldHousingTurn: ψ's hold error and its noise at low inclination, 5–18° for a
    // ±3…±10° hold, then exceed half the turn.)
    const double housingSpread = spread(housing);
    return !(housingSpread > cfg.heldHousingTurn && spread(frame) < 0.5 * housingSpread);
}

Result<ContinuousResult> solveContinuous(const RawSamples& s, const SampleSpan& span,
                                         const StationFix& start,
                                         const std::optional<StationFix>& end,
                                         const EarthModel& earth, const GyroCalibration& gyro,
                                         const ContinuousSettings& cfg) {
    if (!(cfg.filterWindow >= 0.0) || !(cfg.rateSpan > 0.0) || !(cfg.outputStep > 0.0))
        return Error{"continuous settings out of range", {MessageKind::SpanSettingsOutOfRange}};
    if (span.end > s.size() || span.end < span.begin + 3)
        return Error{"the span in motion is too short to integrate", {MessageKind::SpanTooShort}};
    const double dt = medianStep(s.time, span.begin, span.end);
    if (!(dt > 0.0))
        return Error{"no time step in the span", {MessageKind::SpanNoTimeStep}};

    // Work on the span with a margin on each side, so that the filters have no edge inside it.
    const auto margin = static_cast<std::size_t>(std::ceil((cfg.filterWindow + cfg.rateSpan) / dt));
    const std::size_t lo = span.begin > margin ? span.begin - margin : 0;
    const std::size_t hi = std::min(s.size(), span.end + margin);
    const std::size_t n = hi - lo;
    // A series over the slice [lo, hi): the log's own samples where the slice has no gap (no
    // copy: the copies and their page faults were a third of the solver's time, issue 17), else
    // a copy with its gaps filled (fillGaps), kept in `filled`.
    std::size_t filledSamples = 0;
    auto series = [&](const std::vector<double>& v, std::vector<double>& filled,
                      bool counted) -> const double* {
        const auto from = v.begin() + static_cast<std::ptrdiff_t>(lo);
        const auto to = v.begin() + static_cast<std::ptrdiff_t>(hi);
        if (std::all_of(from, to, [](double x) { return std::isfinite(x); }))
            return v.data() + lo;
        filled.assign(from, to);
        const std::size_t k = fillGaps(filled);
        if (counted)
            filledSamples += k;
        return filled.data();
    };
    std::vector<double> filledX, filledY, filledZ, filledRate, filledDepth, filledTemperature;
    const double* const accX = series(s.accelX, filledX, true);
    const double* const accY = series(s.accelY, filledY, true);
    const double* const accZ = series(s.accelZ, filledZ, true);
    const double* const rawRate = series(s.gyroRate, filledRate, true);
    const double* const depth = series(s.depth, filledDepth, false);
    const bool hasTemperature = s.temperature.size() == s.size();
    const double* const temperature =
        hasTemperature ? series(s.temperature, filledTemperature, false) : nullptr;
    ContinuousResult out;
    out.span = span;
    out.filledSamples = filledSamples;
    if (!std::isfinite(rawRate[0]) || !std::isfinite(accX[0]) || !std::isfinite(depth[0]))
        return Error{"no usable gyro, accelerometer or depth sample in the span",
                     {MessageKind::SpanNoUsableSamples}};
    const auto window = static_cast<std::size_t>(std::lround(cfg.filterWindow / dt));
    const auto half =
        std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(0.5 * cfg.rateSpan / dt)));
    // The series are made block by block as the integration below reaches them, each stage a few
    // windows behind the one it reads, in rings of a few thousand samples that stay in the cache:
    // no series of the slice's length is written (issue 17: their first-touch page faults and
    // zero fill were a quarter of the solver's time). Every value is computed as when the stages
    // ran over whole series one after the other, in the same order: bit for bit the same.
    //
    // The path's tangential acceleration m̈d (the smoothed depth's second difference over the rate
    // span) is taken out of the axial specific force: z points up-hole (t = −z), so a probe
    // speeding up down-hole reads n_z = cos θ − m̈d/g0. Left in, a 5 s speed ramp at 1 m/s tilts θ
    // by up to 0.16° at 5° inclination, and since a span begins and ends a few cm into its ramps,
    // the tilt at either end stays in the azimuth as δθ cos ψ / sin θ: 0.08° rms on the paper's
    // well. Then the gyro rate less its g-sensitivity, and θ and ψ per sample (the start station's
    // fitted transverse biases taken off n_x, n_y), ψ unwrapped, both smoothed (the angles, never
    // the turning components: §6).
    //
    // A long slice's stages run on a second thread (the producer, some 45 % of the work) while
    // this one integrates (the consumer): the producer fills the rings ahead up to the ring's
    // size, the consumer says how far back it still reads; each waits on the other's counter.
    constexpr std::size_t kBlock = 512;
    bool threaded =
        cfg.secondThread && n >= kThreadedSamples && std::thread::hardware_concurrency() > 1;
    const std::size_t reach = 4 * ((window | 1U) / 2 + half) + 16;
    auto powerOfTwo = [](std::size_t atLeast) {
        std::size_t size = 1;
        while (size < atLeast)
            size *= 2;
        return size;
    };
    // The producer's own rings need a block and the stages' reach; θ, ψ and the rate, which the
    // consumer reads, as far as the producer may run ahead (64 KiB each at 100 Hz: on the heap,
    // not mapped and faulted in afresh by every call).
    const std::size_t ownSize = powerOfTwo(2 * kBlock + reach);
    const std::size_t ringSize = powerOfTwo((threaded ? 8 : 2) * kBlock + 2 * reach);
    struct Ring {
        std::vector<double> v;
        std::size_t mask;
        double& operator[](std::size_t i) { return v[i & mask]; }
        double operator[](std::size_t i) const { return v[i & mask]; }
    };
    auto ring = [&](std::size_t size) { return Ring{std::vector<double>(size), size - 1}; };
    Ring depth1 = ring(ownSize), depth2 = ring(ownSize), theta0 = ring(ownSize),
         theta1 = ring(ownSize), psi0 = ring(ownSize), psi1 = ring(ownSize);
    Ring theta = ring(ringSize), psi = ring(ringSize), rate = ring(ringSize);
    MovingAverageStream depthBox1(n, window), depthBox2(n, window);
    MovingAverageStreams<2> angleBox1(n, window), angleBox2(n, window);  // θ and ψ together
    const double inverseScale = 1.0 / (1.0 + gyro.scaleFactor);
    constexpr double kInverseGravity = 1.0 / units::kStandardGravity;
    std::size_t perSample = 0;  // samples with θ, ψ and the rate written
    double psiOffset = 0.0;     // unwrapAngles' offset
    // θ, ψ and the rate of the samples [from, to), at most kAnglesGroup: the axial correction,
    // the biases and the rate sample by sample, then the group's angles by anglesNear (a
    // sample's θ and ψ move little from the group's first: two libm atan2 a sample were a sixth
    // of the solver's time, issue 17), then ψ unwrapped.
    auto writeAngles = [&](std::size_t from, std::size_t to) {
        std::array<double, kAnglesGroup> gx, gy, gz, gr, gTheta, gPsi;
        const std::size_t count = to - from;
        for (std::size_t i = 0; i < count; ++i) {
            const std::size_t k = from + i;
            double axial = std::numeric_limits<double>::quiet_NaN();  // m̈d/g0 (NaN: none)
            const std::size_t a = k >= half ? k - half : 0, b = std::min(n - 1, k + half);
            const double ta = s.time[lo + a], tk = s.time[lo + k], tb = s.time[lo + b];
            if (tb > tk && tk > ta) {
                // 2 ((d_b − d_k)/p − (d_k − d_a)/q) / (p + q), p = t_b − t_k, q = t_k − t_a: one
                // division (a sample's divisions were a fifth of its time).
                const double p = tb - tk, q = tk - ta;
                const double acc = 2.0 *
                                   ((depth2[b] - depth2[k]) * q - (depth2[k] - depth2[a]) * p) /
                                   (p * q * (tb - ta));
                axial = acc * kInverseGravity;
            }
            const double x = accX[k] - start.accelBiasX, y = accY[k] - start.accelBiasY;
            const double z = std::isnan(axial) ? accZ[k] : accZ[k] + axial;
            rate[k] = rawRate[k] * inverseScale - gyro.gSensitivity.dot(Eigen::Vector3d(x, y, z));
            gx[i] = x;
            gy[i] = y;
            gz[i] = z;
        }
        for (std::size_t i = 0; i < count; ++i)
            gr[i] = std::sqrt(gx[i] * gx[i] + gy[i] * gy[i]);
        anglesNear(gr.data(), gz.data(), count, gTheta.data());  // θ = atan2(√(x² + y²), z)
        anglesNear(gx.data(), gy.data(), count, gPsi.data());    // ψ = atan2(x, y)
        for (std::size_t i = 0; i < count; ++i) {
            const std::size_t k = from + i;
            theta0[k] = std::clamp(gTheta[i], 0.0, units::kPi);
            const double p = gPsi[i];
            if (k == 0) {
                psi0[k] = p;
                continue;
            }
            const double jump = (p + psiOffset) - psi0[k - 1];
            if (jump > units::kPi)
                psiOffset -= 2.0 * units::kPi * std::round(jump / (2.0 * units::kPi));
            else if (jump < -units::kPi)
                psiOffset += 2.0 * units::kPi * std::round(-jump / (2.0 * units::kPi));
            psi0[k] = p + psiOffset;
        }
    };
    std::size_t fed = 0;  // depth samples handed to the first stage
    auto from = [](const Ring& r) {
        return [p = r.v.data(), m = r.mask](std::size_t i) { return p[i & m]; };
    };
    auto into = [](Ring& r) {
        return [p = r.v.data(), m = r.mask](std::size_t i, double v) { p[i & m] = v; };
    };
    auto fromBoth = [](const Ring& r0, const Ring& r1) {
        return [p0 = r0.v.data(), p1 = r1.v.data(), m0 = r0.mask, m1 = r1.mask](
                   std::size_t c, std::size_t i) { return c == 0 ? p0[i & m0] : p1[i & m1]; };
    };
    auto intoBoth = [](Ring& r0, Ring& r1) {
        return
            [p0 = r0.v.data(), p1 = r1.v.data(), m0 = r0.mask, m1 = r1.mask](
                std::size_t c, std::size_t i, double v) { (c == 0 ? p0[i & m0] : p1[i & m1]) = v; };
    };
    auto pump = [&] {  // one block further through every stage
        fed = std::min(n, fed + kBlock);
        depthBox1.advance(
            fed, [&](std::size_t i) { return depth[i]; }, into(depth1));
        const std::size_t smoothed =
            depthBox2.advance(depthBox1.produced(), from(depth1), into(depth2));
        const std::size_t upTo = smoothed == n ? n : (smoothed > half ? smoothed - half : 0);
        while (perSample < upTo) {
            const std::size_t next = std::min(upTo, perSample + kAnglesGroup);
            writeAngles(perSample, next);
            perSample = next;
        }
        angleBox1.advance(perSample, fromBoth(theta0, psi0), intoBoth(theta1, psi1));
        angleBox2.advance(angleBox1.produced(), fromBoth(theta1, psi1), intoBoth(theta, psi));
    };
    // The producer's side: θ and ψ smoothed to `produced`; the consumer's: nothing before
    // `oldest` is read again.
    std::atomic<std::size_t> produced{0}, oldest{0};
    std::atomic<bool> stop{false};
    auto produce = [&] {
        while (angleBox2.produced() < n && !stop.load(std::memory_order_acquire)) {
            // The next pump writes the shared rings (θ, ψ, the rate) below fed + kBlock.
            std::size_t from_ = oldest.load(std::memory_order_acquire);
            while (fed + kBlock > from_ + ringSize && !stop.load(std::memory_order_acquire)) {
                oldest.wait(from_, std::memory_order_acquire);
                from_ = oldest.load(std::memory_order_acquire);
            }
            pump();
            produced.store(angleBox2.produced(), std::memory_order_release);
            produced.notify_one();
        }
    };
    std::thread producer;
    auto finishProducer = [&] {
        if (!producer.joinable())
            return;
        stop.store(true, std::memory_order_release);
        oldest.store(std::numeric_limits<std::size_t>::max() / 2, std::memory_order_release);
        oldest.notify_one();
        producer.join();
    };
    struct Joiner {  // on every way out of the integration
        decltype(finishProducer)& finish;
        ~Joiner() { finish(); }
    } joiner{finishProducer};
    if (threaded) {
        try {
            producer = std::thread(produce);
        } catch (const std::system_error&) {
            threaded = false;  // no thread to be had: all on this one (core never throws)
        }
    }
    auto inputs = [&](std::size_t k) {  // k indexes the slice
        const std::size_t need = std::min(n - 1, k + half) + 1;
        const std::size_t first = k >= half ? k - half : 0;
        if (!threaded) {
            while (angleBox2.produced() < need)
                pump();
        } else {
            if (k % 256 == 0) {
                oldest.store(first, std::memory_order_release);
                oldest.notify_one();
            }
            std::size_t have = produced.load(std::memory_order_acquire);
            if (have < need) {
                oldest.store(first, std::memory_order_release);
                oldest.notify_one();
                while (have < need) {
                    produced.wait(have, std::memory_order_acquire);
                    have = produced.load(std::memory_order_acquire);
                }
            }
        }
        const std::size_t a = k >= half ? k - half : 0, b = std::min(n - 1, k + half);
        const double tk = s.time[lo + k];
        const double perSpan = 1.0 / (s.time[lo + b] - s.time[lo + a]);
        const double thetaRate = (theta[b] - theta[a]) * perSpan;
        const double psiRate = (psi[b] - psi[a]) * perSpan;
        return Inputs{tk,
                      theta[k],
                      psi[k],
                      thetaRate,
                      rate[k],
                      psiRate,
                      hasTemperature && std::isfinite(temperature[k]) ? temperature[k] : 0.0};
    };

    const double omega = EarthModel::earthRate();
    const double cphi = std::cos(earth.latitude()), sphi = std::sin(earth.latitude());
    const double tStart = start.time, tEnd = end ? end->time : start.time;
    const double perClosure = end && tEnd > tStart ? 1.0 / (tEnd - tStart) : 0.0;
    auto unit = [&](double t) {
        return end && tEnd > tStart ? std::clamp((t - tStart) * perClosure, 0.0, 1.0) : 0.0;
    };
    // Everything the step needs of one instant, taken once: with w = 1 / (sin θ sin ψ),
    //   Ȧ = c0 + α sin A + β cos A,   F = ∂Ȧ/∂A = α cos A − β sin A,
    //   c0 = (θ̇ cos ψ + Ω sin φ sin θ sin ψ − (ω − Δω)) w,
    //   α = −Ω cos φ cos ψ w,   β = Ω cos φ cos θ sin ψ w
    // (Ȧ = (θ̇ cos ψ + Ω·x(A, θ, ψ) − (ω − Δω)) / (sin θ sin ψ), conventions §6). The closure's
    // unit time u is kept for the sensitivities.
    struct Node {
        Inputs in;
        Trig tr;
        double u, w, c0, alpha, beta;
    };
    auto nodeWith = [&](const Inputs& in, const Trig& tr) {
        const double u = unit(in.time);
        const double drift = end ? (1.0 - u) * start.drift + u * end->drift : start.drift;
        const double w = 1.0 / (tr.sT * tr.sP);
        const double c0 =
            (in.inclinationRate * tr.cP + omega * sphi * tr.sT * tr.sP - (in.rate - drift)) * w;
        return Node{in, tr, u, w, c0, -omega * cphi * tr.cP * w, omega * cphi * tr.cT * tr.sP * w};
    };
    auto nodeOf = [&](const Inputs& in) { return nodeWith(in, trigOf(in)); };
    // The next sample's node: its sines and cosines from the one before by the addition theorem
    // (θ and ψ move some 10⁻⁵ rad a sample), taken afresh every 64 samples so that no rounding
    // accumulates (issue 17: two sincos a sample were a tenth of the solver's time).
    int sinceTrig = 0;
    auto nextNode = [&](const Node& prev, const Inputs& in) {
        if (++sinceTrig >= 64) {
            sinceTrig = 0;
            return nodeOf(in);
        }
        const SinCos t = sinCosNear({prev.tr.sT, prev.tr.cT}, in.inclination,
                                    in.inclination - prev.in.inclination);
        const SinCos p =
            sinCosNear({prev.tr.sP, prev.tr.cP}, in.toolface, in.toolface - prev.in.toolface);
        return nodeWith(in, Trig{t.s, t.c, p.s, p.c});
    };
    // The midpoint's sines and cosines from a's, θ and ψ moving little over a sample.
    auto midNode = [&](const Node& a, const Node& b) {
        const Inputs m = mid(a.in, b.in);
        const SinCos t =
            sinCosNear({a.tr.sT, a.tr.cT}, m.inclination, m.inclination - a.in.inclination);
        const SinCos p = sinCosNear({a.tr.sP, a.tr.cP}, m.toolface, m.toolface - a.in.toolface);
        return nodeWith(m, Trig{t.s, t.c, p.s, p.c});
    };
    auto singular = [&](const Node& x) {
        return x.in.inclination < cfg.minimumInclination ||
               std::abs(x.tr.sP) < cfg.minimumSinToolface;
    };
    auto azimuthRate = [](const Node& x, const SinCos& az) {
        return x.c0 + x.alpha * az.s + x.beta * az.c;
    };
    // Ȧ at A + δ from A's sine and cosine, δ = h·Ȧ/2 or h·Ȧ of an RK4 stage (some 10⁻⁵):
    // c0 + P cos δ + Q sin δ with P = α sin A + β cos A, Q = α cos A − β sin A, the series to
    // δ³ (for |δ| ≤ 10⁻⁴ the rest is below 10⁻¹⁹ rad/s); a short chain of multiplications where
    // each stage waits for the one before.
    auto stageRate = [&](const Node& x, const SinCos& az, double a0, double delta) {
        if (!(std::abs(delta) <= 1e-4))
            return azimuthRate(x, sinCos(a0 + delta));
        constexpr double kSixth = 1.0 / 6.0;
        const double p = x.alpha * az.s + x.beta * az.c;
        const double q = x.alpha * az.c - x.beta * az.s;
        return (x.c0 + p + q * delta) - delta * delta * (0.5 * p + delta * (kSixth * q));
    };
    auto slope = [](const Node& x, const SinCos& az) { return x.alpha * az.c - x.beta * az.s; };

    // The tool terms (conventions §8) force the azimuth error as δȦ = F δA + f_j: a rate error e_j
    // per unit of the term gives f_j = −e_j / (sin θ sin ψ); the latitude, which the model's
    // Ω·x uses, f = +∂(Ω·x)/∂φ / (sin θ sin ψ). The rate errors: k ω_x, m_y ω_y, m_z ω_z,
    // δK·n, k_T (T − T0), ω the frame's rate (θ̇, Ȧ, ψ̇ and the Earth's), less what the stations'
    // drift estimates took in (the constants m_z Ω_z, δK_z n_z, k_T (T − T0) at the stations).
    const std::array<double, kContinuousToolTerms> toolSigma =
        continuousToolSigmas(cfg.gyroErrors, cfg.latitudeSigma);
    const bool toolTerms =
        std::any_of(toolSigma.begin(), toolSigma.end(), [](double v) { return v > 0.0; });
    struct Station {
        double omegaZ, forceZ, temperature;
    };
    auto stationConstants = [&](const StationFix& f) {
        return Station{omega * (-cphi * std::sin(f.inclination) * std::cos(f.azimuth) +
                                sphi * std::cos(f.inclination)),
                       std::cos(f.inclination), f.hasTemperature ? f.temperature : 0.0};
    };
    const Station atStart = stationConstants(start);
    const Station atEnd = end ? stationConstants(*end) : atStart;
    const double tempRef = cfg.gyroErrors.referenceTemperature;
    auto forcing = [&](const Node& x, const SinCos& az, double azimuthRate_) {
        std::array<double, kContinuousToolTerms> f{};
        if (!toolTerms)
            return f;
        const double sT = x.tr.sT, cT = x.tr.cT, sP = x.tr.sP, cP = x.tr.cP;
        const double ox0 = -omega * cphi * az.s;
        const double oy0 = omega * (cphi * cT * az.c + sphi * sT);
        const double oz = omega * (-cphi * sT * az.c + sphi * cT);
        const double oy = -sP * ox0 + cP * oy0;
        const double drift = end ? (1.0 - x.u) * start.drift + x.u * end->drift : start.drift;
        const double omegaX = x.in.rate - drift;
        const double omegaY = -x.in.inclinationRate * sP - azimuthRate_ * sT * cP + oy;
        const double omegaZ = x.in.toolfaceRate - azimuthRate_ * cT + oz;
        const double u = end ? x.u : 0.0;
        const auto absorbed = [&](double s0, double s1) { return (1.0 - u) * s0 + u * s1; };
        const double w = x.w;
        f[kTermScale] = -omegaX * w;
        f[kTermMisalignmentY] = -omegaY * w;
        f[kTermMisalignmentZ] = -(omegaZ - absorbed(atStart.omegaZ, atEnd.omegaZ)) * w;
        f[kTermGSensitivityX] = -sT * sP * w;
        f[kTermGSensitivityY] = -sT * cP * w;
        f[kTermGSensitivityZ] = -(cT - absorbed(atStart.forceZ, atEnd.forceZ)) * w;
        f[kTermTemperature] =
            hasTemperature ? -((x.in.temperature - tempRef) -
                               (absorbed(atStart.temperature, atEnd.temperature) - tempRef)) *
                                 w
                           : 0.0;
        const double dox0 = omega * sphi * az.s, doy0 = omega * (-sphi * cT * az.c + cphi * sT);
        f[kTermLatitude] = (cP * dox0 + sP * doy0) * w;
        return f;
    };

    // Integrate by RK4 over two samples a step, the middle one the step's midpoint, where the
    // three are evenly spaced in time; else, and over a last odd sample, over one sample with
    // the inputs linear in between. θ and ψ are smoothed (twice over the filter window), so the
    // midpoint read at the sample or between two differs little: the same log solved with every
    // step one sample long stays within 2·10⁻⁶ rad of the azimuth and 10⁻³ of σ
    // (ContinuousSurvey.StepsOfTwoSamplesAgreeWithStepsOfOne). One step in two halved the
    // integration's work (issue 17).
    const double sign = depth[span.end - 1 - lo] >= depth[span.begin - lo] ? 1.0 : -1.0;
    out.downward = sign > 0.0;
    double target =
        sign * (std::floor(sign * depth[span.begin - lo] / cfg.outputStep) + 1.0) * cfg.outputStep;
    double azimuth = start.azimuth;
    SinCos azTrig = sinCos(azimuth);  // always of `azimuth`
    int sinceExact = 0;               // steps since azTrig was taken directly
    Integrals acc;
    bool inSingular = false;
    double singularFrom = 0.0, singularTime = 0.0;
    struct Raw {
        ContinuousPoint point;
        Integrals at;
    };
    std::vector<Raw> raw;
    Node a = nodeOf(inputs(span.begin - lo));
    double slopeA = slope(a, azTrig);  // of a, at `azimuth`
    std::array<double, kContinuousToolTerms> forceA = forcing(a, azTrig, azimuthRate(a, azTrig));
    bool bridgedSoFar = false;
    const std::size_t last = span.end - 1 - lo;  // the span's last sample, in the slice
    auto evenlySpaced = [&](std::size_t k) {
        const double t0 = s.time[lo + k], t1 = s.time[lo + k + 1], t2 = s.time[lo + k + 2];
        return std::abs(t1 - 0.5 * (t0 + t2)) <= 1e-6 * (t2 - t0);
    };
    std::size_t k = span.begin - lo;
    while (k < last) {
        const bool two = k + 2 <= last && evenlySpaced(k);
        Node m{}, b{};
        if (two) {
            m = nextNode(a, inputs(k + 1));
            b = nextNode(m, inputs(k + 2));
        } else {
            b = nextNode(a, inputs(k + 1));
        }
        const double h = b.in.time - a.in.time;
        const bool hold = singular(a) || singular(b) || (two && singular(m));
        double next = azimuth;
        SinCos nextTrig = azTrig;
        Integrals step = acc;
        if (hold) {
            out.singularSeconds += h;
            if (!inSingular)
                singularFrom = depth[k];
        } else {
            // The stages' azimuths and the step's end lie within h·Ȧ of `azimuth`: their sines
            // by the addition theorem, the end's taken afresh every 64 steps so that no rounding
            // accumulates (it stays within ~10⁻¹⁴, times Ω w in Ȧ).
            if (!two) {
                m = midNode(a, b);
            } else {
                // The gyro rate, which no filter smooths, enters Ȧ linearly: at the midpoint
                // stages it is (ω_a + 6 ω_m + ω_b) / 8, with which RK4's (1, 4, 1)/6 weights
                // integrate it as the trapezoid over the two samples does (the one-sample steps'
                // (½, 1, ½)); the middle sample alone would weigh its noise 4/3 against the
                // ends' 2/3 and add a tenth to the random walk's variance.
                const double midRate = 0.125 * (a.in.rate + 6.0 * m.in.rate + b.in.rate);
                m.c0 -= (midRate - m.in.rate) * m.w;
                m.in.rate = midRate;
            }
            const double k1 = azimuthRate(a, azTrig);
            const double k2 = stageRate(m, azTrig, azimuth, 0.5 * h * k1);
            const double k3 = stageRate(m, azTrig, azimuth, 0.5 * h * k2);
            const double k4 = stageRate(b, azTrig, azimuth, h * k3);
            const double change = h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
            next = azimuth + change;
            nextTrig = ++sinceExact < 64 ? sinCosNear(azTrig, next, change)
                                         : (sinceExact = 0, sinCos(next));
        }
        const double slopeB = slope(b, nextTrig);
        const std::array<double, kContinuousToolTerms> forceB =
            forcing(b, nextTrig, hold ? 0.0 : azimuthRate(b, nextTrig));
        if (!hold) {
            // The sensitivities over the step: s' = F s + g, F averaged over the step (exact
            // transition φ for it), the forcing g by the trapezoid.
            const double phi = expSmall(0.5 * h * (slopeA + slopeB));
            const double wa = a.w, wb = b.w;
            step.h0 = phi * acc.h0;
            step.w0 = phi * acc.w0 + 0.5 * h * (phi * (1.0 - a.u) * wa + (1.0 - b.u) * wb);
            step.w1 = phi * acc.w1 + 0.5 * h * (phi * a.u * wa + b.u * wb);
            step.v = phi * phi * acc.v + 0.5 * h * (phi * phi * wa * wa + wb * wb);
            for (int j = 0; j < kContinuousToolTerms; ++j)
                step.s[static_cast<std::size_t>(j)] =
                    phi * acc.s[static_cast<std::size_t>(j)] +
                    0.5 * h *
                        (phi * forceA[static_cast<std::size_t>(j)] +
                         forceB[static_cast<std::size_t>(j)]);
        }
        if (hold != inSingular) {
            if (!hold) {
                out.flags.push_back({MessageKind::SpanSingular, {singularFrom, depth[k]}});
                out.bridges.push_back({singularFrom, depth[k], singularTime, a.in.time, acc.h0});
            } else {
                singularTime = a.in.time;
            }
            inSingular = hold;
        }
        bridgedSoFar = bridgedSoFar || hold;
        // Output points where the depth crosses a multiple of the step, between the samples j
        // and j + 1 (nodes l and r): the inputs linear between the two, the azimuth and the
        // sensitivities linear in time over the step.
        auto outputs = [&](std::size_t j, const Node& l, const Node& r) {
            while (sign * (depth[j + 1] - target) >= 0.0 && sign * (target - depth[j]) > 0.0) {
                const double f = (target - depth[j]) / (depth[j + 1] - depth[j]);
                const double g = two ? ((l.in.time - a.in.time) + f * (r.in.time - l.in.time)) / h
                                     : f;  // of the step
                Raw p;
                p.point.time = l.in.time + f * (r.in.time - l.in.time);
                p.point.measuredDepth = target;
                p.point.inclination = l.in.inclination + f * (r.in.inclination - l.in.inclination);
                p.point.frameToolface =
                    units::wrapTwoPi(l.in.toolface + f * (r.in.toolface - l.in.toolface));
                p.point.azimuthOpen = azimuth + g * (next - azimuth);
                p.point.bridged = hold || bridgedSoFar;
                p.at = {acc.h0 + g * (step.h0 - acc.h0),
                        acc.w0 + g * (step.w0 - acc.w0),
                        acc.w1 + g * (step.w1 - acc.w1),
                        acc.v + g * (step.v - acc.v),
                        {}};
                for (std::size_t i = 0; i < acc.s.size(); ++i)
                    p.at.s[i] = acc.s[i] + g * (step.s[i] - acc.s[i]);
                raw.push_back(p);
                target += sign * cfg.outputStep;
            }
        };
        if (two) {
            outputs(k, a, m);
            outputs(k + 1, m, b);
        } else {
            outputs(k, a, b);
        }
        azimuth = next;
        azTrig = nextTrig;
        acc = step;
        a = b;
        slopeA = slopeB;
        forceA = forceB;
        k += two ? 2 : 1;
    }
    finishProducer();
    if (inSingular) {
        out.flags.push_back(
            {MessageKind::SpanSingularToEnd, {singularFrom, depth[span.end - 1 - lo]}});
        out.bridges.push_back(
            {singularFrom, depth[span.end - 1 - lo], singularTime, a.in.time, acc.h0});
    }
    // A bridged stretch's error: the well's turn while the azimuth was held, carried on after it.
    const double kappa = cfg.bridgedTurnRateSigma;
    auto bridgeAt = [&](const BridgedStretch& b, double md, double h0) {
        // Along the pass (an out-run's depth decreases).
        const double x = sign * (md - b.fromDepth), length = sign * (b.toDepth - b.fromDepth);
        if (x <= 0.0)
            return 0.0;
        if (x < length)
            return kappa * x;
        return kappa * length * (b.h0AtEnd != 0.0 ? h0 / b.h0AtEnd : 1.0);
    };
    const double endDepth = depth[span.end - 1 - lo];
    // The tool terms' variance at a point [rad²], before and after the closure.
    auto toolVariance = [&](const std::array<double, kContinuousToolTerms>& at, double g,
                            const std::array<double, kContinuousToolTerms>& atEndOfSpan) {
        double v = 0.0;
        for (std::size_t j = 0; j < at.size(); ++j) {
            const double e = toolSigma[j] * (at[j] - g * atEndOfSpan[j]);
            v += e * e;
        }
        return v;
    };

    // Closure: the errors x = (initial azimuth, drift at the start, drift at the end) from the
    // misfit at the closing station, by the least-squares update of their prior covariance.
    const double noise2 = start.noiseDensity * start.noiseDensity;
    Eigen::Vector3d xhat = Eigen::Vector3d::Zero();
    Eigen::Matrix3d p = Eigen::Vector3d(start.azimuthSigma * start.azimuthSigma,
                                        start.driftSigma * start.driftSigma,
                                        end ? end->driftSigma * end->driftSigma : 0.0)
                            .asDiagonal();
    out.noiseDensity2 = noise2;
    out.bridgedTurnRateSigma = cfg.bridgedTurnRateSigma;
    out.closure.startAzimuthSigma = start.azimuthSigma;
    out.closure.startDriftSigma = start.driftSigma;
    out.closure.endDriftSigma = end ? end->driftSigma : 0.0;
    out.closure.h0 = acc.h0;
    out.closure.w0 = acc.w0;
    out.closure.w1 = acc.w1;
    out.closure.v = acc.v;
    out.closure.toolSensitivity = acc.s;
    double bridgeVarianceEnd = 0.0;
    for (const BridgedStretch& b : out.bridges) {
        const double e = bridgeAt(b, endDepth, acc.h0);
        bridgeVarianceEnd += e * e;
    }
    if (end) {
        const Eigen::Vector3d hT(acc.h0, acc.w0, acc.w1);
        // What the estimator's three unknowns do not hold weighs the misfit as noise: the end
        // station, the random walk, the tool terms, the bridges.
        const double r = end->azimuthSigma * end->azimuthSigma + noise2 * acc.v +
                         toolVariance(acc.s, 0.0, acc.s) + bridgeVarianceEnd;
        const double sInnov = hT.dot(p * hT) + r;
        const double misfit = units::wrapPi(azimuth - end->azimuth);
        const Eigen::Vector3d gain = p * hT / sInnov;
        xhat = gain * misfit;
        p -= gain * hT.transpose() * p;
        out.closure.closed = true;
        out.closure.misfit = misfit;
        out.closure.misfitSigma = std::sqrt(sInnov);
        out.closure.initialAzimuthCorrection = xhat(0);
        out.closure.driftCorrectionStart = xhat(1);
        out.closure.driftCorrectionEnd = xhat(2);
        out.closure.gain = gain;
        out.closure.endAzimuthSigma = end->azimuthSigma;
        if (std::abs(misfit) > 3.0 * std::sqrt(sInnov))
            out.flags.push_back({MessageKind::ClosureMisfit,
                                 {units::radToDeg(misfit), units::radToDeg(std::sqrt(sInnov))}});
    }
    out.startAzimuth = {units::wrapTwoPi(start.azimuth - xhat(0)),
                        std::sqrt(std::max(0.0, p(0, 0)))};
    const Eigen::Vector3d hEnd(acc.h0, acc.w0, acc.w1);
    const double gEnd = hEnd.dot(out.closure.gain);
    out.endAzimuth = {units::wrapTwoPi(azimuth - hEnd.dot(xhat)),
                      std::sqrt(std::max(0.0, hEnd.dot(p * hEnd)) + noise2 * acc.v +
                                toolVariance(acc.s, gEnd, acc.s) +
                                (1.0 - gEnd) * (1.0 - gEnd) * bridgeVarianceEnd)};
    for (const Raw& r : raw) {
        ContinuousPoint pt = r.point;
        const Eigen::Vector3d h(r.at.h0, r.at.w0, r.at.w1);
        const double g = h.dot(out.closure.gain);
        double bridgeVariance = 0.0;
        for (const BridgedStretch& b : out.bridges) {
            const double e =
                bridgeAt(b, pt.measuredDepth, r.at.h0) - g * bridgeAt(b, endDepth, acc.h0);
            bridgeVariance += e * e;
        }
        pt.azimuth = units::wrapTwoPi(pt.azimuthOpen - h.dot(xhat));
        pt.azimuthOpen = units::wrapTwoPi(pt.azimuthOpen);
        pt.azimuthSigma = std::sqrt(std::max(0.0, h.dot(p * h)) + noise2 * r.at.v +
                                    toolVariance(r.at.s, g, acc.s) + bridgeVariance);
        pt.h0 = r.at.h0;
        pt.w0 = r.at.w0;
        pt.w1 = r.at.w1;
        pt.v = r.at.v;
        pt.toolSensitivity = r.at.s;
        out.points.push_back(pt);
    }
    return out;
}

}  // namespace apsida::core
