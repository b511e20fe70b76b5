#pragma once
// The numbers of the passport's accuracy statement, from the run's own position covariance (the
// `apsida-1ax` model, core/OneAxisUncertainty.h): the rows of its table and the bottom-hole
// sentence. Plain data, no painting, so that the selection and the confidences are testable.

#include <cstddef>
#include <string>
#include <vector>

#include "core/ErrorEllipse.h"
#include "core/Processing.h"

namespace apsida::report {

/// ± of a 1D normal at 95 %: the TVD column (the ellipses use core::kEllipseScale95, 2D).
inline constexpr double kTvdScale95 = 1.959963984540054;

struct AccuracyRow {
    std::size_t point = 0;  ///< index into ProcessedRun::trajectory (and run.survey)
    core::SurveySource source = core::SurveySource::Station;
    double measuredDepth = 0.0;  ///< [m]
    double north = 0.0;          ///< the point's position [m], for the plan
    double east = 0.0;
    core::Ellipse horizontal;  ///< 95 % 2D; orientation = azimuth of the major axis [rad]
    /// Half-widths of the 95 % 2D perpendicular ellipse along the high side and across it (to the
    /// right looking down-hole) [m]: k·σ along each axis.
    double highSide = 0.0;
    double lateral = 0.0;
    double sigmaTvd = 0.0;  ///< 1σ of TVD [m]
    double tvd95 = 0.0;     ///< kTvdScale95 · sigmaTvd [m]
};

struct AccuracyStatement {
    /// False when the run has no position covariance: `note` says why, and there are no rows.
    bool stated = false;
    std::string note;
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
