#pragma once
// The one-axis tool's own model (`apsida-1ax`, uncertainty/OneAxisUncertainty.h) for a processed
// run: each survey point's angle errors from what its processing predicted, split into the run's
// shared sources and the point's own, and propagated to the NEV covariance per point.

#include "core/base/Result.h"
#include "core/processing/Processing.h"
#include "core/uncertainty/OneAxisUncertainty.h"

namespace apsida::core {

/// The angle budget of a processed run. Errors: an empty survey, a station of the survey not
/// found among the solved stations.
Result<OneAxisBudget> oneAxisBudget(const ProcessedRun& run, const OneAxisSettings& settings = {});

/// oneAxisBudget, then propagateOneAxis.
Result<OneAxisUncertainty> oneAxisUncertainty(const ProcessedRun& run,
                                              const OneAxisSettings& settings = {});

}  // namespace apsida::core
