#include "core/simulation/ProbeSimulator.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <utility>

#include "core/base/Conventions.h"
#include "core/base/EarthModel.h"

namespace apsida::core {

namespace {

using units::kPi;

/// A depth move of length `distance` ≥ 0: half-cosine speed ramps of `ramp` seconds at both ends,
/// cruise at `speed` between; a move too short to reach the speed ramps to distance/ramp instead.
struct SpeedProfile {
    double distance = 0.0, speed = 0.0, ramp = 0.0, duration = 0.0;

    SpeedProfile(double d, double v, double tr) : distance(d), speed(v), ramp(tr) {
        if (ramp <= 0.0) {
            ramp = 0.0;
            duration = distance / speed;
        } else if (distance < speed * ramp) {
            speed = distance / ramp;
            duration = 2.0 * ramp;
        } else {
            duration = distance / speed + ramp;
        }
    }

    /// Distance, speed and acceleration at time τ from the start, τ in [0, duration].
    void at(double tau, double& s, double& v, double& a) const {
        if (distance <= 0.0) {
            s = v = a = 0.0;
            return;
        }
        tau = std::clamp(tau, 0.0, duration);
        auto up = [this](double u, double& su, double& vu, double& au) {
            const double w = kPi / ramp;
            su = 0.5 * speed * (u - std::sin(w * u) / w);
            vu = 0.5 * speed * (1.0 - std::cos(w * u));
            au = 0.5 * speed * w * std::sin(w * u);
        };
        if (ramp > 0.0 && tau < ramp) {
            up(tau, s, v, a);
        } else if (ramp > 0.0 && tau > duration - ramp) {
            up(duration - tau, s, v, a);
            s = distance - s;
            a = -a;
        } else {
            s = 0.5 * speed * ramp + speed * (tau - ramp);
            v = speed;
            a = 0.0;
        }
    }
};

/// Smooth turn profile: fraction and its time derivative at τ/T.
double turnFraction(double x) {
    x = std::clamp(x, 0.0, 1.0);
    return x - std::sin(2.0 * kPi * x) / (2.0 * kPi);
}

enum class PhaseKind { Dwell, Turn, Move, Hold };

struct Phase {
    PhaseKind kind = PhaseKind::Dwell;
    double t0 = 0.0, t1 = 0.0;
    double md0 = 0.0, direction = 1.0;  // Move/Hold: start and sign of the move
    SpeedProfile motion{0.0, 1.0, 0.0};
    double frame0 = 0.0, frameDelta = 0.0;  // F at the start; the turn (Turn)
    double housing0 = 0.0, travelled0 = 0.0;
    bool arrive = false;
    double housingDelta = 0.0;  // arrive: the turn of the housing along the move
    double wiggleAmplitude = 0.0, wiggleDecay = 1.0, wigglePeriod = 1.0;
    const ContinuousSpan* hold = nullptr;
    double holdPhase1 = 0.0, holdPhase2 = 0.0;
};

/// The probe's motion at one instant.
struct Motion {
    double md = 0.0, mdRate = 0.0, mdAccel = 0.0;
    double frameToolface = 0.0;  // ψ
    double frameAngle = 0.0;     // F
    double housing = 0.0;        // ψ_h
};

double holdError(const ContinuousSpan& h, double phase1, double phase2, double tau) {
    return h.holdError1 * std::sin(2.0 * kPi * tau / h.holdPeriod1 + phase1) +
           h.holdError2 * std::sin(2.0 * kPi * tau / h.holdPeriod2 + phase2);
}

/// The housing's random walk in travelled distance: knots every 10 m, linear between.
class TwistWalk {
  public:
    static constexpr double kStep = 10.0;
    TwistWalk(double total, double sigmaPerRootMetre, std::mt19937_64& rng) {
        std::normal_distribution<double> gauss(0.0, 1.0);
        const auto n = static_cast<std::size_t>(std::ceil(total / kStep)) + 2;
        knots_.resize(n, 0.0);
        for (std::size_t i = 1; i < n; ++i)
            knots_[i] = knots_[i - 1] + sigmaPerRootMetre * std::sqrt(kStep) * gauss(rng);
    }
    [[nodiscard]] double at(double s) const {
        const double x = std::max(s, 0.0) / kStep;
        const auto i = std::min(static_cast<std::size_t>(x), knots_.size() - 2);
        const double f = x - static_cast<double>(i);
        return knots_[i] + f * (knots_[i + 1] - knots_[i]);
    }

