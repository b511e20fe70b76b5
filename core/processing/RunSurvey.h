#pragma once
// A whole run as a user has it: the stations of the point survey, the continuous spans between
// them (integrated from the station before, closed on the station after where there is one), and
// the survey they make together, ready for the trajectory.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/continuous/ContinuousSurvey.h"
#include "core/processing/PointSurvey.h"
#include "core/trajectory/MinimumCurvature.h"

namespace apsida::core {

/// Told the share of the work done (0…1); returns false to cancel. Called from the thread that
/// processes, between stations and spans (never inside the maths).
using ProgressCallback = std::function<bool(double done)>;

struct RunSettings {
    PointSurveySettings point;
    ContinuousSettings continuous;
    /// The latitude [rad] the processing takes; none: the log's (RawLog::site), which must then be
    /// finite (a log without LATI carries NaN).
    std::optional<double> latitude;
    ProgressCallback progress;  ///< optional
};

/// The message of the error a cancelled run returns.
inline constexpr const char* kCancelled = "cancelled";

struct ContinuousSpanReport {
    SampleSpan span;
    bool solved = false;
    Message reason;  ///< why not solved, or how it was closed (SpanClosed, SpanOpen…)
    std::optional<ContinuousResult> result;
    std::optional<std::size_t> startStation, endStation;  ///< indices into the point survey
};

/// One point of the survey: where it came from and its azimuth's σ.
struct SurveyPoint {
    SurveyStation station;
    SurveySource source = SurveySource::Station;
    double azimuthSigma = 0.0;  ///< [rad]; 0 where not defined (a vertical station)
    /// 1σ of the inclination [rad]: a station's own; a continuous point's the σ of its span's start
    /// station (the accelerometers' fit there, which the span carries: OneAxisUncertainty).
    double inclinationSigma = 0.0;
    /// The parts of azimuthSigma and inclinationSigma that are the tool's own errors, common to the
    /// run (processLog sets them from its apsida-1ax budget) [rad].
    double azimuthSigmaTool = 0.0, inclinationSigmaTool = 0.0;
    bool azimuthDefined = true;  ///< false: a `vertical` station, azimuth taken from a neighbour
    bool bridged = false;        ///< a continuous point held across a singular stretch
    double time = 0.0;           ///< [s]
};

struct RunSurvey {
    PointSurvey point;
    std::vector<ContinuousSpanReport> continuous;
    /// The survey in MD order: every solved station and the continuous points of the run's main
    /// direction (the one whose continuous spans cover more MD; the in-run unless the
    /// out-run covers 5 % more).
    std::vector<SurveyPoint> survey;
    bool surveyDownward = true;
};

/// What a solved, non-vertical station gives a continuous span; none for a vertical station.
std::optional<StationFix> stationFix(const RawSamples& samples, const StationReport& station);

/// Segments, solves the stations and the continuous spans, and merges them into the survey.
Result<RunSurvey> processRun(const RawLog& log, const RunSettings& settings);

/// The survey's stations for minimum curvature.
std::vector<SurveyStation> surveyStations(const std::vector<SurveyPoint>& survey);

}  // namespace apsida::core
