#pragma once
// `apsida-cli simulate SCENARIO [--out FILE.las] [--seed N] [--rate HZ]` (shared/spec/cli.md):
// a raw probe log of a named scenario and `<FILE>.truth.csv` beside it.

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>

namespace apsida::cli {

struct SimulateOptions {
    std::string scenario;
    std::string outPath;                ///< empty: `<scenario>.las` in the current folder
    std::optional<std::uint64_t> seed;  ///< the scenario's own seed when not given
    std::optional<double> sampleRate;   ///< [Hz]; the scenario's when not given
};

/// Returns the exit code; an unknown scenario is a usage error (2).
int runSimulate(const SimulateOptions& options, std::ostream& out, std::ostream& err);

}  // namespace apsida::cli