  private:
    std::vector<double> knots_;
};

struct Twist {
    const HousingTwist& model;
    const TwistWalk& walk;
    /// ψ_h after travelling from s0 (where it was h0) to s.
    [[nodiscard]] double at(double h0, double s0, double s) const {
        return h0 + model.perMetre * (s - s0) + walk.at(s) - walk.at(s0);
    }
};

Motion motionAt(const Phase& p, const Twist& twist, double t) {
    Motion m;
    const double tau = t - p.t0;
    switch (p.kind) {
        case PhaseKind::Dwell: {
            m.md = p.md0;
            m.housing = p.housing0;
            m.frameAngle = p.frame0;
            if (p.wiggleAmplitude != 0.0) {
                m.frameAngle += p.wiggleAmplitude * std::exp(-tau / p.wiggleDecay) *
                                std::sin(2.0 * kPi * tau / p.wigglePeriod);
            }
            m.frameToolface = m.housing + m.frameAngle;
            break;
        }
        case PhaseKind::Turn: {
            m.md = p.md0;
            m.housing = p.housing0;
            m.frameAngle = p.frame0 + p.frameDelta * turnFraction(tau / (p.t1 - p.t0));
            m.frameToolface = m.housing + m.frameAngle;
            break;
        }
        case PhaseKind::Move:
        case PhaseKind::Hold: {
            double s = 0.0, v = 0.0, a = 0.0;
            p.motion.at(tau, s, v, a);
            m.md = p.md0 + p.direction * s;
            m.mdRate = p.direction * v;
            m.mdAccel = p.direction * a;
            if (p.arrive) {
                const double f = p.motion.distance > 0.0 ? s / p.motion.distance : 1.0;
                m.housing = p.housing0 + p.housingDelta * turnFraction(f);
            } else {
                m.housing = twist.at(p.housing0, p.travelled0, p.travelled0 + s);
            }
            if (p.kind == PhaseKind::Move) {
                m.frameAngle = p.frame0;
                m.frameToolface = m.housing + m.frameAngle;
            } else {
                m.frameToolface =
                    p.hold->holdToolface + holdError(*p.hold, p.holdPhase1, p.holdPhase2, tau);
                m.frameAngle = m.frameToolface - m.housing;
            }
            break;
        }
    }
    return m;
}

std::string depthText(double md) {
    return std::to_string(md) + " m";
}

/// Compiles the programme into timed phases and the station truth (attitude filled later).
struct Compiler {
    Compiler(const WellProfile& p, const Twist& tw, std::mt19937_64& r, const SensorErrors& e)
        : profile(p), twist(tw), rng(r), errors(e) {}

    const WellProfile& profile;
    const Twist& twist;
    std::mt19937_64& rng;
    const SensorErrors& errors;
    std::vector<Phase> phases;
    std::vector<StationTruthRow> stations;
    std::vector<std::pair<double, double>> holdSpans;  // (md0, md1) of continuous spans
    double t = 0.0, md = 0.0, frame = 0.0, housing = 0.0, travelled = 0.0;

    void turn(double delta, double timePer90) {
        if (delta == 0.0)
            return;
        Phase p;
        p.kind = PhaseKind::Turn;
        p.t0 = t;
        p.t1 = t + std::max(timePer90 * std::abs(delta) / (kPi / 2.0), 1e-3);
        p.md0 = md;
        p.frame0 = frame;
        p.frameDelta = delta;
        p.housing0 = housing;
        phases.push_back(p);
        t = p.t1;
        frame += delta;
    }

