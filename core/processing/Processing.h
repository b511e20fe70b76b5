#pragma once
// The whole processing of a raw log as the CLI and the desktop app both run it: the run (stations
// and continuous spans), the trajectory with its tie-on, the in-run / out-run comparison and the
// run's QC. One call, one result; the user's settings and overrides in, nothing else.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/base/RawLog.h"
#include "core/base/Result.h"
#include "core/processing/RunComparison.h"
#include "core/processing/RunQc.h"
#include "core/processing/RunSurvey.h"
#include "core/sensor/ToolModel.h"
#include "core/trajectory/MinimumCurvature.h"
#include "core/uncertainty/ErrorEllipse.h"

namespace apsida::core {

/// Where a trajectory starts: the user's tie-on, the log's TIE* parameters, or (neither) the path
/// taken as vertical from MD 0 to the first survey point.
enum class TieSource { User, Log, VerticalAbove };

struct ProcessingSettings {
    // Not an aggregate: GCC 12 warns falsely (maybe-uninitialized, in std::map's header) where a
    // `{}` temporary of the aggregate is passed on.
    ProcessingSettings();

    RunSettings run;  ///< estimator, formula, step, latitude, overrides (run.point)
    /// The tool's data sheet (conventions §8), the input of the error budget and of apsida-1ax.
    ToolModel tool;              ///< defaults: the data sheet
    std::optional<TieOn> tieOn;  ///< overrides the log's TIE* parameters
    ComparisonSettings comparison;
    RunQcSettings qc;
};

struct ProcessedRun {
    RunSurvey run;
    std::vector<TrajectoryPoint> trajectory;  ///< one per run.survey point
    std::vector<ComparisonRow> comparison;
    RunQc qc;
    /// Where the trajectory's start comes from, and the tie-on it used (none: vertical above).
    TieSource tieSource = TieSource::VerticalAbove;
    std::optional<TieOn> tieOn;
    /// The one-axis tool's own model (`apsida-1ax`, OneAxisUncertainty.h): the 1σ covariance of
    /// (north, east, vertical down) [m²] per trajectory point, relative to the first survey point.
    /// Empty when it could not be computed; uncertaintyNote then says why.
    std::vector<Eigen::Matrix3d> positionCovariance;
    /// The accuracy of each trajectory point as every output states it (core::pointAccuracy of its
    /// covariance, computed once here); empty with positionCovariance.
    std::vector<PointAccuracy> accuracy;
    /// Why there is no covariance: NoSurvey, or UncertaintyNotComputed and its cause; empty when
    /// the accuracy is stated.
    Messages uncertaintyNote;
};

/// The run settings processLog processes with: settings.run with the stations' error budget and
/// the continuous spans' gyro errors taken from settings.tool (ErrorBudget::fromToolModel). What
/// the run's outputs report as the budget used (result.json's settings.errorBudget).
RunSettings effectiveRunSettings(const ProcessingSettings& settings);

/// Processes the run, then its trajectory, comparison, QC and position uncertainty. A run whose
/// uncertainty cannot be propagated is still returned (positionCovariance empty, the reason in
/// uncertaintyNote): the passport then says the accuracy is not stated, never a zero.
Result<ProcessedRun> processLog(const RawLog& log, const ProcessingSettings& settings);

}  // namespace apsida::core
