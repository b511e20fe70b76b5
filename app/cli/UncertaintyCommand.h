#pragma once
// `apsida-cli uncertainty SURVEY.csv --model NAME --latitude DEG [--out FILE.csv]`
// (shared/spec/cli.md): the 1σ covariance of north, east and vertical at every survey row.

#include <iosfwd>
#include <string>

#include "core/sensor/ToolModel.h"

namespace apsida::cli {

struct UncertaintyOptions {
    std::string surveyPath;
    std::string model;  ///< a built-in name or the path of an ISCWSA JSON model
    double latitudeDeg = 0.0;
    std::string outPath;   ///< empty: standard output
    core::ToolModel tool;  ///< apsida-1ax: the tool's data sheet (`--tool FILE.json`)
};

/// Prints `md_m,nn_m2,ne_m2,nv_m2,ee_m2,ev_m2,vv_m2` (or writes it atomically to outPath); returns
/// the exit code. Bad files throw io::InputError; a term that cannot be evaluated is exit 1.
int runUncertainty(const UncertaintyOptions& options, std::ostream& out, std::ostream& err);

}  // namespace apsida::cli