    Result<bool> station(const PointStation& s) {
        if (std::abs(s.measuredDepth - md) > 1e-9)
            return Error{"the station at " + depthText(s.measuredDepth) +
                         " is away from the probe's depth " + depthText(md) + "; travel first"};
        if (s.positions < 1 || !(s.dwell > 0.0) || s.turnTimePer90 < 0.0)
            return Error{"the station at " + depthText(md) +
                         " needs ≥ 1 position, a dwell > 0 and a turn time ≥ 0"};
        if (s.startFrameAngle)
            turn(units::wrapPi(*s.startFrameAngle - frame), s.turnTimePer90);
        // Frame indexing (conventions §8): each position's true angle is its nominal one plus an
        // error drawn per position; the nominal angles step from where the frame stands.
        const double nominalStart = frame;
        const auto indexing = [&] {
            return errors.frameIndexingSigma > 0.0
                       ? errors.frameIndexingSigma * SensorErrors::unitDraw(errors.heavyTails, rng)
                       : 0.0;
        };
        if (errors.frameIndexingSigma > 0.0)
            turn(indexing(), s.turnTimePer90);
        StationTruthRow row;
        row.measuredDepth = md;
        row.startTime = t;
        row.frameAngle = units::wrapTwoPi(frame);
        row.frameToolface = units::wrapTwoPi(housing + frame);
        row.housingToolface =
            units::degToRad(conventions::tradeToolfaceDeg(units::wrapPi(housing)));
        for (int k = 0; k < s.positions; ++k) {
            Phase p;
            p.kind = PhaseKind::Dwell;
            p.t0 = t;
            p.t1 = t + s.dwell;
            p.md0 = md;
            p.frame0 = frame;
            p.housing0 = housing;
            if (k > 0 && s.wiggleDecay > 0.0 && s.wigglePeriod > 0.0) {
                p.wiggleAmplitude = s.wiggleAmplitude;
                p.wiggleDecay = s.wiggleDecay;
                p.wigglePeriod = s.wigglePeriod;
            }
            phases.push_back(p);
            t = p.t1;
            if (k + 1 < s.positions) {
                const double nominal = nominalStart + s.positionStep * (k + 1);
                turn(
                    errors.frameIndexingSigma > 0.0 ? nominal + indexing() - frame : s.positionStep,
                    s.turnTimePer90);
            }
        }
        row.endTime = t;
        stations.push_back(row);
        return true;
    }

