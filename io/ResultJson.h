#pragma once
// The whole result of a processed run as JSON, for other programs: the software and the source,
// the site, the settings, every station (segment, positions, solution with every formula and σ,
// QC flags), every continuous span (closure, points), the merged survey, the trajectory (with the
// grid values and the tool's own 1σ NEV covariance `covarianceNev_m2` when given; "uncertainty"
// names the model; "uncertainty.atTd" the 95 % ellipse and TVD half-width at the deepest point,
// null when no accuracy is stated), the in-run / out-run comparison, the run's QC and every
// warning ("warnings": file, line (0: none applies), the stable kind code, the English text, its
// values and the sample's time_s or null; io/Warning.h). Beside each text of core's messages its
// kind code (reasonKinds, flagKinds, …: core/base/Message.h).
//
// Units are in the keys: "_m", "_s", "_deg", "_deg_per_h", "_g" (g0), "_deg_per_10m"; a value
// not defined (NaN, a missing optional) is null. The station state vector and its covariance
// are in SI units (rad, rad/s, g0) in the order of core/station/StationState.h.

#include <string>

#include "ExportContext.h"
#include "core/processing/Processing.h"

namespace apsida::io {

/// "format" of the document, and its "formatVersion" (raised when a key changes meaning).
inline constexpr const char* kResultJsonFormat = "apsida-result";
inline constexpr int kResultJsonVersion = 1;

/// The JSON text, indented by indent spaces (negative: one line), ending in '\n'.
std::string resultJson(const core::ProcessedRun& run, const core::ProcessingSettings& settings,
                       const ExportContext& context, int indent = 2);

}  // namespace apsida::io
