#include "core/processing/Processing.h"

#include "core/processing/RunUncertainty.h"

namespace apsida::core {

Result<ProcessedRun> processLog(const RawLog& log, const ProcessingSettings& settings) {
    Result<RunSurvey> run = processRun(log, settings.run);
    if (!run)
        return Error{run.error()};
    ProcessedRun out;
    out.run = std::move(run).value();
    const std::vector<SurveyStation> stations = surveyStations(out.run.survey);
    if (!stations.empty()) {
        std::optional<TieOn> tie = settings.tieOn ? settings.tieOn : log.probe.tieOn;
        if (tie) {
            out.tieFromLog = !settings.tieOn;
            out.tieNote =
                settings.tieOn ? "tie-on given by the user" : "tie-on from the log's TIE*";
        } else {
            // Without a tie-on the path is taken as vertical from MD 0 to the first station.
            tie = TieOn{stations.front().measuredDepth,
                        stations.front().measuredDepth,
                        0.0,
                        0.0,
                        std::nullopt,
                        std::nullopt};
            out.tieNote = "no tie-on: the path is taken as vertical from MD 0 to the first station";
        }
        Result<std::vector<TrajectoryPoint>> path = minimumCurvature(stations, tie);
        if (!path)
            return Error{path.error()};
        out.trajectory = std::move(path).value();
    }
    out.comparison = compareInRunOutRun(out.run, settings.comparison);
    out.qc = checkRun(log.samples, out.run.point.segmentation, settings.qc);
    if (out.trajectory.empty()) {
        out.uncertaintyNote = "no survey: no position uncertainty";
    } else if (Result<OneAxisUncertainty> u = oneAxisUncertainty(out); u) {
        out.positionCovariance = std::move(u).value().covariance;
    } else {
        out.uncertaintyNote = "position uncertainty not computed: " + u.error();
    }
    return out;
}

}  // namespace apsida::core
