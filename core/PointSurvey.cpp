#include "PointSurvey.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "Conventions.h"
#include "PositionStatistics.h"
#include "Segmenter.h"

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

std::string formatFlag(const char* format, double a, double b) {
    char buf[128];
    std::snprintf(buf, sizeof buf, format, a, b);
    return buf;
}

/// The QC flags of a solved station; `quadrantWeak` set when the sign of cos A is in doubt.
std::vector<std::string> qcFlags(const StationResult& r, const std::vector<PositionMean>& means,
                                 const EarthModel& earth, const PointSurveySettings& cfg,
                                 bool& quadrantWeak) {
    std::vector<std::string> flags;
    quadrantWeak = false;
    if (r.azimuthDefined) {
        // Near horizontal the sign of cos A rests on C / cos θ = R cos A alone: when that is within
        // 3σ of zero, A and 180° − A are both possible (a transverse gyro cannot tell them apart).
        const double psi1 = conventions::frameToolfaceFromAccel(r.state.segment<3>(kForceX));
        const Eigen::Vector2d j(std::sin(psi1), std::cos(psi1));
        const double sigmaC = std::sqrt(std::max(0.0, j.dot(r.rates.covariance * j)));
        const double rc =
            earth.horizontalRate() * std::cos(r.azimuth.value) * std::cos(r.inclination.value);
        quadrantWeak = sigmaC > 0.0 && std::abs(rc) < 3.0 * sigmaC;
        if (quadrantWeak)
            flags.push_back(
                formatFlag("quadrant: R cos A cos inc is %.1f sigma from zero; the "
                           "azimuth may be %.2f deg (180 - A)",
                           std::abs(rc) / sigmaC,
                           units::radToDeg(units::wrapTwoPi(units::kPi - r.azimuth.value))));
    }
    if (r.earthRateCheckSigma > 0.0 &&
        std::abs(r.earthRateCheck) > cfg.earthRateCheckSigmas * r.earthRateCheckSigma)
        flags.push_back(formatFlag("earth-rate: %.4f deg/h off (%.1f sigma)",
                                   units::radpsToDegph(r.earthRateCheck),
                                   std::abs(r.earthRateCheck) / r.earthRateCheckSigma));
    const auto& res = r.rates.residuals;
    for (Eigen::Index k = 0; k < res.size() && k < static_cast<Eigen::Index>(means.size()); ++k) {
        const double sigma = std::sqrt(means[static_cast<std::size_t>(k)].rateVariance);
        if (sigma > 0.0 && std::abs(res(k)) > cfg.residualSigmas * sigma) {
            flags.push_back(formatFlag("residual: position %.0f off by %.4f deg/h",
                                       static_cast<double>(k + 1), units::radpsToDegph(res(k))));
            break;
        }
    }
    return flags;
}

/// 180° − a, in [0, 2π).
double mirrored(double azimuth) {
    return units::wrapTwoPi(units::kPi - azimuth);
}

/// What the firm stations around a station say of its azimuth: the value at its MD and how far
/// it may be off (the neighbours' σ, the turn between them, and a floor for the well's own turn).
struct NeighbourAzimuth {
    double value = 0.0;   ///< [rad]
    double spread = 0.0;  ///< 1σ-like allowance [rad]
};

/// Between two firm neighbours the azimuth is interpolated in MD and may be off by the turn
/// between them (at least 5°); beside one it is that station's and may be off by 10°.
constexpr double kTwoSidedFloor = 5.0 * units::kPi / 180.0;
constexpr double kOneSidedFloor = 10.0 * units::kPi / 180.0;

std::optional<NeighbourAzimuth> neighbourAzimuth(const std::vector<StationReport>& reports,
                                                 std::size_t i) {
    const auto firm = [&](std::size_t k) {
        return reports[k].ok && reports[k].result->azimuthDefined && !reports[k].quadrantWeak;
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
    if (!above || !below) {
        const AngleEstimate& only = reports[above ? *above : *below].result->azimuth;
        return NeighbourAzimuth{only.value, std::max(kOneSidedFloor, only.sigma)};
    }
    const AngleEstimate& a0 = reports[*above].result->azimuth;
    const AngleEstimate& a1 = reports[*below].result->azimuth;
    const double md0 = reports[*above].segment.depth, md1 = reports[*below].segment.depth;
    const double md = reports[i].segment.depth;
    const double f = md1 > md0 ? std::clamp((md - md0) / (md1 - md0), 0.0, 1.0) : 0.5;
    const double turn = std::remainder(a1.value - a0.value, 2.0 * units::kPi);
    return NeighbourAzimuth{units::wrapTwoPi(a0.value + f * turn),
                            std::max({kTwoSidedFloor, std::abs(turn), a0.sigma, a1.sigma})};
}

}  // namespace

