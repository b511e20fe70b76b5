#pragma once
// The numbers of the passport's accuracy statement, from the run's own position covariance (the
// `apsida-1ax` model, core/OneAxisUncertainty.h): the rows of its table and the bottom-hole
// sentence. Plain data, no painting, so that the selection and the confidences are testable.

#include <cstddef>
#include <string>
#include <vector>

#include "core/processing/Processing.h"
#include "core/uncertainty/ErrorEllipse.h"

namespace apsida::report {

struct AccuracyRow {
    std::size_t point = 0;  ///< index into ProcessedRun::trajectory (and run.survey)
    core::SurveySource source = core::SurveySource::Station;
    double measuredDepth = 0.0;  ///< [m]
    double north = 0.0;          ///< the point's position [m], for the plan
    double east = 0.0;
    /// The 95 % horizontal ellipse, the perpendicular half-widths, σ and ± 95 % of TVD
    /// (core::pointAccuracy, as the CLI and trajectory.csv state them).
    core::PointAccuracy accuracy;
};

struct AccuracyStatement {
    /// False when the run has no position covariance: `note` says why, and there are no rows.
    bool stated = false;
    core::Messages note;
    double referenceDepth = 0.0;  ///< MD of the first survey point, what the covariance is from
    /// Every station, the continuous points one per `continuousInterval` of MD (the first point of
    /// each interval; 0: every continuous point), the deepest point always (last).
    std::vector<AccuracyRow> rows;
    double continuousInterval = 0.0;  ///< [m]
};

/// The statement of a processed run; at most about `maxContinuousRows` continuous points are
/// listed (the interval is the smallest of 1, 2, 2.5, 5 × 10ⁿ m that keeps them within it).
AccuracyStatement accuracyStatement(const core::ProcessedRun& run,
                                    std::size_t maxContinuousRows = 40);

}  // namespace apsida::report
