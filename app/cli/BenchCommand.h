#pragma once
// `apsida-cli bench TABLE.csv [--estimator lsq|corrected|paper]` (shared/spec/cli.md).

#include <iosfwd>
#include <string>

#include "core/station/RateSolver.h"

namespace apsida::cli {

/// Prints the bench CSV to out and a summary to log; returns the process exit code.
/// Throws io::InputError on a bad table.
int runBench(const std::string& tablePath, core::RateEstimator estimator, std::ostream& out,
             std::ostream& log);

}  // namespace apsida::cli
