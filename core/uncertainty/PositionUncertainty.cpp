#include "core/uncertainty/PositionUncertainty.h"

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>

#include "core/uncertainty/WeightingFunctions.h"

namespace apsida::core {
namespace {

using Matrix3 = Eigen::Matrix3d;
using Vector3 = Eigen::Vector3d;

Vector3 direction(double inc, double az) {
    return {std::sin(inc) * std::cos(az), std::sin(inc) * std::sin(az), std::cos(inc)};
}

/// ∂Δr/∂p of the courses either side of every station (balanced tangential, SPE 67616 eqs 3–4):
/// before[k] = ∂Δr_k/∂p_k (the course ending at k), after[k] = ∂Δr_{k+1}/∂p_k; columns MD, I, A.
struct CourseDerivatives {
    std::vector<Matrix3> before;
    std::vector<Matrix3> after;
    std::vector<double> courseBefore;  ///< L_k [m]
    std::vector<double> courseAfter;   ///< L_{k+1} [m]
};

CourseDerivatives courseDerivatives(std::span<const TrajectoryPoint> path) {
    const std::size_t n = path.size();
    CourseDerivatives d;
    d.before.assign(n, Matrix3::Zero());
    d.after.assign(n, Matrix3::Zero());
    d.courseBefore.assign(n, 0.0);
    d.courseAfter.assign(n, 0.0);
    std::vector<Vector3> t(n), dtdI(n), dtdA(n);
    for (std::size_t k = 0; k < n; ++k) {
        const double inc = path[k].station.inclination;
        const double az = path[k].station.azimuth;
        t[k] = direction(inc, az);
        dtdI[k] =
            Vector3(std::cos(inc) * std::cos(az), std::cos(inc) * std::sin(az), -std::sin(inc));
        dtdA[k] = Vector3(-std::sin(inc) * std::sin(az), std::sin(inc) * std::cos(az), 0.0);
    }
    for (std::size_t k = 1; k < n; ++k) {
        const double l = path[k].station.measuredDepth - path[k - 1].station.measuredDepth;
        d.courseBefore[k] = l;
        d.courseAfter[k - 1] = l;
        d.before[k].col(0) = 0.5 * (t[k - 1] + t[k]);
        d.before[k].col(1) = 0.5 * l * dtdI[k];
        d.before[k].col(2) = 0.5 * l * dtdA[k];
        d.after[k - 1].col(0) = -0.5 * (t[k - 1] + t[k]);
        d.after[k - 1].col(1) = 0.5 * l * dtdI[k - 1];
        d.after[k - 1].col(2) = 0.5 * l * dtdA[k - 1];
    }
    return d;
}

WeightStation weightStation(const TrajectoryPoint& p) {
    return {p.station.measuredDepth, p.station.inclination, p.station.azimuth, p.verticalDepth};
}

/// The station where the survey crosses inclination `gate` upwards between a and b (a.inc ≤ gate <
/// b.inc): the direction by great-circle interpolation, so that an azimuth left at zero on a
/// vertical station does not leak into the crossing; depth and TVD by the same fraction.
WeightStation crossing(const TrajectoryPoint& a, const TrajectoryPoint& b, double gate) {
    const Vector3 va = direction(a.station.inclination, a.station.azimuth);
    const Vector3 vb = direction(b.station.inclination, b.station.azimuth);
    const double omega = std::acos(std::clamp(va.dot(vb), -1.0, 1.0));
    const auto at = [&](double f) -> Vector3 {
        if (omega < 1e-12)
            return va;
        return (std::sin((1.0 - f) * omega) * va + std::sin(f * omega) * vb) / std::sin(omega);
    };
    double lo = 0.0;
    double hi = 1.0;
    const double targetVertical = std::cos(gate);
    for (int i = 0; i < 60; ++i) {  // the vertical component falls monotonically from a to b
        const double mid = 0.5 * (lo + hi);
        if (at(mid).z() > targetVertical)
            lo = mid;
        else
            hi = mid;
    }
    const double f = 0.5 * (lo + hi);
    const Vector3 v = at(f);
    WeightStation s;
    s.inclination = gate;
    s.azimuth = std::hypot(v.x(), v.y()) > 1e-12 ? units::wrapTwoPi(std::atan2(v.y(), v.x()))
                                                 : b.station.azimuth;
    s.measuredDepth =
        a.station.measuredDepth + f * (b.station.measuredDepth - a.station.measuredDepth);
    s.verticalDepth = a.verticalDepth + f * (b.verticalDepth - a.verticalDepth);
    return s;
}

struct TermWeights {
    std::vector<Weight> weights;
    std::vector<int> section;  ///< stations with the same id share one systematic realisation
};

class TermEvaluator {
  public:
    TermEvaluator(const ErrorModel& model, std::span<const TrajectoryPoint> path, double latitude)
        : model_(model), path_(path), latitude_(latitude) {}

