#include "core/processing/RunSurvey.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/segmentation/Segmenter.h"

namespace apsida::core {

namespace {

/// The station just before (or after) a span: nothing in motion lies between them.
std::optional<std::size_t> neighbourStation(const PointSurvey& ps, const SampleSpan& span,
                                            bool before) {
    std::optional<std::size_t> best;
    for (std::size_t i = 0; i < ps.stations.size(); ++i) {
        const StationSegment& seg = ps.stations[i].segment;
        if (before && seg.end <= span.begin) {
            best = i;
        } else if (!before && seg.begin >= span.end) {
            best = i;
            break;
        }
    }
    if (!best)
        return best;
    const StationSegment& seg = ps.stations[*best].segment;
    for (const SampleSpan& m : ps.segmentation.moving) {
        const bool between =
            before ? (m.begin >= seg.end && m.end <= span.begin && m.begin != span.begin)
                   : (m.begin >= span.end && m.end <= seg.begin);
        if (between)
            return std::nullopt;
    }
    return best;
}

/// Fills the azimuth of `vertical` stations from the nearest point that has one.
void fillVerticalAzimuths(std::vector<SurveyPoint>& survey) {
    for (std::size_t i = 0; i < survey.size(); ++i) {
        if (survey[i].azimuthDefined)
            continue;
        for (std::size_t d = 1; d < survey.size(); ++d) {
            if (i + d < survey.size() && survey[i + d].azimuthDefined) {
                survey[i].station.azimuth = survey[i + d].station.azimuth;
                break;
            }
            if (i >= d && survey[i - d].azimuthDefined) {
                survey[i].station.azimuth = survey[i - d].station.azimuth;
                break;
            }
        }
    }
}

}  // namespace

std::optional<StationFix> stationFix(const RawSamples& s, const StationReport& st) {
    if (!st.ok || !st.result || !st.result->azimuthDefined)
        return std::nullopt;
    const StationResult& r = *st.result;
    StationFix fix;
    fix.time = 0.5 * (st.segment.startTime + st.segment.endTime);
    fix.azimuth = r.azimuth.value;
    fix.azimuthSigma = r.azimuth.sigma;
    fix.drift = r.rates.driftAt(fix.time);
    fix.driftSigma = std::sqrt(std::max(0.0, r.rates.driftVarianceAt(fix.time)));
    fix.accelBiasX = r.accelerometers.transverseBias.x();
    fix.accelBiasY = r.accelerometers.transverseBias.y();
    fix.inclination = r.inclination.value;
    if (s.temperature.size() == s.size()) {
        double sum = 0.0;
        std::size_t count = 0;
        for (std::size_t i = st.segment.begin; i < st.segment.end && i < s.size(); ++i)
            if (std::isfinite(s.temperature[i])) {
                sum += s.temperature[i];
                ++count;
            }
        if (count > 0) {
            fix.temperature = sum / static_cast<double>(count);
            fix.hasTemperature = true;
        }
    }
    // White gyro noise: the variance of a dwell mean times the dwell is the noise density².
    double sum = 0.0;
    std::size_t count = 0;
    for (std::size_t k = 0; k < st.positions.size() && k < st.segment.positions.size(); ++k) {
        const PositionSegment& p = st.segment.positions[k];
        if (p.end <= p.begin + 1)
            continue;
        sum += st.positions[k].rateVariance * (s.time[p.end - 1] - s.time[p.begin]);
        ++count;
    }
    fix.noiseDensity = count > 0 ? std::sqrt(sum / static_cast<double>(count)) : 0.0;
    return fix;
}

Result<RunSurvey> processRun(const RawLog& log, const RunSettings& cfg) {
    auto report = [&](double done) { return !cfg.progress || cfg.progress(done); };
    if (!report(0.0))
        return Error{kCancelled};
    const double latitude = cfg.latitude.value_or(log.site.latitude);
    if (!std::isfinite(latitude) || std::abs(latitude) > 0.5 * std::numbers::pi)
        return Error{"no latitude: the log has no LATI and none was given"};
    const EarthModel earth(latitude, log.site.groundElevation.value_or(0.0));
    Result<Segmentation> seg = segmentRawLog(log.samples, cfg.point.segmentation);
    if (!seg)
        return seg.failure();
    RunSurvey run;
    run.point.segmentation = std::move(seg).value();
    if (!report(0.2))
        return Error{kCancelled};
    run.point.stations = solveStations(log, run.point.segmentation, cfg.point, earth);
    if (!report(0.5))
        return Error{kCancelled};

    const auto& moving = run.point.segmentation.moving;
    for (std::size_t m = 0; m < moving.size(); ++m) {
        const SampleSpan& span = moving[m];
        if (!report(0.5 + 0.45 * static_cast<double>(m) / static_cast<double>(moving.size())))
            return Error{kCancelled};
        if (!isHeldSpan(log.samples, span, cfg.continuous))
            continue;  // travel between stations, the frame not held: not a survey
        ContinuousSpanReport rep;
        rep.span = span;
        rep.startStation = neighbourStation(run.point, span, true);
        rep.endStation = neighbourStation(run.point, span, false);
        const std::optional<StationFix> start =
            rep.startStation ? stationFix(log.samples, run.point.stations[*rep.startStation])
                             : std::nullopt;
        std::optional<StationFix> end =
            rep.endStation && cfg.continuous.closeOnStations
                ? stationFix(log.samples, run.point.stations[*rep.endStation])
                : std::nullopt;
        if (!start) {
            rep.reason = {MessageKind::SpanNoStationBefore};
            run.continuous.push_back(std::move(rep));
            continue;
        }
        Result<ContinuousResult> solved =
            solveContinuous(log.samples, span, *start, end, earth, log.probe.gyro, cfg.continuous);
        if (!solved) {
            rep.reason = solved.errorMessage();
        } else {
            rep.solved = true;
            rep.reason = {end                               ? MessageKind::SpanClosed
                          : !cfg.continuous.closeOnStations ? MessageKind::SpanOpenClosureOff
                                                            : MessageKind::SpanOpenNoStationAfter};
            rep.result = std::move(solved).value();
        }
        run.continuous.push_back(std::move(rep));
    }

    // The main direction: the one whose solved spans cover more MD (in-run within 5 %).
    double down = 0.0, up = 0.0;
    for (const ContinuousSpanReport& c : run.continuous) {
        if (!c.solved)
            continue;
        const double length = std::abs(c.span.endDepth - c.span.startDepth);
        (c.result->downward ? down : up) += length;
    }
    run.surveyDownward = down >= 0.95 * up;  // the in-run unless the out-run covers clearly more

    // A station that closes a span in the main direction takes the fused azimuth, so that the path
    // has no kink where the run meets it; stations.csv keeps each station's own measurement.
    std::vector<std::optional<AzimuthEstimate>> fused(run.point.stations.size());
    for (const ContinuousSpanReport& c : run.continuous) {
        if (!c.solved || !c.result->closure.closed || c.result->downward != run.surveyDownward)
            continue;
        fused[*c.startStation] = c.result->startAzimuth;
        fused[*c.endStation] = c.result->endAzimuth;
    }
    for (std::size_t i = 0; i < run.point.stations.size(); ++i) {
        const StationReport& st = run.point.stations[i];
        if (!st.ok)
            continue;
        SurveyPoint p;
        p.station = {st.segment.depth, st.result->inclination.value,
                     st.result->azimuthDefined ? st.result->azimuth.value : 0.0};
        p.azimuthDefined = st.result->azimuthDefined;
        p.azimuthSigma = st.result->azimuthDefined ? st.result->azimuth.sigma : 0.0;
        p.inclinationSigma = st.result->inclination.sigma;
        if (fused[i]) {
            p.station.azimuth = fused[i]->value;
            p.azimuthSigma = fused[i]->sigma;
        }
        p.time = 0.5 * (st.segment.startTime + st.segment.endTime);
        run.survey.push_back(p);
    }
    for (const ContinuousSpanReport& c : run.continuous) {
        if (!c.solved || c.result->downward != run.surveyDownward)
            continue;
        const StationReport* start =
            c.startStation ? &run.point.stations[*c.startStation] : nullptr;
        const double startInclinationSigma =
            start && start->ok ? start->result->inclination.sigma : 0.0;
        for (const ContinuousPoint& cp : c.result->points) {
            SurveyPoint p;
            p.station = {cp.measuredDepth, cp.inclination, cp.azimuth};
            p.source = SurveySource::Continuous;
            p.azimuthSigma = cp.azimuthSigma;
            p.inclinationSigma = startInclinationSigma;
            p.bridged = cp.bridged;
            p.time = cp.time;
            run.survey.push_back(p);
        }
    }
    // MD order; a continuous point within 0.5 m of a station gives way to the station, and where
    // depths repeat (a station surveyed twice) the first in time stays.
    std::stable_sort(run.survey.begin(), run.survey.end(), [](const auto& a, const auto& b) {
        return a.station.measuredDepth < b.station.measuredDepth;
    });
    std::vector<SurveyPoint> kept;
    for (const SurveyPoint& p : run.survey) {
        const bool nearStation =
            p.source == SurveySource::Continuous &&
            std::any_of(run.survey.begin(), run.survey.end(), [&](const auto& q) {
                return q.source == SurveySource::Station &&
                       std::abs(q.station.measuredDepth - p.station.measuredDepth) < 0.5;
            });
        if (nearStation)
            continue;
        if (!kept.empty() && p.station.measuredDepth - kept.back().station.measuredDepth < 1e-6)
            continue;
        kept.push_back(p);
    }
    run.survey = std::move(kept);
    fillVerticalAzimuths(run.survey);
    return run;
}

std::vector<SurveyStation> surveyStations(const std::vector<SurveyPoint>& survey) {
    std::vector<SurveyStation> out;
    out.reserve(survey.size());
    for (const SurveyPoint& p : survey)
        out.push_back(p.station);
    return out;
}

}  // namespace apsida::core
