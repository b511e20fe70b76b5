#include "run/PlanOutputs.h"

#include <filesystem>
#include <stdexcept>

#include "core/base/Units.h"
#include "io/CsvFormat.h"
#include "run/PassportModule.h"

namespace apsida::run {

namespace fs = std::filesystem;
using io::formatDegrees;
using io::formatFixed;

core::PlanSettings planSettings(const PlanInputs& inputs) {
    core::PlanSettings s;
    s.latitude = core::units::degToRad(inputs.latitudeDeg);
    s.mode = inputs.mode;
    s.toleranceHorizontal = inputs.toleranceHorizontal;
    s.toleranceVertical = inputs.toleranceVertical;
    if (inputs.toleranceAzimuthDeg)
        s.toleranceAzimuth = core::units::degToRad(*inputs.toleranceAzimuthDeg);
    s.spacing = inputs.spacing;
    s.positions = inputs.positions;
    return s;
}

std::string programmeNote(const core::PlannedStop& s) {
    switch (s.note) {
        case core::StopNote::Initial:
            return "initial station";
        case core::StopNote::Closing:
            return "closing station at TD";
        case core::StopNote::QuadrantExtra:
            return "quadrant-weak (" + formatFixed(s.quadrantSigmas, 1) +
                   " sigma): add a position (" + std::to_string(s.programme.positions + 1) +
                   " in all)";
        case core::StopNote::QuadrantNeighbour:
            return "quadrant-weak (" + formatFixed(s.quadrantSigmas, 1) +
                   " sigma): survey a firm station nearer, the processing takes the branch from it";
        case core::StopNote::Intermediate:
            return "intermediate station: bounds the drift";
        case core::StopNote::AfterBridge:
            return "after the near-vertical stretch the run bridges";
        case core::StopNote::None:
            break;
    }
    return "";
}

std::string programmeCsv(const core::ProgrammeEvaluation& p) {
    std::string csv = "kind,md_m,positions,dwell_s,formula,note\n";
    for (std::size_t i = 0; i < p.stops.size(); ++i) {
        const core::PlannedStop& s = p.stops[i];
        csv += "station," + formatFixed(s.measuredDepth) + ',' +
               std::to_string(s.programme.positions) + ',' + formatFixed(s.programme.dwell) + ',' +
               std::string(core::toString(s.formula)) + ',' + io::csvField(programmeNote(s)) + '\n';
        if (i < p.spans.size()) {
            const core::PlannedSpan& span = p.spans[i];
            csv += "span," + formatFixed(span.fromDepth) + ",,,," +
                   io::csvField("continuous to " + formatFixed(span.toDepth, 1) + " m at " +
                                formatFixed(span.speed, 2) +
                                " m/s at most, the frame held near the apsidal plane") +
                   '\n';
        }
    }
    return csv;
}

std::string predictedAccuracyCsv(const core::ProgrammeEvaluation& p) {
    std::string csv =
        "md_m,ellipse95_major_m,ellipse95_minor_m,ellipse95_major_azimuth_deg,tvd95_m\n";
    for (const core::PredictedPoint& a : p.accuracy) {
        const core::PointAccuracy& x = a.accuracy;
        csv += formatFixed(a.measuredDepth) + ',' + formatFixed(x.horizontal.semiMajor) + ',' +
               formatFixed(x.horizontal.semiMinor) + ',' +
               (x.orientationDefined ? formatDegrees(x.horizontal.orientation) : std::string()) +
               ',' + formatFixed(x.vertical95) + '\n';
    }
    return csv;
}

std::vector<OutputFile> renderPlanOutputs(const core::SurveyPlan& plan, const PlanInputs& inputs,
                                          const PlanOutputRequest& request) {
    const fs::path dir(request.folder);
    std::vector<OutputFile> files;
    files.push_back({(dir / "programme.csv").string(), programmeCsv(plan.programme)});
    files.push_back(
        {(dir / "predicted-accuracy.csv").string(), predictedAccuracyCsv(plan.programme)});
    if (!request.reportPath.empty()) {
        const core::PlanSettings s = planSettings(inputs);
        files.push_back({request.reportPath,
                         renderPlanReport(plan, request.planName, request.toolName, s.latitude,
                                          s.toleranceHorizontal, s.toleranceVertical,
                                          s.toleranceAzimuth, request.language)});
    }
    return files;
}

std::vector<std::string> writePlanOutputs(const core::SurveyPlan& plan, const PlanInputs& inputs,
                                          const PlanOutputRequest& request) {
    return commitFiles(request.folder, renderPlanOutputs(plan, inputs, request));
}

}  // namespace apsida::run