    Result<TermWeights> operator()(const ErrorTerm& term) const {
        const std::size_t n = path_.size();
        TermWeights out;
        out.weights.assign(n, Weight{});
        out.section.assign(n, 0);
        const InclinationGate& gate = term.gate;
        if (isRecurrence(term.function)) {
            double state = 0.0;
            for (std::size_t k = 0; k < n; ++k) {
                const double inc = path_[k].station.inclination;
                if (inc >= gate.minimum && inc <= gate.maximum) {
                    const auto next = recurrenceStep(term.function, state, context(k));
                    if (!next)
                        return Error{term.name + ": " + next.error()};
                    state = *next;
                } else if (!(inc > gate.maximum &&
                             gate.carry == InclinationGate::Carry::AboveMaximum)) {
                    state = 0.0;  // the continuous survey is not running here
                }
                out.weights[k].dia = Vector3(0.0, 0.0, state);
            }
            // A random walk starts afresh at every re-initialisation (ISCWSA Rev 5 eqs 44–46).
            if (term.function == WeightingFunction::GxyRandomWalk &&
                model_.parameters.staticEndInclination)
                out.section = sections(*model_.parameters.staticEndInclination);
            return out;
        }

        const bool perSection = model_.parameters.staticEndInclination.has_value();
        const double carryGate =
            gate.carry == InclinationGate::Carry::OnlyCarried ? gate.minimum : gate.maximum;
        std::vector<int> runs;
        std::vector<Weight> carried;  // per run of inc > carryGate
        if (gate.carry != InclinationGate::Carry::None) {
            runs = sections(carryGate);
            int count = 0;
            for (int r : runs)
                count = std::max(count, r + 1);
            carried.resize(static_cast<std::size_t>(count));
            int done = -1;
            for (std::size_t k = 0; k < n; ++k) {
                if (runs[k] < 0 || runs[k] <= done)
                    continue;
                done = runs[k];
                WeightContext c = context(k);
                if (k > 0)
                    c.station = crossing(path_[k - 1], path_[k], carryGate);
                auto w = evaluate(term, c);
                if (!w)
                    return Error{w.error()};
                // Without re-initialisation the first initialisation holds for the whole survey.
                carried[static_cast<std::size_t>(done)] =
                    perSection || done == 0 ? *w : carried.front();
            }
        }
        for (std::size_t k = 0; k < n; ++k) {
            const double inc = path_[k].station.inclination;
            switch (gate.carry) {
                case InclinationGate::Carry::None:
                    if (inc >= gate.minimum && inc <= gate.maximum) {
                        auto w = evaluate(term, context(k));
                        if (!w)
                            return Error{w.error()};
                        out.weights[k] = *w;
                    }
                    break;
                case InclinationGate::Carry::AboveMaximum:
                    if (runs[k] >= 0) {
                        out.weights[k] = carried[static_cast<std::size_t>(runs[k])];
                    } else if (inc >= gate.minimum) {
                        auto w = evaluate(term, context(k));
                        if (!w)
                            return Error{w.error()};
                        out.weights[k] = *w;
                    }
                    break;
                case InclinationGate::Carry::OnlyCarried:
                    if (runs[k] >= 0)
                        out.weights[k] = carried[static_cast<std::size_t>(runs[k])];
                    break;
            }
        }
        // The initialisation of a random term is drawn afresh at every re-initialisation.
        if (gate.carry == InclinationGate::Carry::OnlyCarried && perSection)
            out.section = runs;
        return out;
    }