void resolveQuadrants(std::vector<StationReport>& reports) {
    for (std::size_t i = 0; i < reports.size(); ++i) {
        StationReport& r = reports[i];
        if (!r.ok || !r.quadrantWeak)
            continue;
        const std::optional<NeighbourAzimuth> expected = neighbourAzimuth(reports, i);
        if (!expected)
            continue;
        StationResult& s = *r.result;
        const double a = s.azimuth.value, b = mirrored(a);
        const double offA = std::abs(std::remainder(a - expected->value, 2.0 * units::kPi));
        const double offB = std::abs(std::remainder(b - expected->value, 2.0 * units::kPi));
        // Mirror only when the neighbours tell the branches apart: the formula's branch lies
        // farther from them than the mirror by 3σ of both (the station's and the neighbours').
        const double margin = 3.0 * std::hypot(s.azimuth.sigma, expected->spread);
        char note[200];
        if (offA - offB > margin) {
            for (AngleEstimate* e : {&s.azimuth, &s.azimuthSin, &s.azimuthTg, &s.azimuthMl})
                e->value = mirrored(e->value);
            s.housingHeading.value = units::wrapTwoPi(s.housingHeading.value + (b - a));
            r.quadrantMirrored = true;
            std::snprintf(note, sizeof note,
                          "quadrant: %.2f deg taken for %.2f deg, nearer the neighbouring "
                          "stations' %.2f deg",
                          units::radToDeg(b), units::radToDeg(a), units::radToDeg(expected->value));
        } else {
            std::snprintf(note, sizeof note,
                          "quadrant: %.2f deg kept (the neighbouring stations give %.2f deg, the "
                          "mirror %.2f deg is not nearer by %.1f deg)",
                          units::radToDeg(a), units::radToDeg(expected->value), units::radToDeg(b),
                          units::radToDeg(margin));
        }
        r.flags.emplace_back(note);
    }
}

PositionMean positionMean(const RawSamples& s, const PositionSegment& p) {
    std::vector<double> scratch;
    scratch.reserve(p.end - p.begin);
    PositionMean m;
    m.frameAngle = p.frameAngle;
    const MeanWithVariance time = curveMean(s.time, p.begin, p.end, scratch);
    m.time = time.mean;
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
                                         const PointSurveySettings& cfg) {
    StationSettings stationSettings = cfg.station;
    stationSettings.gyro = log.probe.gyro;
    const EarthModel earth(log.site.latitude, log.site.groundElevation.value_or(0.0));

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
            report.reason = user.excluded ? "excluded by the user" : seg.reason;
            reports.push_back(std::move(report));
            continue;
        }
        std::string userNote;
        for (std::size_t k = 0; k < seg.positions.size(); ++k) {
            if (std::find(user.excludedPositions.begin(), user.excludedPositions.end(), k) !=
                user.excludedPositions.end()) {
                userNote += (userNote.empty() ? "position " : ", ") + std::to_string(k + 1);
                continue;
            }
            report.positions.push_back(positionMean(log.samples, seg.positions[k]));
        }
        if (!userNote.empty()) {
            // The kept positions are the station's now: its segment lists only those.
            StationSegment kept = seg;
            kept.positions.clear();
            for (std::size_t k = 0; k < seg.positions.size(); ++k)
                if (std::find(user.excludedPositions.begin(), user.excludedPositions.end(), k) ==
                    user.excludedPositions.end())
                    kept.positions.push_back(seg.positions[k]);
            report.segment = kept;
            userNote += " excluded by the user; ";
        }
        StationSettings own = stationSettings;
        if (user.formula) {
            own.formula = *user.formula;
            userNote += "formula set by the user; ";
        }
        double magnitude = 0.0;
        for (const PositionMean& m : report.positions)
            magnitude += m.specificForce.norm() / static_cast<double>(report.positions.size());
        report.gravityError = magnitude - earth.gravityRatio();
        Result<StationResult> solved = solveStation(report.positions, earth, own);
        if (!solved) {
            report.reason = userNote + solved.error();
        } else {
            report.ok = true;
            report.reason = userNote + solved->reason;
            report.flags = qcFlags(*solved, report.positions, earth, cfg, report.quadrantWeak);
            if (std::abs(report.gravityError) > cfg.gravityTolerance)
                report.flags.push_back(
                    formatFlag("gravity: %.2f mg off the normal gravity (limit %.2f)",
                               report.gravityError * 1e3, cfg.gravityTolerance * 1e3));
            report.result = std::move(solved).value();
        }
        reports.push_back(std::move(report));
    }
    if (cfg.quadrantFromNeighbours)
        resolveQuadrants(reports);
    return reports;
}

Result<PointSurvey> processPointSurvey(const RawLog& log, const PointSurveySettings& cfg) {
    Result<Segmentation> seg = segmentRawLog(log.samples, cfg.segmentation);
    if (!seg)
        return Error{seg.error()};
    PointSurvey survey;
    survey.segmentation = std::move(seg).value();
    survey.stations = solveStations(log, survey.segmentation, cfg);
    return survey;
}

}  // namespace apsida::core
