#include "PlanCommand.h"

#include <cmath>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "core/base/Units.h"
#include "core/planning/SurveyPlanner.h"
#include "io/AtomicFile.h"
#include "io/CsvFormat.h"
#include "io/InputError.h"
#include "io/TrajectoryTable.h"
#include "run/PlanOutputs.h"

namespace apsida::cli {

namespace fs = std::filesystem;
using io::formatDegrees;
using io::formatFixed;

namespace {

std::string formulaName(const core::PlannedStop& s) {
    return std::string(core::toString(s.formula));
}

std::string duration(double seconds) {
    const long s = std::lround(seconds);
    return std::to_string(s / 3600) + " h " + std::to_string((s % 3600) / 60) + " min (" +
           std::to_string(s) + " s)";
}

fs::path outputFolder(const PlanOptions& o) {
    if (!o.outDir.empty())
        return o.outDir;
    const fs::path plan(o.planPath);
    return plan.parent_path() / (plan.stem().string() + "-plan");
}

std::string limitText(core::Limit limit, const core::SurveyPlan& plan,
                      const core::ToolModel& tool) {
    switch (limit) {
        case core::Limit::Dwell:
            return "the longest useful dwell (" +
                   formatFixed(std::min(plan.allanDwell, tool.limits.maxDwell), 0) +
                   " s: the Allan dwell within the tool's " + formatFixed(tool.limits.maxDwell, 0) +
                   " s) is not enough";
        case core::Limit::Spacing:
            return "minimum curvature's error at the closest station spacing tried (" +
                   formatFixed(plan.spacing, 0) + " m)";
        case core::Limit::None:
            break;
    }
    return "";
}

}  // namespace

int runPlan(const PlanOptions& options, std::ostream& out, std::ostream& err) {
    const io::SurveyTable table = io::readSurveyTable(options.planPath);
    if (table.rows.size() < 2)
        throw io::InputError(options.planPath, "a plan needs at least 2 rows (MD, inc, az)");
    run::PlanInputs inputs;
    inputs.latitudeDeg = options.latitudeDeg;
    inputs.mode =
        options.mode == "continuous" ? core::SurveyMode::Continuous : core::SurveyMode::Point;
    inputs.toleranceHorizontal = options.toleranceHorizontal;
    inputs.toleranceVertical = options.toleranceVertical;
    inputs.toleranceAzimuthDeg = options.toleranceAzimuthDeg;
    inputs.spacing = options.spacing;
    inputs.positions = options.positions;
    const core::PlanSettings settings = run::planSettings(inputs);
    const std::vector<core::SurveyStation> plan = table.stations();
    const core::Result<core::SurveyPlan> result = core::planSurvey(plan, options.tool, settings);
    if (!result) {
        err << "apsida-cli: plan: " << result.error() << '\n';
        return 1;
    }
    const core::SurveyPlan& p = *result;
    const core::ProgrammeEvaluation& e = p.programme;

    out << options.planPath << ": " << plan.size() << " rows, MD "
        << formatFixed(plan.front().measuredDepth, 1) << " to "
        << formatFixed(plan.back().measuredDepth, 1) << " m; latitude "
        << formatFixed(options.latitudeDeg, 4) << " deg; tool " << options.tool.name << "; mode "
        << options.mode << '\n';
    const core::StationProgramme& sp = e.stops.front().programme;
    out << "programme: " << e.stops.size() << " stations";
    if (p.mode == core::SurveyMode::Continuous)
        out << " (initial, closing, " << e.stops.size() - 2
            << " between), continuous between them at " << formatFixed(p.speed, 2)
            << " m/s at most";
    else
        out << (options.spacing ? " at the given spacing " : " every ") << formatFixed(p.spacing, 0)
            << " m";
    out << ", " << sp.positions << " positions x " << formatFixed(sp.dwell, 0) << " s dwell ("
        << (options.positions ? "positions as given; " : "") << "the gyro's Allan dwell "
        << formatFixed(p.allanDwell, 0) << " s); rig time " << duration(e.rigTime) << '\n';
    for (const core::PlannedStop& s : e.stops) {
        out << "  station " << formatFixed(s.measuredDepth, 2) << " m  " << s.programme.positions
            << " x " << formatFixed(s.programme.dwell, 0) << " s  " << formulaName(s)
            << "  sigma A "
            << (s.formula == core::AzimuthFormula::Vertical ? std::string("-")
                                                            : formatDegrees(s.sigmaAzimuth, 3))
            << " deg";
        const std::string note = run::programmeNote(s);
        if (!note.empty())
            out << "  " << note;
        out << '\n';
    }
    const core::PointAccuracy& td = e.accuracy.back().accuracy;
    out << "predicted at TD " << formatFixed(e.accuracy.back().measuredDepth, 2)
        << " m (relative to the first station): 95 % ellipse "
        << formatFixed(td.horizontal.semiMajor, 3) << " x "
        << formatFixed(td.horizontal.semiMinor, 3) << " m, TVD +-" << formatFixed(td.vertical95, 3)
        << " m; minimum curvature's error against the plan "
        << formatFixed(e.methodError.head<2>().norm(), 3) << " m in plan, "
        << formatFixed(std::abs(e.methodError.z()), 3) << " m in TVD\n";
    out << "verdict: ";
    const bool bounded =
        options.toleranceHorizontal || options.toleranceVertical || options.toleranceAzimuthDeg;
    if (!bounded) {
        out << "no tolerance given: the cheapest programme\n";
    } else {
        out << (p.meets ? "meets the tolerance"
                        : "no programme within the tool's limits meets the tolerance");
        if (options.toleranceHorizontal)
            out << "; horizontal " << formatFixed(e.horizontal95, 3)
                << (e.horizontal95 <= *options.toleranceHorizontal ? " <= " : " > ")
                << formatFixed(*options.toleranceHorizontal, 3) << " m";
        if (options.toleranceVertical)
            out << "; TVD " << formatFixed(e.vertical95, 3)
                << (e.vertical95 <= *options.toleranceVertical ? " <= " : " > ")
                << formatFixed(*options.toleranceVertical, 3) << " m";
        if (options.toleranceAzimuthDeg) {
            const double worst = core::units::radToDeg(e.worstSigmaAzimuth);
            out << "; station sigma A " << formatFixed(worst, 3)
                << (worst <= *options.toleranceAzimuthDeg ? " <= " : " > ")
                << formatFixed(*options.toleranceAzimuthDeg, 3) << " deg (the largest, at "
                << formatFixed(e.worstSigmaAzimuthDepth, 2) << " m)";
        }
        out << "; binding: "
            << (e.binding == core::Binding::Vertical  ? "the TVD tolerance"
                : e.binding == core::Binding::Azimuth ? "the azimuth tolerance"
                                                      : "the horizontal tolerance");
        if (!p.meets)
            out << " (" << limitText(p.limit, p, options.tool) << ")";
        out << '\n';
        if (options.toleranceHorizontal || options.toleranceVertical) {
            out << "  chance that the true error at TD is within the tolerance:";
            if (options.toleranceHorizontal)
                out << " horizontal "
                    << formatFixed(
                           100.0 * core::chanceWithinHorizontal(e, *options.toleranceHorizontal), 1)
                    << " %";
            if (options.toleranceVertical)
                out << (options.toleranceHorizontal ? "," : "") << " TVD "
                    << formatFixed(
                           100.0 * core::chanceWithinVertical(e, *options.toleranceVertical), 1)
                    << " %";
            out << '\n';
        }
        if (p.meets && p.cheaperStation)
            out << "  one notch cheaper, " << p.cheaperStationProgramme.positions << " positions x "
                << formatFixed(p.cheaperStationProgramme.dwell, 0) << " s dwell: horizontal "
                << formatFixed(p.cheaperStation->horizontal95, 3) << " m, TVD "
                << formatFixed(p.cheaperStation->vertical95, 3) << " m\n";
        if (p.meets && p.fewerStations)
            out << "  one notch cheaper, one station fewer: horizontal "
                << formatFixed(p.fewerStations->horizontal95, 3) << " m, TVD "
                << formatFixed(p.fewerStations->vertical95, 3) << " m\n";
    }

    run::PlanOutputRequest request;
    request.folder = outputFolder(options).string();
    request.reportPath = options.reportPath;
    request.language = options.language;
    request.planName = fs::path(options.planPath).filename().string();
    request.toolName = options.tool.name;
    try {
        run::writePlanOutputs(p, inputs, request);
    } catch (const std::exception& ex) {
        err << "apsida-cli: plan: " << ex.what() << '\n';
        return 1;
    }
    err << "plan: programme.csv and predicted-accuracy.csv written to " << request.folder << '\n';
    if (!options.reportPath.empty())
        err << "plan: the programme (PDF, " << options.language << ") written to "
            << options.reportPath << '\n';
    return p.meets ? 0 : kExitNoProgramme;
}

}  // namespace apsida::cli
