#include "ResultJson.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>

#include "MessageText.h"
#include "ToolModelFile.h"
#include "core/base/Units.h"
#include "core/uncertainty/OneAxisUncertainty.h"

namespace apsida::io {

namespace {

using nlohmann::json;
namespace u = core::units;

json num(double v) {
    return std::isfinite(v) ? json(v) : json(nullptr);
}
json num(const std::optional<double>& v) {
    return v ? num(*v) : json(nullptr);
}
json deg(double rad) {
    return num(u::radToDeg(rad));
}
json deg(const std::optional<double>& rad) {
    return rad ? deg(*rad) : json(nullptr);
}
json degph(double radps) {
    return num(u::radpsToDegph(radps));
}
json index(const std::optional<std::size_t>& i) {
    return i ? json(*i) : json(nullptr);
}

/// Each message's English text (the stable wording, io/MessageText.h).
json texts(std::span<const core::Message> messages) {
    json out = json::array();
    for (const core::Message& m : messages)
        out.push_back(englishText(m));
    return out;
}
/// Each message's kind code, beside its text.
json kinds(std::span<const core::Message> messages) {
    json out = json::array();
    for (const core::Message& m : messages)
        out.push_back(std::string(core::kindCode(m.kind)));
    return out;
}

json angle(const core::AngleEstimate& a) {
    return {{"value_deg", deg(a.value)}, {"sigma_deg", deg(a.sigma)}};
}
json angle(const core::AzimuthEstimate& a) {
    return {{"value_deg", deg(a.value)}, {"sigma_deg", deg(a.sigma)}};
}

template <class Matrix>
json matrix(const Matrix& m) {
    json rows = json::array();
    for (Eigen::Index r = 0; r < m.rows(); ++r) {
        json row = json::array();
        for (Eigen::Index c = 0; c < m.cols(); ++c)
            row.push_back(num(m(r, c)));
        rows.push_back(std::move(row));
    }
    return rows;
}
template <class Vector>
json vector(const Vector& v) {
    json out = json::array();
    for (Eigen::Index i = 0; i < v.size(); ++i)
        out.push_back(num(v(i)));
    return out;
}

json span(const core::SampleSpan& s) {
    return {{"begin", s.begin},
            {"end", s.end},
            {"startDepth_m", num(s.startDepth)},
            {"endDepth_m", num(s.endDepth)},
            {"startTime_s", num(s.startTime)},
            {"endTime_s", num(s.endTime)}};
}

json station(std::size_t i, const core::StationReport& st) {
    json positions = json::array();
    for (std::size_t k = 0; k < st.positions.size(); ++k) {
        const core::PositionMean& p = st.positions[k];
        json pos = {{"frameAngle_deg", deg(p.frameAngle)},
                    {"time_s", num(p.time)},
                    {"rate_deg_per_h", degph(p.rate)},
                    {"rateSigma_deg_per_h", degph(std::sqrt(p.rateVariance))},
                    {"specificForce_g", vector(p.specificForce)},
                    {"specificForceVariance_g2", vector(p.specificForceVariance)},
                    {"samples", p.samples}};
        if (k < st.segment.positions.size()) {
            const core::PositionSegment& seg = st.segment.positions[k];
            pos["begin"] = seg.begin;
            pos["end"] = seg.end;
            pos["duration_s"] = num(seg.duration);
            pos["usableSamples"] = seg.usableSamples;
        }
        positions.push_back(std::move(pos));
    }
    json out = {{"index", i},
                {"ok", st.ok},
                {"reason", englishText(st.reason)},
                {"reasonKinds", kinds(st.reason)},
                {"depth_m", num(st.segment.depth)},
                {"startTime_s", num(st.segment.startTime)},
                {"endTime_s", num(st.segment.endTime)},
                {"begin", st.segment.begin},
                {"end", st.segment.end},
                {"segmentRejected", st.segment.rejected},
                {"segmentReason", englishText(st.segment.reason)},
                {"segmentReasonKind", std::string(core::kindCode(st.segment.reason.kind))},
                {"flags", texts(st.flags)},
                {"flagKinds", kinds(st.flags)},
                {"gravityError_g", num(st.gravityError)},
                {"positions", std::move(positions)},
                {"result", nullptr}};
    if (st.result) {
        const core::StationResult& r = *st.result;
        out["result"] = {{"formula", std::string(core::toString(r.formula))},
                         {"formulaReason", englishText(r.reason)},
                         {"formulaReasonKind", std::string(core::kindCode(r.reason.kind))},
                         {"inclination", angle(r.inclination)},
                         {"azimuthDefined", r.azimuthDefined},
                         {"azimuth", angle(r.azimuth)},
                         {"azimuthSin", angle(r.azimuthSin)},
                         {"azimuthTg", angle(r.azimuthTg)},
                         {"azimuthMl", angle(r.azimuthMl)},
                         {"toolfaceDefined", r.toolfaceDefined},
                         {"housingToolface", angle(r.housingToolface)},
                         {"housingHeading", angle(r.housingHeading)},
                         {"housingHeadingPaper", angle(r.housingHeadingPaper)},
                         {"earthRateCheck_deg_per_h", degph(r.earthRateCheck)},
                         {"earthRateCheckSigma_deg_per_h", degph(r.earthRateCheckSigma)},
                         {"rates",
                          {{"omega1_deg_per_h", degph(r.rates.omega1)},
                           {"omega2_deg_per_h", degph(r.rates.omega2)},
                           {"bias_deg_per_h", degph(r.rates.bias)},
                           {"biasTrend_deg_per_h_per_s", degph(r.rates.biasTrend)},
                           {"referenceTime_s", num(r.rates.referenceTime)},
                           {"covariance_rad2_per_s2", matrix(r.rates.covariance)},
                           {"parameterCovariance_si", matrix(r.rates.parameterCovariance)}}},
                         {"accelerometers",
                          {{"specificForceFirst_g", vector(r.accelerometers.specificForceFirst)},
                           {"covariance_g2", matrix(r.accelerometers.covariance)},
                           {"transverseBias_g", vector(r.accelerometers.transverseBias)},
                           {"residualRms_g", num(r.accelerometers.residualRms)}}},
                         {"state_si", vector(r.state)},
                         {"stateCovariance_si", matrix(r.covariance)}};
    }
    return out;
}

json continuous(const core::ContinuousSpanReport& c) {
    json out = {{"span", span(c.span)},
                {"solved", c.solved},
                {"reason", englishText(c.reason)},
                {"reasonKind", std::string(core::kindCode(c.reason.kind))},
                {"startStation", index(c.startStation)},
                {"endStation", index(c.endStation)},
                {"result", nullptr}};
    if (c.result) {
        const core::ContinuousResult& r = *c.result;
        json points = json::array();
        for (const core::ContinuousPoint& p : r.points)
            points.push_back({{"time_s", num(p.time)},
                              {"md_m", num(p.measuredDepth)},
                              {"inclination_deg", deg(p.inclination)},
                              {"azimuth_deg", deg(p.azimuth)},
                              {"azimuthOpen_deg", deg(p.azimuthOpen)},
                              {"azimuthSigma_deg", deg(p.azimuthSigma)},
                              {"frameToolface_deg", deg(p.frameToolface)},
                              {"bridged", p.bridged}});
        const core::ContinuousClosure& k = r.closure;
        out["result"] = {{"downward", r.downward},
                         {"closure",
                          {{"closed", k.closed},
                           {"misfit_deg", deg(k.misfit)},
                           {"misfitSigma_deg", deg(k.misfitSigma)},
                           {"initialAzimuthCorrection_deg", deg(k.initialAzimuthCorrection)},
                           {"driftCorrectionStart_deg_per_h", degph(k.driftCorrectionStart)},
                           {"driftCorrectionEnd_deg_per_h", degph(k.driftCorrectionEnd)}}},
                         {"startAzimuth", angle(r.startAzimuth)},
                         {"endAzimuth", angle(r.endAzimuth)},
                         {"singular_s", num(r.singularSeconds)},
                         {"filledSamples", r.filledSamples},
                         {"flags", texts(r.flags)},
                         {"flagKinds", kinds(r.flags)},
                         {"points", std::move(points)}};
    }
    return out;
}

json settingsJson(const core::ProcessingSettings& s) {
    // The settings the processing used: the error budget is the tool model's (processLog), not the
    // one settings.run carried in.
    const core::RunSettings used = core::effectiveRunSettings(s);
    const core::PointSurveySettings& p = used.point;
    const core::SegmentationSettings& g = p.segmentation;
    const core::ContinuousSettings& c = used.continuous;
    json overrides = json::array();
    for (const auto& [i, o] : p.overrides) {
        overrides.push_back(
            {{"station", i},
             {"excluded", o.excluded},
             {"formula", o.formula ? json(std::string(core::toString(*o.formula))) : json(nullptr)},
             {"excludedPositions", o.excludedPositions},
             {"quadrant",
              o.quadrant ? json(std::string(core::toString(*o.quadrant))) : json(nullptr)}});
    }
    json tie = nullptr;
    if (s.tieOn) {
        tie = {{"md_m", num(s.tieOn->measuredDepth)},
               {"tvd_m", num(s.tieOn->verticalDepth)},
               {"north_m", num(s.tieOn->north)},
               {"east_m", num(s.tieOn->east)},
               {"inclination_deg", deg(s.tieOn->inclination)},
               {"azimuth_deg", deg(s.tieOn->azimuth)}};
    }
    return {{"estimator", std::string(core::toString(p.station.estimator))},
            {"formula", std::string(core::toString(p.station.formula))},
            {"verticalInclination_deg", deg(p.station.verticalInclination)},
            {"earthRateCheckSigmas", num(p.earthRateCheckSigmas)},
            {"residualSigmas", num(p.residualSigmas)},
            {"gravityTolerance_g", num(p.gravityTolerance)},
            {"errorBudget",
             {{"gyroScaleSigma", num(p.station.budget.gyroScaleSigma)},
              {"accelBiasSigma_g", num(p.station.budget.accelBiasSigma)},
              {"accelScaleSigma", num(p.station.budget.accelScaleSigma)},
              {"latitudeSigma_deg", deg(p.station.budget.latitudeSigma)},
              {"frameAngleSigma_deg", deg(p.station.budget.frameAngleSigma)},
              {"frameAngleCorrelation", num(p.station.budget.frameAngleCorrelation)},
              {"misalignmentY_deg", deg(p.station.budget.misalignmentYSigma)},
              {"gSensitivity_deg_per_h_per_g", degph(p.station.budget.gSensitivitySigma)},
              {"instability_deg_per_h", degph(p.station.budget.instabilitySigma)},
              {"instabilityTime_s", num(p.station.budget.instabilityTime)}}},
            {"segmentation",
             {{"depthTolerance_m", num(g.depthTolerance)},
              {"frameRateTolerance_deg_per_s", deg(g.frameRateTolerance)},
              {"minimumPositionDuration_s", num(g.minimumPositionDuration)},
              {"settlingTime_s", num(g.settlingTime)},
              {"minimumPositions", g.minimumPositions}}},
            {"continuous",
             {{"filterWindow_s", num(c.filterWindow)},
              {"rateSpan_s", num(c.rateSpan)},
              {"minimumInclination_deg", deg(c.minimumInclination)},
              {"minimumSinToolface", num(c.minimumSinToolface)},
              {"outputStep_m", num(c.outputStep)},
              {"minimumLength_m", num(c.minimumLength)},
              {"closeOnStations", c.closeOnStations}}},
            {"comparison",
             {{"inclinationTolerance_deg", deg(s.comparison.inclinationTolerance)},
              {"azimuthTolerance_deg", deg(s.comparison.azimuthTolerance)},
              {"azimuthToleranceLow_deg", deg(s.comparison.azimuthToleranceLow)},
              {"lowInclination_deg", deg(s.comparison.lowInclination)},
              {"stationDepthTolerance_m", num(s.comparison.stationDepthTolerance)}}},
            {"qc",
             {{"temperatureReversal_degC", num(s.qc.temperatureReversal)},
              {"depthSpike_m", num(s.qc.depthSpike)},
              {"depthReversal_m", num(s.qc.depthReversal)}}},
            {"tieOn", std::move(tie)},
            {"latitude_deg", deg(s.run.latitude)},
            {"overrides", std::move(overrides)}};
}

}  // namespace

std::string resultJson(const core::ProcessedRun& run, const core::ProcessingSettings& settings,
                       const ExportContext& context, int indent) {
    const RawLogStrings& s = context.strings;
    json doc = {{"format", kResultJsonFormat},
                {"formatVersion", kResultJsonVersion},
                {"software", {{"name", "Apsida"}, {"version", context.softwareVersion}}},
                {"source",
                 {{"file", context.sourceFile},
                  {"size_bytes", context.description.logSize},
                  {"company", s.company},
                  {"well", s.well},
                  {"field", s.field},
                  {"location", s.location},
                  {"serviceCompany", s.serviceCompany},
                  {"date", s.date},
                  {"uwi", s.uwi},
                  {"tool", s.tool},
                  {"serialNumber", s.serialNumber},
                  {"timeStart", context.timeStart},
                  {"timeEnd", context.timeEnd}}},
                {"site",
                 {{"latitude_deg", deg(context.site.latitude)},
                  {"latitudeOfLog_deg", deg(context.description.latitudeOfLog)},
                  {"latitudeFromSettings", context.description.latitudeFromSettings},
                  {"longitude_deg", deg(context.site.longitude)},
                  {"groundElevation_m", num(context.site.groundElevation)},
                  {"rotaryTableElevation_m", num(context.site.rotaryTableElevation)}}},
                {"settings", settingsJson(settings)}};
    doc["settings"]["grid"] = context.description.grid;
    doc["settings"]["gridName"] = context.description.gridName;
    doc["settings"]["doglegPer_m"] = context.description.doglegPer;
    // The project's vertical-section azimuth; null: none given (the bottom's direction).
    doc["settings"]["sectionAzimuth_deg"] = deg(context.description.sectionAzimuth);
    doc["settings"]["toolModel"] = toolModelJson(settings.tool);

    json stations = json::array();
    for (std::size_t i = 0; i < run.run.point.stations.size(); ++i)
        stations.push_back(station(i, run.run.point.stations[i]));
    doc["stations"] = std::move(stations);

    json spans = json::array();
    for (const core::ContinuousSpanReport& c : run.run.continuous)
        spans.push_back(continuous(c));
    doc["continuous"] = std::move(spans);

    json survey = json::array();
    for (const core::SurveyPoint& p : run.run.survey)
        survey.push_back(
            {{"md_m", num(p.station.measuredDepth)},
             {"inclination_deg", deg(p.station.inclination)},
             {"azimuth_deg", deg(p.station.azimuth)},
             {"source", p.source == core::SurveySource::Station ? "station" : "continuous"},
             {"azimuthSigma_deg", p.azimuthDefined ? deg(p.azimuthSigma) : json(nullptr)},
             {"azimuthDefined", p.azimuthDefined},
             {"bridged", p.bridged},
             {"time_s", num(p.time)}});
    doc["survey"] = std::move(survey);
    doc["surveyDownward"] = run.run.surveyDownward;

    json trajectory = json::array();
    for (std::size_t i = 0; i < run.trajectory.size(); ++i) {
        const core::TrajectoryPoint& p = run.trajectory[i];
        json t = {{"md_m", num(p.station.measuredDepth)},
                  {"inclination_deg", deg(p.station.inclination)},
                  {"azimuth_deg", deg(p.station.azimuth)},
                  {"tvd_m", num(p.verticalDepth)},
                  {"north_m", num(p.north)},
                  {"east_m", num(p.east)},
                  {"dogleg_deg", deg(p.dogleg)},
                  {"dls_deg_per_10m", deg(p.doglegPer(10.0))},
                  {"displacement_m", num(p.displacement())},
                  {"displacementAzimuth_deg", deg(p.displacementAzimuth())}};
        if (context.site.rotaryTableElevation)
            t["absoluteDepth_m"] = num(*context.site.rotaryTableElevation - p.verticalDepth);
        if (const GridValues* g = context.gridAt(i))
            t["grid"] = {{"easting_m", num(g->easting)},
                         {"northing_m", num(g->northing)},
                         {"azimuth_deg", deg(u::wrapTwoPi(g->gridAzimuth))}};
        if (i < run.positionCovariance.size()) {
            const Eigen::Matrix3d& c = run.positionCovariance[i];
            t["covarianceNev_m2"] = {{"nn", num(c(0, 0))}, {"ne", num(c(0, 1))},
                                     {"nv", num(c(0, 2))}, {"ee", num(c(1, 1))},
                                     {"ev", num(c(1, 2))}, {"vv", num(c(2, 2))}};
        }
        trajectory.push_back(std::move(t));
    }
    doc["trajectory"] = std::move(trajectory);
    doc["uncertainty"] = {{"model", core::kOneAxisModelName},
                          {"confidence",
                           "1 sigma, north/east/vertical down, relative to the "
                           "first survey point"},
                          {"stated", !run.positionCovariance.empty()},
                          // What the stated accuracy covers: the survey points themselves, at the
                          // depth the log read (conventions §8); the departure of the true hole
                          // from the minimum-curvature path between them is not in it.
                          {"scope",
                           "the survey points: a point's error is its computed position at the "
                           "logged depth against where the probe truly was when the log read "
                           "that depth; the path between survey points (minimum curvature) is "
                           "not included"},
                          {"excludes", json::array({"interpolation-between-survey-points"})},
                          {"note", englishText(run.uncertaintyNote)},
                          {"noteKinds", kinds(run.uncertaintyNote)}};
    doc["tieOn"] = {{"source", std::string(tieSourceCode(run.tieSource))},
                    {"fromLog", run.tieSource == core::TieSource::Log}};

    json comparison = json::array();
    for (const core::ComparisonRow& r : run.comparison)
        comparison.push_back(
            {{"kind", r.kind == core::ComparisonRow::Kind::Continuous ? "continuous" : "station"},
             {"md_m", num(r.measuredDepth)},
             {"inclinationIn_deg", deg(r.inclinationIn)},
             {"inclinationOut_deg", deg(r.inclinationOut)},
             {"azimuthIn_deg", deg(r.azimuthIn)},
             {"azimuthOut_deg", deg(r.azimuthOut)},
             {"inclinationDifference_deg", deg(r.inclinationDifference)},
             {"azimuthDifference_deg", deg(r.azimuthDifference)},
             {"azimuthTolerance_deg", deg(r.azimuthTolerance)},
             {"accepted", r.accepted},
             {"sigmaAzimuthDifference_deg",
              r.expectedStated ? deg(r.azimuthDifferenceSigma) : json(nullptr)},
             {"sigmaInclinationDifference_deg",
              r.expectedStated ? deg(r.inclinationDifferenceSigma) : json(nullptr)},
             {"withinExpected", r.expectedStated ? json(r.withinExpected) : json(nullptr)}});
    doc["comparison"] = std::move(comparison);
    // The accuracy at the deepest point, as the CLI's summary and the passport state it; null when
    // the run states none (`apsida-cli summary` reads it).
    if (!run.accuracy.empty() && !run.trajectory.empty()) {
        const core::PointAccuracy& a = run.accuracy.back();
        doc["uncertainty"]["atTd"] = {
            {"md_m", num(run.trajectory.back().station.measuredDepth)},
            {"ellipse95Major_m", num(a.horizontal.semiMajor)},
            {"ellipse95Minor_m", num(a.horizontal.semiMinor)},
            {"ellipse95MajorAzimuth_deg",
             a.orientationDefined ? deg(a.horizontal.orientation) : json(nullptr)},
            {"tvd95_m", num(a.vertical95)}};
    } else {
        doc["uncertainty"]["atTd"] = nullptr;
    }
    json warnings = json::array();
    for (const Warning& w : context.warnings)
        warnings.push_back({{"file", w.file},
                            {"line", w.line},
                            {"kind", std::string(warningCode(w.kind))},
                            {"text", w.text},
                            {"values", w.values},
                            {"time_s", w.time ? num(*w.time) : json(nullptr)}});
    doc["warnings"] = std::move(warnings);
    doc["qc"] = {{"depthSpikes", run.qc.depthSpikes},
                 {"nullSamples", run.qc.nullSamples},
                 {"flags", texts(run.qc.flags)},
                 {"flagKinds", kinds(run.qc.flags)}};

    // Text from a log in an unknown encoding is UTF-8 by now (io/TextEncoding); replace rather
    // than throw on anything invalid that slipped through.
    return doc.dump(indent, ' ', false, json::error_handler_t::replace) + "\n";
}

}  // namespace apsida::io
