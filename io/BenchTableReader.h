#pragma once
// The dividing-head bench table of `apsida-cli bench` (shared/spec/cli.md): a CSV with '#'
// comments whose header names at least w0_1,w90,w180,w270,w0_2 (°/h), optionally reference_deg.

#include <string>
#include <vector>

#include "core/station/BenchTest.h"

namespace apsida::io {

struct BenchTableRow {
    std::size_t line = 0;
    core::BenchRow row;  ///< rates in rad/s, reference in rad
};

/// Reads and checks the table; throws InputError naming the file and line on anything wrong.
std::vector<BenchTableRow> readBenchTable(const std::string& path);

}  // namespace apsida::io
