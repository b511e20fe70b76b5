#include "AccuracyStatement.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace apsida::report {

namespace {

/// The number of continuous points kept at an interval: the first one in each bucket of MD.
std::size_t keptAt(const core::ProcessedRun& run, double interval) {
    std::size_t kept = 0;
    std::optional<double> last;
    for (const core::SurveyPoint& s : run.run.survey) {
        if (s.source != core::SurveySource::Continuous)
            continue;
        const double bucket = std::floor(s.station.measuredDepth / interval + 1e-9);
        if (!last || bucket != *last)
            ++kept;
        last = bucket;
    }
    return kept;
}

double intervalFor(const core::ProcessedRun& run, std::size_t maxRows) {
    std::size_t continuous = 0;
    for (const core::SurveyPoint& s : run.run.survey)
        continuous += s.source == core::SurveySource::Continuous ? 1 : 0;
    if (continuous <= maxRows)
        return 0.0;
    for (double decade = 1.0; decade < 1e6; decade *= 10.0)
        for (const double m : {1.0, 2.0, 2.5, 5.0})
            if (keptAt(run, m * decade) <= maxRows)
                return m * decade;
    return 1e6;
}

AccuracyRow rowOf(const core::ProcessedRun& run, std::size_t i) {
    const core::TrajectoryPoint& p = run.trajectory[i];
    const Eigen::Matrix3d& c = run.positionCovariance[i];
    const core::ErrorEllipses e =
        core::errorEllipses(c, p.station.inclination, p.station.azimuth, core::kEllipseScale95);
    AccuracyRow r;
    r.point = i;
    r.source = run.run.survey[i].source;
    r.measuredDepth = p.station.measuredDepth;
    r.north = p.north;
    r.east = p.east;
    r.horizontal = e.horizontal;
    // The projection of the ellipse on its plane's axes: √(a² cos² φ + b² sin² φ) and so on.
    const core::Ellipse& q = e.perpendicular;
    const double cq = std::cos(q.orientation), sq = std::sin(q.orientation);
    r.highSide = std::hypot(q.semiMajor * cq, q.semiMinor * sq);
    r.lateral = std::hypot(q.semiMajor * sq, q.semiMinor * cq);
    r.sigmaTvd = std::sqrt(std::max(c(2, 2), 0.0));
    r.tvd95 = kTvdScale95 * r.sigmaTvd;
    return r;
}

}  // namespace

AccuracyStatement accuracyStatement(const core::ProcessedRun& run, std::size_t maxContinuousRows) {
    AccuracyStatement out;
    const std::size_t n = run.trajectory.size();
    if (n == 0 || run.positionCovariance.size() != n || run.run.survey.size() != n) {
        out.note = !run.uncertaintyNote.empty() ? run.uncertaintyNote
                   : n == 0                     ? std::string("no survey")
                                                : std::string("no position covariance");
        return out;
    }
    out.stated = true;
    out.referenceDepth = run.trajectory.front().station.measuredDepth;
    out.continuousInterval = intervalFor(run, std::max<std::size_t>(maxContinuousRows, 1));
    std::optional<double> lastBucket;
    for (std::size_t i = 0; i < n; ++i) {
        const core::SurveyPoint& s = run.run.survey[i];
        bool keep =
            s.source == core::SurveySource::Station || i + 1 == n || out.continuousInterval == 0.0;
        if (s.source == core::SurveySource::Continuous && out.continuousInterval > 0.0) {
            const double bucket =
                std::floor(s.station.measuredDepth / out.continuousInterval + 1e-9);
            keep = keep || !lastBucket || bucket != *lastBucket;
            lastBucket = bucket;
        }
        if (keep)
            out.rows.push_back(rowOf(run, i));
    }
    return out;
}

}  // namespace apsida::report
