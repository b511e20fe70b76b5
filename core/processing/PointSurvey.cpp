#include "core/processing/PointSurvey.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "core/base/Conventions.h"
#include "core/station/ErrorPropagation.h"
#include "core/station/PositionStatistics.h"

namespace apsida::core {

namespace {

/// Mean and variance of one curve over [begin, end), NULLs skipped.
MeanWithVariance curveMean(const std::vector<double>& curve, std::size_t begin, std::size_t end,
                           std::vector<double>& scratch) {
    scratch.clear();
    for (std::size_t i = begin; i < end; ++i)
        if (std::isfinite(curve[i]))
            scratch.push_back(curve[i]);
    return meanWithVariance(scratch);
}

}  // namespace

double quadrantSignificance(const StationResult& r, const EarthModel& earth) {
    // σ of C over the whole state — the gyro noise, the misalignment, the residual g-sensitivity,
    // the accelerometers through ψ1 —, not the gyro noise alone: an optimistic σ would call a
    // weak station firm.
    const auto c = [](const StateVector& s) { return stationGeometry(s).c; };
    const auto j = angleJacobian(c, r.state);
    const double sigmaC = std::sqrt(std::max(0.0, (j * r.covariance * j.transpose())(0, 0)));
    const double rc =
        earth.horizontalRate() * std::cos(r.azimuth.value) * std::cos(r.inclination.value);
    return sigmaC > 0.0 ? std::abs(rc) / sigmaC : std::numeric_limits<double>::infinity();
}

namespace {

/// The QC flags of a solved station (after the quadrant rule).
Messages qcFlags(const StationReport& report, const EarthModel& earth,
                 const PointSurveySettings& cfg) {
    const StationResult& r = *report.result;
    const std::vector<PositionMean>& means = report.positions;
    Messages flags;
    if (report.quadrantWeak) {
        flags.push_back(
            {r.quadrantMirrored ? MessageKind::QuadrantWeakMirrored : MessageKind::QuadrantWeak,
             {quadrantSignificance(r, earth),
              units::radToDeg(units::wrapTwoPi(units::kPi - r.azimuth.value))}});
    }
    if (!report.quadrantNote.empty())
        flags.push_back(report.quadrantNote);
    if (r.earthRateCheckSigma > 0.0 &&
        std::abs(r.earthRateCheck) > cfg.earthRateCheckSigmas * r.earthRateCheckSigma)
        flags.push_back({MessageKind::EarthRateCheck,
                         {units::radpsToDegph(r.earthRateCheck),
                          std::abs(r.earthRateCheck) / r.earthRateCheckSigma}});
    if (r.rates.maxAngleOffNominal > cfg.angleOffNominalLimit)
        flags.push_back({MessageKind::AnglesOffNominal,
                         {units::radToDeg(r.rates.maxAngleOffNominal),
                          units::radToDeg(cfg.angleOffNominalLimit)}});
    const auto& res = r.rates.residuals;
    for (Eigen::Index k = 0; k < res.size() && k < static_cast<Eigen::Index>(means.size()); ++k) {
        const double sigma = std::sqrt(means[static_cast<std::size_t>(k)].rateVariance);
        if (sigma > 0.0 && std::abs(res(k)) > cfg.residualSigmas * sigma) {
            flags.push_back({MessageKind::RateResidual,
                             {static_cast<double>(k + 1), units::radpsToDegph(res(k))}});
            break;
        }
    }
    return flags;
}

/// What the firm stations around a station say of its azimuth: the value at its MD, the
/// neighbours' own σ, and a bound on how far the well may have turned from it.
struct NeighbourAzimuth {
    double value = 0.0;  ///< [rad]
    double sigma = 0.0;  ///< the neighbours' σ_A [rad]
    double turn = 0.0;   ///< bound on the well's turn between them and the station [rad]
};

/// The turn bound: the turn between two firm neighbours, 1°/10 m of MD to the farther one (a turn
/// rate a drilled well rarely exceeds), at least 10° (15° beside one neighbour), so that a far
/// neighbour — the last build station above a horizontal lateral — cannot overrule the station's
/// own formula, nor can neighbours near A = 90°, where the two branches lie close.
constexpr double kTwoSidedFloor = 10.0 * units::kPi / 180.0;
constexpr double kOneSidedFloor = 15.0 * units::kPi / 180.0;
constexpr double kTurnPerMetre = 0.1 * units::kPi / 180.0;

std::optional<NeighbourAzimuth> neighbourAzimuth(const std::vector<StationReport>& reports,
                                                 std::size_t i) {
    const auto firm = [&](std::size_t k) {
        return reports[k].ok && reports[k].result->azimuthDefined &&
               (!reports[k].quadrantWeak || reports[k].quadrantByUser);
    };
    std::optional<std::size_t> above, below;
    for (std::size_t k = i; k-- > 0;)
        if (firm(k)) {
            above = k;
            break;
        }
    for (std::size_t k = i + 1; k < reports.size(); ++k)
        if (firm(k)) {
            below = k;
            break;
        }
    if (!above && !below)
        return std::nullopt;
    const double md = reports[i].segment.depth;
    if (!above || !below) {
        const StationReport& only = reports[above ? *above : *below];
        const double reach = kTurnPerMetre * std::abs(only.segment.depth - md);
        return NeighbourAzimuth{only.result->azimuth.value, only.result->azimuth.sigma,
                                std::max(kOneSidedFloor, reach)};
    }
    const AngleEstimate& a0 = reports[*above].result->azimuth;
    const AngleEstimate& a1 = reports[*below].result->azimuth;
    // In time order: on an out-run MD decreases from `above` to `below`.
    const double md0 = reports[*above].segment.depth, md1 = reports[*below].segment.depth;
    const double f = md1 != md0 ? std::clamp((md - md0) / (md1 - md0), 0.0, 1.0) : 0.5;
    const double turn = std::remainder(a1.value - a0.value, 2.0 * units::kPi);
    const double reach = kTurnPerMetre * std::max(std::abs(md - md0), std::abs(md1 - md));
    return NeighbourAzimuth{units::wrapTwoPi(a0.value + f * turn), std::max(a0.sigma, a1.sigma),
                            std::max({kTwoSidedFloor, std::abs(turn), reach})};
}

}  // namespace

std::string_view toString(QuadrantChoice choice) {
    return choice == QuadrantChoice::Mirror ? "mirror" : "formula";
}

Result<QuadrantChoice> quadrantChoiceFromString(std::string_view name) {
    if (name == "formula")
        return QuadrantChoice::Formula;
    if (name == "mirror")
        return QuadrantChoice::Mirror;
    std::string message(1, '\'');
    message.append(name);
    message.append("' is not a quadrant choice (formula, mirror)");
    return Error{std::move(message)};
}

void resolveQuadrants(std::vector<StationReport>& reports) {
    for (std::size_t i = 0; i < reports.size(); ++i) {
        StationReport& r = reports[i];
        if (!r.ok || !r.quadrantWeak || r.quadrantByUser)
            continue;
        const std::optional<NeighbourAzimuth> expected = neighbourAzimuth(reports, i);
        if (!expected)
            continue;
        StationResult& s = *r.result;
        const double a = s.azimuth.value, b = units::wrapTwoPi(units::kPi - a);
        const double offA = std::abs(std::remainder(a - expected->value, 2.0 * units::kPi));
        const double offB = std::abs(std::remainder(b - expected->value, 2.0 * units::kPi));
        // Mirror only when the neighbours tell the branches apart: the formula's branch lies
        // farther from them than the mirror by 3σ of both (the station's and the neighbours') plus
        // the bound on the well's turn.
        const double margin = 3.0 * std::hypot(s.azimuth.sigma, expected->sigma) + expected->turn;
        if (offA - offB > margin) {
            mirrorQuadrant(s);
            r.quadrantNote = {
                MessageKind::QuadrantTaken,
                {units::radToDeg(b), units::radToDeg(a), units::radToDeg(expected->value)}};
        } else {
            r.quadrantNote = {MessageKind::QuadrantKept,
                              {units::radToDeg(a), units::radToDeg(expected->value),
                               units::radToDeg(b), units::radToDeg(margin)}};
        }
    }
}

PositionMean positionMean(const RawSamples& s, const PositionSegment& p) {
    std::vector<double> scratch;
    scratch.reserve(p.end - p.begin);
    PositionMean m;
    m.frameAngle = p.frameAngle;
    const MeanWithVariance time = curveMean(s.time, p.begin, p.end, scratch);
    m.time = time.mean;
    m.duration = p.end > p.begin ? s.time[p.end - 1] - s.time[p.begin] : 0.0;
    const MeanWithVariance rate = curveMean(s.gyroRate, p.begin, p.end, scratch);
    m.rate = rate.mean;
    m.rateVariance = rate.varianceOfMean;
    m.samples = static_cast<int>(scratch.size());
    const std::vector<double>* axes[3] = {&s.accelX, &s.accelY, &s.accelZ};
    for (int a = 0; a < 3; ++a) {
        const MeanWithVariance f = curveMean(*axes[a], p.begin, p.end, scratch);
        m.specificForce(a) = f.mean;
        m.specificForceVariance(a) = f.varianceOfMean;
    }
    return m;
}

std::vector<StationReport> solveStations(const RawLog& log, const Segmentation& segmentation,
                                         const PointSurveySettings& cfg, const EarthModel& earth) {
    StationSettings stationSettings = cfg.station;
    stationSettings.gyro = log.probe.gyro;

    std::vector<StationReport> reports;
    reports.reserve(segmentation.stations.size());
    for (std::size_t index = 0; index < segmentation.stations.size(); ++index) {
        const StationSegment& seg = segmentation.stations[index];
        const auto found = cfg.overrides.find(index);
        const StationOverride none;
        const StationOverride& user = found != cfg.overrides.end() ? found->second : none;
        StationReport report;
        report.segment = seg;
        if (seg.rejected || user.excluded) {
            report.reason = {user.excluded ? Message(MessageKind::ExcludedByUser) : seg.reason};
            reports.push_back(std::move(report));
            continue;
        }
        Messages userNote;
        std::vector<double> excludedPositions;
        for (std::size_t k = 0; k < seg.positions.size(); ++k) {
            if (std::find(user.excludedPositions.begin(), user.excludedPositions.end(), k) !=
                user.excludedPositions.end()) {
                excludedPositions.push_back(static_cast<double>(k + 1));
                continue;
            }
            report.positions.push_back(positionMean(log.samples, seg.positions[k]));
        }
        if (!excludedPositions.empty()) {
            // The kept positions are the station's now: its segment lists only those.
            StationSegment kept = seg;
            kept.positions.clear();
            for (std::size_t k = 0; k < seg.positions.size(); ++k)
                if (std::find(user.excludedPositions.begin(), user.excludedPositions.end(), k) ==
                    user.excludedPositions.end())
                    kept.positions.push_back(seg.positions[k]);
            report.segment = kept;
            userNote.emplace_back(MessageKind::PositionsExcludedByUser, excludedPositions);
        }
        StationSettings own = stationSettings;
        if (user.formula) {
            own.formula = *user.formula;
            userNote.emplace_back(MessageKind::FormulaSetByUser);
        }
        if (user.quadrant)
            userNote.emplace_back(MessageKind::QuadrantSetByUser);
        double magnitude = 0.0;
        for (const PositionMean& m : report.positions)
            magnitude += m.specificForce.norm() / static_cast<double>(report.positions.size());
        report.gravityError = magnitude - earth.gravityRatio();
        Result<StationResult> solved = solveStation(report.positions, earth, own);
        report.reason = std::move(userNote);
        if (!solved) {
            report.reason.push_back(solved.errorMessage());
        } else {
            report.ok = true;
            report.reason.push_back(solved->reason);
            report.quadrantWeak =
                solved->azimuthDefined && quadrantSignificance(*solved, earth) < 3.0;
            report.result = std::move(solved).value();
            if (user.quadrant && report.result->azimuthDefined) {
                report.quadrantByUser = true;
                const double formulas = report.result->azimuth.value;
                if (*user.quadrant == QuadrantChoice::Mirror)
                    mirrorQuadrant(*report.result);
                report.quadrantNote = {
                    *user.quadrant == QuadrantChoice::Mirror ? MessageKind::QuadrantUserMirror
                                                             : MessageKind::QuadrantUserFormula,
                    {units::radToDeg(report.result->azimuth.value),
                     units::radToDeg(*user.quadrant == QuadrantChoice::Mirror
                                         ? formulas
                                         : units::wrapTwoPi(units::kPi - formulas))}};
            }
        }
        reports.push_back(std::move(report));
    }
    if (cfg.quadrantFromNeighbours)
        resolveQuadrants(reports);
    // A mirrored quadrant is an error of its full size (180° − 2A): its chance goes into σ, so the
    // stated accuracy holds where the sign of cos A is uncertain (not after the user set it). The
    // chance: the sign of C alone gives the formulas' branch Φ(−z) of being wrong (z: how many σ
    // of C it stands from zero); the firm neighbouring stations, where there are any, weigh the
    // two branches by how far each lies from them (their σ, the station's and half the turn bound
    // as one σ: the bound is taken as 2σ of what the well may turn).
    std::vector<double> wrong(reports.size(), 0.0);
    for (std::size_t i = 0; i < reports.size(); ++i) {
        const StationReport& report = reports[i];
        if (!report.ok || !report.result || !report.result->azimuthDefined || report.quadrantByUser)
            continue;
        const StationResult& r = *report.result;
        const double formulasWrong =
            0.5 * std::erfc(quadrantSignificance(r, earth) / std::sqrt(2.0));
        const double prior = r.quadrantMirrored ? 1.0 - formulasWrong : formulasWrong;
        wrong[i] = prior;
        if (const std::optional<NeighbourAzimuth> n = neighbourAzimuth(reports, i)) {
            const double a = r.azimuth.value, b = units::wrapTwoPi(units::kPi - a);
            const double offA = std::remainder(a - n->value, 2.0 * units::kPi);
            const double offB = std::remainder(b - n->value, 2.0 * units::kPi);
            const double s2 =
                r.azimuth.sigma * r.azimuth.sigma + n->sigma * n->sigma + 0.25 * n->turn * n->turn;
            const double ratio = std::exp(-(offB * offB - offA * offA) / (2.0 * s2));
            wrong[i] = prior * ratio / (prior * ratio + (1.0 - prior));
        }
    }
    for (std::size_t i = 0; i < reports.size(); ++i) {
        if (!(wrong[i] > 0.0))
            continue;
        StationResult& r = *reports[i].result;
        const double mirror = std::remainder(units::kPi - 2.0 * r.azimuth.value, 2.0 * units::kPi);
        r.quadrantVariance = wrong[i] * mirror * mirror;
        r.azimuth.sigma = std::sqrt(r.azimuth.sigma * r.azimuth.sigma + r.quadrantVariance);
    }
    // The flags last: the quadrant rule can move an azimuth and with it the Earth-rate check.
    for (StationReport& report : reports) {
        if (!report.ok)
            continue;
        report.flags = qcFlags(report, earth, cfg);
        if (std::abs(report.gravityError) > cfg.gravityTolerance)
            report.flags.push_back({MessageKind::GravityCheck,
                                    {report.gravityError * 1e3, cfg.gravityTolerance * 1e3}});
    }
    return reports;
}

}  // namespace apsida::core
