#pragma once
// The truth CSV the simulator writes beside its log, with the columns of
// shared/reference/sample-logs/README.md for its kind: per point station, or along a continuous
// run.

#include <string>

#include "core/simulation/ProbeSimulator.h"

namespace apsida::io {

/// The point stations' truth, or — for a run with a continuous span — the path every 10 m.
std::string truthCsv(const core::SimulationTruth& truth);

}  // namespace apsida::io