    Result<bool> move(double toDepth, double speed, double ramp, PhaseKind kind,
                      std::optional<double> arriveHousing, const ContinuousSpan* hold) {
        if (!(speed > 0.0))
            return Error{"a move to " + depthText(toDepth) + " needs a speed > 0"};
        if (!(toDepth >= 0.0 && toDepth <= profile.lastDepth()))
            return Error{"the move to " + depthText(toDepth) + " leaves the profile (0 … " +
                         depthText(profile.lastDepth()) + ")"};
        Phase p;
        p.kind = kind;
        p.t0 = t;
        p.md0 = md;
        p.direction = toDepth >= md ? 1.0 : -1.0;
        p.motion = SpeedProfile(std::abs(toDepth - md), speed, std::max(ramp, 0.0));
        p.t1 = t + p.motion.duration;
        p.frame0 = frame;
        p.housing0 = housing;
        p.travelled0 = travelled;
        if (arriveHousing) {
            p.arrive = true;
            p.housingDelta = units::wrapPi(*arriveHousing - housing);
        }
        if (hold) {
            std::uniform_real_distribution<double> phase(0.0, 2.0 * kPi);
            p.hold = hold;
            p.holdPhase1 = phase(rng);
            p.holdPhase2 = phase(rng);
            // The frame first turns to the held angle, the probe still.
            const double target =
                hold->holdToolface + holdError(*hold, p.holdPhase1, p.holdPhase2, 0.0) - housing;
            turn(units::wrapPi(target - frame), hold->turnTimePer90);
            p.t0 = t;
            p.t1 = t + p.motion.duration;
            p.frame0 = frame;
            holdSpans.emplace_back(md, toDepth);
        }
        phases.push_back(p);
        const Motion end = motionAt(p, twist, p.t1);
        t = p.t1;
        md = toDepth;
        travelled += p.motion.distance;
        housing = end.housing;
        frame = end.frameAngle;
        return true;
    }
};

double totalTravel(const SimulationSetup& setup) {
    double md = setup.startDepth, total = 0.0;
    for (const ProgrammeItem& item : setup.programme) {
        if (const auto* tr = std::get_if<Travel>(&item)) {
            total += std::abs(tr->toDepth - md);
            md = tr->toDepth;
        } else if (const auto* c = std::get_if<ContinuousSpan>(&item)) {
            total += std::abs(c->toDepth - md);
            md = c->toDepth;
        }
    }
    return total;
}

}  // namespace

std::array<double, 7> StationTruthRow::values() const {
    return {measuredDepth,
            units::radToDeg(inclination),
            units::radToDeg(azimuth),
            units::radToDeg(housingToolface),
            units::radToDeg(housingHeading),
            startTime,
            endTime};
}

std::array<double, 6> PathTruthRow::values() const {
    return {
        measuredDepth, units::radToDeg(inclination), units::radToDeg(azimuth), verticalDepth, north,
        east};
}

ProbeSimulator::ProbeSimulator(WellProfile profile, SimulationSetup setup)
    : profile_(std::move(profile)), setup_(std::move(setup)) {}

Result<Simulation> ProbeSimulator::run() const {
    const SimulationSetup& s = setup_;
    if (!(s.sampleRate > 0.0))
        return Error{"the sampling rate must be > 0 Hz"};
    if (s.programme.empty())
        return Error{"the simulation programme is empty"};
    if (!(s.startDepth >= 0.0 && s.startDepth <= profile_.lastDepth()))
        return Error{"the start depth " + depthText(s.startDepth) + " is outside the profile"};

    std::mt19937_64 rng(s.seed);
    const TwistWalk walk(totalTravel(s), s.twist.randomWalk, rng);
    const Twist twist{s.twist, walk};
    Compiler c(profile_, twist, rng, s.errors);
    c.md = s.startDepth;
    c.frame = s.startFrameAngle;
    c.housing = s.twist.initial;
    for (const ProgrammeItem& item : s.programme) {
        Result<bool> r = true;
        if (const auto* st = std::get_if<PointStation>(&item)) {
            r = c.station(*st);
        } else if (const auto* tr = std::get_if<Travel>(&item)) {
            r = c.move(tr->toDepth, tr->speed, tr->rampTime, PhaseKind::Move,
                       tr->arriveHousingToolface, nullptr);
        } else {
            const auto& span = std::get<ContinuousSpan>(item);
            r = c.move(span.toDepth, span.speed, span.rampTime, PhaseKind::Hold, std::nullopt,
                       &span);
        }
        if (!r)
            return Error{r.error()};
    }

    Simulation sim;
    sim.truth.errors = s.errors;
    // The cable depth the log reads (conventions §8): logged = true (1 + s_d) + d0. The truth is
    // given at the logged depth, with the attitude and position where the probe truly was.
    const double depthScale = 1.0 + s.errors.depthScale;
    const auto logged = [&](double md) { return md * depthScale + s.errors.depthOffset; };
    for (StationTruthRow& row : c.stations) {
        row.trueMeasuredDepth = row.measuredDepth;
        const ProfileAttitude a = profile_.attitude(row.measuredDepth);
        row.measuredDepth = logged(row.measuredDepth);
        row.inclination = a.inclination;
        row.azimuth = a.azimuth;
        row.housingHeading = units::degToRad(
            conventions::housingHeadingDeg(a.azimuth, row.frameToolface - row.frameAngle));
    }
    sim.truth.stations = std::move(c.stations);
    for (const auto& [from, to] : c.holdSpans) {
        const double step = to >= from ? 10.0 : -10.0;
        const auto n = static_cast<int>(std::floor(std::abs(to - from) / 10.0 + 1e-9));
        for (int k = 0; k <= n + 1; ++k) {
            double md = from + step * k;
            if (k == n + 1) {
                if (std::abs(to - (from + step * n)) < 1e-6)
                    break;
                md = to;
            }
            const ProfileAttitude a = profile_.attitude(md);
            const Eigen::Vector3d r = profile_.position(md);
            sim.truth.path.push_back({logged(md), a.inclination, a.azimuth, r.z(), r.x(), r.y()});
        }
    }
    // The path is the well's, one row per depth: a pass back over the same depths (an out-run)
    // adds none (the truth file's MD increases).
    std::stable_sort(
        sim.truth.path.begin(), sim.truth.path.end(),
        [](const auto& a, const auto& b) { return a.measuredDepth < b.measuredDepth; });
    sim.truth.path.erase(std::unique(sim.truth.path.begin(), sim.truth.path.end(),
                                     [](const auto& a, const auto& b) {
                                         return std::abs(a.measuredDepth - b.measuredDepth) < 1e-6;
                                     }),
                         sim.truth.path.end());

    RawLog& log = sim.log;
    log.site = s.site;
    log.probe.gyro = s.errors.calibration;
    const double dt = 1.0 / s.sampleRate;
    const double duration = c.phases.back().t1;
    const auto rows = static_cast<std::size_t>(std::floor(duration * s.sampleRate + 1e-9)) + 1;
    RawSamples& out = log.samples;
    for (auto* v : {&out.time, &out.depth, &out.gyroRate, &out.accelX, &out.accelY, &out.accelZ,
                    &out.frameAngle, &out.temperature})
        v->resize(rows);

    const EarthModel earth(s.site.latitude, s.site.groundElevation.value_or(0.0));
    const Eigen::Vector3d earthRateEnu =
        conventions::earthRateEnu(EarthModel::earthRate(), s.site.latitude);
    const double gravity = earth.normalGravity();
    SimulationTrace& trace = sim.truth.trace;
    if (s.recordTrace) {
        for (auto* v : {&trace.measuredDepth, &trace.depthRate, &trace.frameToolface,
                        &trace.housingToolface, &trace.frameAngle})
            v->resize(rows);
    }
    SensorModel sensors(s.errors, dt, s.seed ^ 0x9E3779B97F4A7C15ULL);
    std::normal_distribution<double> gauss(0.0, 1.0);

    std::size_t phase = 0;
    for (std::size_t k = 0; k < rows; ++k) {
        const double t = static_cast<double>(k) * dt;
        while (phase + 1 < c.phases.size() && t >= c.phases[phase].t1)
            ++phase;
        const Motion m = motionAt(c.phases[phase], twist, t);
        const ProfileAttitude a = profile_.attitude(m.md);
        const double sT = std::sin(a.inclination), cT = std::cos(a.inclination);
        const double sA = std::sin(a.azimuth), cA = std::cos(a.azimuth);
        const double sP = std::sin(m.frameToolface), cP = std::cos(m.frameToolface);
        const Eigen::Matrix3d cbn =
            conventions::bodyToEnu(a.azimuth, a.inclination, m.frameToolface);

        // The frame's rate relative to the Earth in frame axes (conventions §8): x = θ̇ cos ψ −
        // Ȧ sin θ sin ψ, y = −θ̇ sin ψ − Ȧ sin θ cos ψ, z = ψ̇ − Ȧ cos θ; then the Earth rate.
        // ψ̇ only matters through a misaligned input axis (m_z): taken by central difference of
        // the motion (smooth by construction).
        const double thetaDot = a.inclinationRate * m.mdRate;
        const double azimuthDot = a.azimuthRate * m.mdRate;
        double psiDot = 0.0;
        if (s.errors.misalignmentZ != 0.0) {
            constexpr double h = 1e-3;
            psiDot = (motionAt(c.phases[phase], twist, t + h).frameToolface -
                      motionAt(c.phases[phase], twist, t - h).frameToolface) /
                     (2.0 * h);
        }
        const Eigen::Vector3d relative(thetaDot * cP - azimuthDot * sT * sP,
                                       -thetaDot * sP - azimuthDot * sT * cP,
                                       psiDot - azimuthDot * cT);
        const Eigen::Vector3d trueRate = relative + cbn.transpose() * earthRateEnu;

        // Path acceleration: t'(md)·ṁd² + t·m̈d, the tangent t in NED turned to ENU.
        const double v2 = m.mdRate * m.mdRate;
        const double th1 = a.inclinationRate, az1 = a.azimuthRate;
        const double accN = (cT * cA * th1 - sT * sA * az1) * v2 + sT * cA * m.mdAccel;
        const double accE = (cT * sA * th1 + sT * cA * az1) * v2 + sT * sA * m.mdAccel;
        const double accD = -sT * th1 * v2 + cT * m.mdAccel;
        const Eigen::Vector3d specificEnu(accE, accN, -accD + gravity);
        const Eigen::Vector3d force = cbn.transpose() * specificEnu / units::kStandardGravity;

        const Eigen::Vector3d accel = sensors.accel(force);
        const double temperature = s.surfaceTemperature + s.temperatureGradient * m.md;
        out.time[k] = t;
        out.depth[k] = logged(m.md) + (s.depthNoise > 0.0 ? s.depthNoise * gauss(rng) : 0.0);
        out.gyroRate[k] = sensors.gyro(trueRate, force, t, temperature);
        out.accelX[k] = accel.x();
        out.accelY[k] = accel.y();
        out.accelZ[k] = accel.z();
        out.frameAngle[k] = sensors.frameAngle(m.frameAngle);
        out.temperature[k] = temperature;
        if (s.recordTrace) {
            trace.measuredDepth[k] = m.md;
            trace.depthRate[k] = m.mdRate;
            trace.frameToolface[k] = m.frameToolface;
            trace.housingToolface[k] = m.housing;
            trace.frameAngle[k] = m.frameAngle;
        }
    }
    return sim;
}

}  // namespace apsida::core
