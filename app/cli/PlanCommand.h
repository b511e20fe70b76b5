#pragma once
// `apsida-cli plan PLAN.csv --latitude DEG [--tool MODEL.json] [--tolerance-h M]
// [--tolerance-tvd M] [--tolerance-azimuth DEG] [--mode point|continuous] [--spacing M]
// [--positions K] [--out DIR]
// [--report FILE.pdf] [--lang en|ru]` (shared/spec/cli.md, extended): the survey programme a
// planned well needs with a tool, its predicted accuracy, the rig time and the verdict against the
// tolerances (core/planning).

#include <iosfwd>
#include <optional>
#include <string>

#include "core/sensor/ToolModel.h"

namespace apsida::cli {

/// The exit code of a plan no programme within the tool's limits meets (cli.md).
inline constexpr int kExitNoProgramme = 3;

struct PlanOptions {
    std::string planPath;
    double latitudeDeg = 0.0;
    core::ToolModel tool;
    std::optional<double> toleranceHorizontal, toleranceVertical;  ///< [m]
    std::optional<double> toleranceAzimuthDeg;  ///< every station's predicted 1σ azimuth [deg]
    std::string mode = "point";
    std::optional<double> spacing;  ///< [m]; none: the planner's choice
    std::optional<int> positions;   ///< per station (4…11); none: the planner's choice (5…9)
    std::string outDir;             ///< empty: `<plan name>-plan/` beside the plan
    std::string reportPath;         ///< empty: no PDF
    std::string language = "en";
};

/// Writes programme.csv and predicted-accuracy.csv (and the PDF) together (run/PlanOutputs.h),
/// prints the programme, the verdict and the rig
/// time; returns 0 when the programme meets the tolerances, 3 when none does. A bad plan throws
/// io::InputError (FILE:LINE).
int runPlan(const PlanOptions& options, std::ostream& out, std::ostream& err);

}  // namespace apsida::cli
