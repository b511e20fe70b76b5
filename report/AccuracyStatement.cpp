#include "AccuracyStatement.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace apsida::report {

namespace {

/// The rows at an interval: every station, the first continuous point of each bucket of MD
/// (every one at 0), and the deepest point; `continuous` counts the continuous ones.
std::vector<std::size_t> rowsAt(const core::ProcessedRun& run, double interval,
                                std::size_t* continuous = nullptr) {
    std::vector<std::size_t> rows;
    std::size_t kept = 0;
    std::optional<double> lastBucket;
    const std::size_t n = run.run.survey.size();
    for (std::size_t i = 0; i < n; ++i) {
        const core::SurveyPoint& s = run.run.survey[i];
        bool keep = s.source == core::SurveySource::Station || i + 1 == n || interval == 0.0;
        if (s.source == core::SurveySource::Continuous && interval > 0.0) {
            const double bucket = std::floor(s.station.measuredDepth / interval + 1e-9);
            keep = keep || !lastBucket || bucket != *lastBucket;
            lastBucket = bucket;
        }
        if (keep) {
            rows.push_back(i);
            kept += s.source == core::SurveySource::Continuous ? 1 : 0;
        }
    }
    if (continuous)
        *continuous = kept;
    return rows;
}

double intervalFor(const core::ProcessedRun& run, std::size_t maxRows) {
    std::size_t continuous = 0;
    rowsAt(run, 0.0, &continuous);
    if (continuous <= maxRows)
        return 0.0;
    for (double decade = 1.0; decade < 1e6; decade *= 10.0)
        for (const double m : {1.0, 2.0, 2.5, 5.0}) {
            rowsAt(run, m * decade, &continuous);
            if (continuous <= maxRows)
                return m * decade;
        }
    return 1e6;
}

AccuracyRow rowOf(const core::ProcessedRun& run, std::size_t i) {
    const core::TrajectoryPoint& p = run.trajectory[i];
    AccuracyRow r;
    r.point = i;
    r.source = run.run.survey[i].source;
    r.measuredDepth = p.station.measuredDepth;
    r.north = p.north;
    r.east = p.east;
    r.accuracy = run.accuracy[i];
    return r;
}

}  // namespace

AccuracyStatement accuracyStatement(const core::ProcessedRun& run, std::size_t maxContinuousRows) {
    AccuracyStatement out;
    const std::size_t n = run.trajectory.size();
    if (n == 0 || run.accuracy.size() != n || run.run.survey.size() != n) {
        out.note =
            !run.uncertaintyNote.empty()
                ? run.uncertaintyNote
                : core::Messages{core::Message(n == 0 ? core::MessageKind::NoSurvey
                                                      : core::MessageKind::UncertaintyNotComputed)};
        return out;
    }
    out.stated = true;
    out.referenceDepth = run.trajectory.front().station.measuredDepth;
    out.continuousInterval = intervalFor(run, std::max<std::size_t>(maxContinuousRows, 1));
    for (std::size_t i : rowsAt(run, out.continuousInterval))
        out.rows.push_back(rowOf(run, i));
    return out;
}

}  // namespace apsida::report
