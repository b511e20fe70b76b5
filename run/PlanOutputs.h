#pragma once
// What `apsida-cli plan` and the desktop's Tools ▸ Plan a survey share (shared/spec/cli.md `plan`):
// the planner's settings from the user's inputs, the two tables (programme.csv,
// predicted-accuracy.csv, the contract's columns) and the one-page programme PDF, computed first
// and committed together (io::AtomicFileSet): a failure leaves none of them behind.

#include <optional>
#include <string>
#include <vector>

#include "core/planning/SurveyPlanner.h"
#include "core/sensor/ToolModel.h"
#include "run/Outputs.h"

namespace apsida::run {

/// The user's inputs to the planner, in the units the front ends take them.
struct PlanInputs {
    double latitudeDeg = 0.0;
    core::SurveyMode mode = core::SurveyMode::Point;
    /// 95 % horizontal semi-major axis and 95 % TVD half-width at TD [m]; none: not bounded.
    std::optional<double> toleranceHorizontal, toleranceVertical;
    /// Every station's predicted 1σ azimuth [deg]; none: not bounded.
    std::optional<double> toleranceAzimuthDeg;
    std::optional<double> spacing;  ///< point survey [m]; none: the planner's choice
    std::optional<int> positions;   ///< per station; none: the planner's choice
};

/// core::PlanSettings of the inputs (radians where core takes them).
core::PlanSettings planSettings(const PlanInputs& inputs);

/// The note of a stop in programme.csv (English words: the file is the contract's, not a page).
std::string programmeNote(const core::PlannedStop& stop);
/// programme.csv: `kind,md_m,positions,dwell_s,formula,note`, one row per stop or span.
std::string programmeCsv(const core::ProgrammeEvaluation& programme);
/// predicted-accuracy.csv: `md_m,ellipse95_major_m,ellipse95_minor_m,
/// ellipse95_major_azimuth_deg,tvd95_m`.
std::string predictedAccuracyCsv(const core::ProgrammeEvaluation& programme);

struct PlanOutputRequest {
    std::string folder;           ///< programme.csv and predicted-accuracy.csv go here
    std::string reportPath;       ///< the one-page programme (PDF); empty: none
    std::string language = "en";  ///< of the PDF: en or ru
    std::string planName;         ///< the plan file's name, as the PDF states it
    std::string toolName;         ///< the tool model's name
};

/// Every file of the request, computed (nothing is written); the PDF through
/// run/PassportModule.h. Throws std::runtime_error when one cannot be made.
std::vector<OutputFile> renderPlanOutputs(const core::SurveyPlan& plan, const PlanInputs& inputs,
                                          const PlanOutputRequest& request);

/// renderPlanOutputs, then every file committed together: all or none. Creates the folder (not
/// the PDF's). Returns the paths written, in order. Throws std::runtime_error naming the file.
std::vector<std::string> writePlanOutputs(const core::SurveyPlan& plan, const PlanInputs& inputs,
                                          const PlanOutputRequest& request);

}  // namespace apsida::run
