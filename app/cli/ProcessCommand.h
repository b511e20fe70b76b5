#pragma once
// `apsida-cli process LOG.las ...` (shared/spec/cli.md): the command line onto the run layer
// (run/Run.h, run/Outputs.h), then the summary printed.

#include <cstddef>
#include <iosfwd>
#include <string>

#include "io/ProjectFile.h"
#include "run/Outputs.h"

namespace apsida::cli {

struct ProcessRequest {
    std::string logPath;
    std::string outDir;            ///< empty: `<log name without .las>-apsida/` beside the log
    io::ProjectSettings settings;  ///< the processing settings the flags give
    run::OutputRequest outputs;    ///< its folder is set from outDir
};

/// Warnings printed after the summary at most (cli.md "Warnings"); then "and N more".
inline constexpr std::size_t kShownWarnings = 20;

/// Returns the exit code. Throws io::InputError on a bad log (nothing is written then).
int runProcess(const ProcessRequest& request, std::ostream& out, std::ostream& err);

}  // namespace apsida::cli