  private:
    Result<Weight> evaluate(const ErrorTerm& term, const WeightContext& c) const {
        auto w = evaluateWeight(term.function, c);
        if (!w)
            return Error{term.name + ": " + w.error()};
        const Weight& v = *w;
        if (!v.dia.allFinite() || (v.singularNev && !v.singularNev->allFinite()) ||
            (v.courseNev && !v.courseNev->allFinite())) {
            std::ostringstream s;
            s << term.name << ": " << weightingFunctionName(term.function)
              << " is not finite at MD " << c.station.measuredDepth << " m";
            return Error{s.str()};
        }
        return w;
    }

    WeightContext context(std::size_t k) const {
        WeightContext c;
        c.station = weightStation(path_[k]);
        if (k > 0)
            c.previous = weightStation(path_[k - 1]);
        c.latitude = latitude_;
        c.tool = model_.parameters;
        return c;
    }

    /// Maximal runs of stations with inclination above gate, numbered 0, 1, …; −1 elsewhere.
    std::vector<int> sections(double gate) const {
        std::vector<int> id(path_.size(), -1);
        int next = -1;
        bool inside = false;
        for (std::size_t k = 0; k < path_.size(); ++k) {
            const bool above = path_[k].station.inclination > gate;
            if (above && !inside)
                ++next;
            inside = above;
            if (above)
                id[k] = next;
        }
        return id;
    }

    const ErrorModel& model_;
    std::span<const TrajectoryPoint> path_;
    double latitude_;
};

}  // namespace

Result<PositionUncertainty> propagateErrorModel(const ErrorModel& model,
                                                std::span<const TrajectoryPoint> trajectory,
                                                double latitude, bool keepPerTerm) {
    const std::size_t n = trajectory.size();
    if (n == 0)
        return Error{"uncertainty: the survey has no stations"};
    if (!(std::abs(latitude) < units::kPi / 2.0))
        return Error{"uncertainty: the latitude must lie strictly between -90 and 90 deg"};
    for (const TrajectoryPoint& p : trajectory) {
        if (p.station.inclination > model.parameters.maximumInclination + 1e-12) {
            std::ostringstream s;
            s << "uncertainty: inclination " << units::radToDeg(p.station.inclination)
              << " deg at MD " << p.station.measuredDepth << " m is beyond the range of model "
              << model.name << " (" << units::radToDeg(model.parameters.maximumInclination)
              << " deg)";
            return Error{s.str()};
        }
    }
    const CourseDerivatives d = courseDerivatives(trajectory);
    const TermEvaluator evaluateTerm(model, trajectory, latitude);

    PositionUncertainty result;
    result.covariance.assign(n, Matrix3::Zero());
    if (keepPerTerm)
        result.perTerm.reserve(model.terms.size());
    std::vector<Matrix3> termCovariance(n);
    for (const ErrorTerm& term : model.terms) {
        auto weights = evaluateTerm(term);
        if (!weights)
            return Error{weights.error()};
        const TermWeights& tw = *weights;
        const bool random = term.mode == PropagationMode::Random;
        Matrix3 randomSum = Matrix3::Zero();
        Matrix3 closedSections = Matrix3::Zero();
        Vector3 open = Vector3::Zero();
        int section = tw.section.front();
        for (std::size_t k = 0; k < n; ++k) {
            const Weight& w = tw.weights[k];
            Vector3 eStar;  // the error at k from station k's own weight, on the course ending at k
            Vector3 e;      // the same on both courses around k (for the stations below)
            if (w.courseNev) {
                eStar = *w.courseNev;
                e = eStar;
            } else if (w.singularNev) {
                eStar = d.before[k].col(0) * w.dia.x() + 0.5 * d.courseBefore[k] * *w.singularNev;
                e = eStar + d.after[k].col(0) * w.dia.x() + 0.5 * d.courseAfter[k] * *w.singularNev;
            } else {
                eStar = d.before[k] * w.dia;
                e = eStar + d.after[k] * w.dia;
            }
            eStar *= term.magnitude;
            e *= term.magnitude;
            if (random) {
                termCovariance[k] = randomSum + eStar * eStar.transpose();
                randomSum += e * e.transpose();
            } else {
                if (tw.section[k] != section) {
                    closedSections += open * open.transpose();
                    open.setZero();
                    section = tw.section[k];
                }
                const Vector3 v = open + eStar;
                termCovariance[k] = closedSections + v * v.transpose();
                open += e;
            }
            result.covariance[k] += termCovariance[k];
        }
        if (keepPerTerm)
            result.perTerm.push_back(termCovariance);
    }
    return result;
}

}  // namespace apsida::core
