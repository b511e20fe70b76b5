#include "core/processing/RunUncertainty.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/base/Units.h"
#include "core/station/AzimuthFormulas.h"
#include "core/station/StationState.h"

namespace apsida::core {
namespace {

/// The station report a survey point came from (same depth, same middle time).
const StationReport* stationOf(const PointSurvey& point, const SurveyPoint& p) {
    for (const StationReport& st : point.stations) {
        if (!st.ok || !st.result)
            continue;
        const double middle = 0.5 * (st.segment.startTime + st.segment.endTime);
        if (std::abs(st.segment.depth - p.station.measuredDepth) < 1e-9 &&
            std::abs(middle - p.time) < 1e-6)
            return &st;
    }
    return nullptr;
}

/// ∂A/∂x_index of the station's formula at its state, numerically; of the azimuth reported, so
/// with the opposite sign when the station took the mirror branch (A' = π − A).
double azimuthDerivative(const StationResult& r, Eigen::Index index) {
    const auto formula = [&r](const StateVector& x) {
        return r.formula == AzimuthFormula::Tg ? azimuthTg(x) : azimuthSin(x);
    };
    const double step = index == kGyroScale ? 1e-6 : 1e-7;
    StateVector plus = r.state, minus = r.state;
    plus(index) += step;
    minus(index) -= step;
    const double slope = units::wrapPi(formula(plus) - formula(minus)) / (2.0 * step);
    return r.quadrantMirrored ? -slope : slope;
}

}  // namespace

Result<OneAxisBudget> oneAxisBudget(const ProcessedRun& run, const OneAxisSettings& settings) {
    const std::vector<SurveyPoint>& survey = run.run.survey;
    const std::size_t n = survey.size();
    if (n == 0)
        return Error{"the run has no survey points", {MessageKind::RunNoSurveyPoints}};
    OneAxisBudget b;
    b.survey = surveyStations(survey);
    b.randomAzimuth.assign(n, 0.0);
    b.randomInclination.assign(n, 0.0);
    OneAxisErrorSource scale{"gyro-scale", std::vector<double>(n, 0.0),
                             std::vector<double>(n, 0.0)};
    OneAxisErrorSource latitude{"latitude", std::vector<double>(n, 0.0),
                                std::vector<double>(n, 0.0)};

    std::vector<SurveySource> sources;
    for (const SurveyPoint& p : survey)
        sources.push_back(p.source);
    const std::vector<int> group =
        settings.correlatedSpans ? spanGroups(sources) : std::vector<int>(n, -1);
    const int groups = group.empty() ? 0 : *std::max_element(group.begin(), group.end()) + 1;
    std::vector<OneAxisErrorSource> spans(static_cast<std::size_t>(groups));
    for (int g = 0; g < groups; ++g)
        spans[static_cast<std::size_t>(g)] = {"span " + std::to_string(g + 1) + " azimuth",
                                              std::vector<double>(n, 0.0),
                                              std::vector<double>(n, 0.0)};
    // The span's inclination error is a source of its own: the accelerometers' residual bias has
    // nothing to do with the closure's azimuth error (one source for both would make them fully
    // correlated and the plan ellipse flat). Its size: the σ_θ of the span's start station (the
    // accelerometers' fit there), which RunSurvey gives every continuous point.
    std::vector<OneAxisErrorSource> spanTilts(static_cast<std::size_t>(groups));
    for (int g = 0; g < groups; ++g)
        spanTilts[static_cast<std::size_t>(g)] = {"span " + std::to_string(g + 1) + " inclination",
                                                  std::vector<double>(n, 0.0),
                                                  std::vector<double>(n, 0.0)};

    for (std::size_t i = 0; i < n; ++i) {
        const SurveyPoint& p = survey[i];
        const double sigmaA = p.azimuthDefined ? p.azimuthSigma : 0.0;
        double sigmaTheta = p.inclinationSigma;
        double sharedScale = 0.0, sharedLatitude = 0.0;
        if (p.source == SurveySource::Station) {
            const StationReport* st = stationOf(run.run.point, p);
            if (!st)
                return Error{"survey point at " + std::to_string(p.station.measuredDepth) +
                                 " m: no solved station",
                             {MessageKind::SurveyPointWithoutStation, {p.station.measuredDepth}}};
            const StationResult& r = *st->result;
            sigmaTheta = r.inclination.sigma;
            if (settings.sharedScaleFactor && r.azimuthDefined) {
                sharedScale = azimuthDerivative(r, kGyroScale) *
                              std::sqrt(std::max(0.0, r.covariance(kGyroScale, kGyroScale)));
                sharedLatitude = azimuthDerivative(r, kLatitude) *
                                 std::sqrt(std::max(0.0, r.covariance(kLatitude, kLatitude)));
            }
        }
        const int g = group[i];
        if (g >= 0) {
            spans[static_cast<std::size_t>(g)].azimuth[i] = sigmaA;
            if (p.source == SurveySource::Station)
                b.randomInclination[i] = sigmaTheta;
            else
                spanTilts[static_cast<std::size_t>(g)].inclination[i] = p.inclinationSigma;
            continue;
        }
        // Independent: what the shared parts leave of the whole σ.
        const double shared2 = sharedScale * sharedScale + sharedLatitude * sharedLatitude;
        b.randomAzimuth[i] = std::sqrt(std::max(0.0, sigmaA * sigmaA - shared2));
        b.randomInclination[i] = sigmaTheta;
        scale.azimuth[i] = sharedScale;
        latitude.azimuth[i] = sharedLatitude;
    }
    if (settings.sharedScaleFactor) {
        b.shared.push_back(std::move(scale));
        b.shared.push_back(std::move(latitude));
    }
    for (OneAxisErrorSource& s : spans)
        b.shared.push_back(std::move(s));
    for (OneAxisErrorSource& s : spanTilts)
        b.shared.push_back(std::move(s));
    return b;
}

Result<OneAxisUncertainty> oneAxisUncertainty(const ProcessedRun& run,
                                              const OneAxisSettings& settings) {
    auto budget = oneAxisBudget(run, settings);
    if (!budget)
        return budget.failure();
    return propagateOneAxis(*budget);
}

}  // namespace apsida::core
