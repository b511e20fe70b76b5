#include "PlannedPath.h"

#include <algorithm>
#include <optional>

#include "UncertaintyGeometry.h"
#include "WellPath.h"
#include "core/processing/Processing.h"
#include "core/uncertainty/ErrorEllipse.h"

namespace apsida::views {

PlannedPath plannedPath(const std::vector<core::SurveyStation>& rows,
                        const core::SurveyPlan& plan) {
    PlannedPath out;
    if (rows.empty())
        return out;
    const double top = rows.front().measuredDepth;
    const core::TieOn tie{top, top, 0.0, 0.0, std::nullopt, std::nullopt};
    core::Result<std::vector<core::TrajectoryPoint>> t = core::minimumCurvature(rows, tie);
    if (!t || t->empty())
        return out;
    out.trajectory = std::move(t).value();

    // The predicted points as a survey (stations where the programme stops) to thin them as a
    // run's are thinned.
    const core::ProgrammeEvaluation& e = plan.programme;
    std::vector<core::SurveyPoint> survey;
    for (const core::PredictedPoint& p : e.accuracy) {
        core::SurveyPoint s;
        s.station.measuredDepth = p.measuredDepth;
        const bool stop = std::any_of(e.stops.begin(), e.stops.end(), [&](const auto& x) {
            return std::abs(x.measuredDepth - p.measuredDepth) < 0.5;
        });
        s.source = stop ? core::SurveySource::Station : core::SurveySource::Continuous;
        survey.push_back(s);
    }
    for (std::size_t i : ellipsePoints(survey)) {
        out.points.push_back(trajectoryAt(out.trajectory, e.accuracy[i].measuredDepth));
        out.covariance.push_back(e.accuracy[i].covariance);
    }
    return out;
}

double sharedExaggeration(const core::ProcessedRun* run, const PlannedPath* plan) {
    if (!plan || plan->points.empty())
        return run ? runExaggeration(*run) : 1.0;
    Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
    const auto extend = [&](const std::vector<core::TrajectoryPoint>& t) {
        for (const core::TrajectoryPoint& p : t) {
            const Eigen::Vector3d w(p.east, p.north, -p.verticalDepth);
            lo = lo.cwiseMin(w);
            hi = hi.cwiseMax(w);
        }
    };
    extend(plan->trajectory);
    std::vector<std::size_t> all(plan->points.size());
    for (std::size_t i = 0; i < all.size(); ++i)
        all[i] = i;
    double largest = largestSemiMajor(plan->points, plan->covariance, all);
    if (run && run->positionCovariance.size() == run->trajectory.size()) {
        extend(run->trajectory);
        largest = std::max(largest, largestSemiMajor(run->trajectory, run->positionCovariance,
                                                     ellipsePoints(run->run.survey)));
    }
    return core::ellipseDisplayScale(largest, (hi - lo).norm(), kViewEllipseShare);
}

}  // namespace apsida::views
