#pragma once
// The whole processing of a raw log as the CLI and the desktop app both run it: the run (stations
// and continuous spans), the trajectory with its tie-on, the in-run / out-run comparison and the
// run's QC. One call, one result; the user's settings and overrides in, nothing else.

#include <optional>
#include <string>
#include <vector>

#include "MinimumCurvature.h"
#include "RawLog.h"
#include "Result.h"
#include "RunComparison.h"
#include "RunQc.h"
#include "RunSurvey.h"

namespace apsida::core {

struct ProcessingSettings {
    RunSettings run;             ///< estimator, formula, step, overrides (run.point)
    std::optional<TieOn> tieOn;  ///< overrides the log's TIE* parameters
    ComparisonSettings comparison;
    RunQcSettings qc;
};

struct ProcessedRun {
    RunSurvey run;
    std::vector<TrajectoryPoint> trajectory;  ///< one per run.survey point
    std::vector<ComparisonRow> comparison;
    RunQc qc;
    std::string tieNote;  ///< where the trajectory's start comes from, in words
    bool tieFromLog = false;
};

Result<ProcessedRun> processLog(const RawLog& log, const ProcessingSettings& settings);

}  // namespace apsida::core
