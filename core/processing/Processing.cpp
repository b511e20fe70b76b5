#include "core/processing/Processing.h"

#include "core/processing/RunUncertainty.h"

namespace apsida::core {

ProcessingSettings::ProcessingSettings() = default;

RunSettings effectiveRunSettings(const ProcessingSettings& settings) {
    // The tool model's data sheet is the stations' budget (and the continuous spans', and the
    // position uncertainty's in processLog).
    RunSettings runSettings = settings.run;
    runSettings.point.station.budget = ErrorBudget::fromToolModel(settings.tool);
    runSettings.continuous.gyroErrors = settings.tool.gyro;
    runSettings.continuous.latitudeSigma = settings.tool.latitudeSigma;
    return runSettings;
}

Result<ProcessedRun> processLog(const RawLog& log, const ProcessingSettings& settings) {
    const RunSettings runSettings = effectiveRunSettings(settings);
    Result<RunSurvey> run = processRun(log, runSettings);
    if (!run)
        return run.failure();
    ProcessedRun out;
    out.run = std::move(run).value();
    const std::vector<SurveyStation> stations = surveyStations(out.run.survey);
    if (!stations.empty()) {
        std::optional<TieOn> tie = settings.tieOn ? settings.tieOn : log.probe.tieOn;
        if (tie) {
            out.tieSource = settings.tieOn ? TieSource::User : TieSource::Log;
            out.tieOn = tie;
        } else {
            // Without a tie-on the path is taken as vertical from MD 0 to the first station.
            tie = TieOn{stations.front().measuredDepth,
                        stations.front().measuredDepth,
                        0.0,
                        0.0,
                        std::nullopt,
                        std::nullopt};
            out.tieSource = TieSource::VerticalAbove;
        }
        Result<std::vector<TrajectoryPoint>> path = minimumCurvature(stations, tie);
        if (!path)
            return path.failure();
        out.trajectory = std::move(path).value();
    }
    out.comparison = compareInRunOutRun(out.run, settings.comparison);
    if (!out.comparison.empty()) {
        // The accelerometers' noise as the log shows it (the data sheet's where it cannot).
        const double noise = accelerometerNoiseOf(log.samples);
        expectComparison(out.comparison, out.run, settings.tool,
                         noise > 0.0 ? noise : settings.tool.accelerometers.noise,
                         runSettings.continuous.filterWindow);
    }
    out.qc = checkRun(log.samples, out.run.point.segmentation, settings.qc);
    if (out.trajectory.empty()) {
        out.uncertaintyNote = {Message(MessageKind::NoSurvey)};
    } else if (Result<OneAxisBudget> budget = oneAxisBudget(out, settings.tool); !budget) {
        out.uncertaintyNote = {Message(MessageKind::UncertaintyNotComputed), budget.errorMessage()};
    } else if (Result<OneAxisUncertainty> u = propagateOneAxis(*budget); u) {
        // Every point states the σ of the whole budget (a continuous point's: its span's, its
        // stations', the tool's).
        const auto sigmas = pointSigmas(*budget);
        for (std::size_t i = 0; i < sigmas.size() && i < out.run.survey.size(); ++i) {
            SurveyPoint& p = out.run.survey[i];
            if (p.azimuthDefined) {
                p.azimuthSigma = sigmas[i].azimuth;
                p.azimuthSigmaTool = sigmas[i].azimuthTool;
            }
            p.inclinationSigma = sigmas[i].inclination;
            p.inclinationSigmaTool = sigmas[i].inclinationTool;
        }
        out.positionCovariance = std::move(u).value().covariance;
        out.accuracy.reserve(out.positionCovariance.size());
        for (std::size_t i = 0; i < out.positionCovariance.size(); ++i) {
            const SurveyStation& s = out.trajectory[i].station;
            out.accuracy.push_back(
                pointAccuracy(out.positionCovariance[i], s.inclination, s.azimuth));
        }
    } else {
        out.uncertaintyNote = {Message(MessageKind::UncertaintyNotComputed), u.errorMessage()};
    }
    return out;
}

}  // namespace apsida::core
