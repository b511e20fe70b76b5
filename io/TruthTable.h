#pragma once
// The truth CSV the simulator writes beside its log, with the columns of
// shared/reference/sample-logs/README.md for its kind: per point station, or along a continuous
// run.

#include <string>
#include <vector>

#include "core/simulation/ProbeSimulator.h"

namespace apsida::io {

/// The point stations' truth, or — for a run with a continuous span — the path every 10 m.
std::string truthCsv(const core::SimulationTruth& truth);

/// One row of a truth file as the azimuth-error view compares it: MD [m], inclination and
/// azimuth [rad].
struct TruthPoint {
    double measuredDepth = 0.0, inclination = 0.0, azimuth = 0.0;
};

/// Reads a truth file (columns md_m, inclination_deg, azimuth_deg among others, MD ascending) as
/// every CSV table is read (io::CsvTable: '#' comments, quotes, CRLF, the FileBytes messages).
/// Throws InputError (FILE:LINE: what) on a file that is not one: a missing column, a cell that is
/// empty or not a finite number, MD going back.
std::vector<TruthPoint> readTruthTable(const std::string& path);

/// The truth file the simulator writes beside a log: <folder>/<stem>.truth.csv.
std::string truthPathBeside(const std::string& logPath);

}  // namespace apsida::io
