#include "UncertaintyCommand.h"

#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

#include "core/base/Units.h"
#include "core/trajectory/MinimumCurvature.h"
#include "core/uncertainty/OneAxisUncertainty.h"
#include "core/uncertainty/PositionUncertainty.h"
#include "io/AtomicFile.h"
#include "io/CsvFormat.h"
#include "io/ErrorModelReader.h"
#include "io/InputError.h"
#include "io/TrajectoryTable.h"

namespace apsida::cli {

namespace {

/// The contract's table (cli.md): md_m and the NEV covariance per survey row, printed or written
/// atomically to --out.
int writeCovariances(const io::SurveyTable& survey, const std::vector<Eigen::Matrix3d>& covariance,
                     const UncertaintyOptions& options, std::ostream& out, std::ostream& err) {
    std::string csv = "md_m,nn_m2,ne_m2,nv_m2,ee_m2,ev_m2,vv_m2\n";
    char line[256];
    for (std::size_t k = 0; k < survey.rows.size(); ++k) {
        const auto& c = covariance[k];
        std::snprintf(line, sizeof line, "%.4f,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n",
                      survey.rows[k].station.measuredDepth, c(0, 0), c(0, 1), c(0, 2), c(1, 1),
                      c(1, 2), c(2, 2));
        csv += line;
    }
    if (options.outPath.empty()) {
        out << csv;
    } else {
        io::writeFileAtomically(options.outPath, csv);
        err << "uncertainty: " << survey.rows.size() << " stations written to " << options.outPath
            << '\n';
    }
    return 0;
}

/// `--model apsida-1ax`: the one-axis tool's own model from a survey CSV that carries each point's
/// σ (the trajectory CSV of `process`: sigma_azimuth_deg, source; sigma_inclination_deg if there).
int runOneAxisUncertainty(const UncertaintyOptions& options, std::ostream& out, std::ostream& err) {
    const io::SurveyTable survey = io::readSurveyTable(options.surveyPath);
    if (!survey.hasSigmaAzimuth)
        throw io::InputError(options.surveyPath, survey.headerLine,
                             "the apsida-1ax model needs the tool's own σ per point: a "
                             "sigma_azimuth_deg column (the trajectory CSV of `process` has it)");
    std::vector<core::OneAxisSurveyPoint> points;
    points.reserve(survey.rows.size());
    for (const io::SurveyRow& row : survey.rows) {
        core::OneAxisSurveyPoint p;
        p.station = row.station;
        p.sigmaAzimuth = row.sigmaAzimuth.value_or(0.0);
        p.sigmaInclination = row.sigmaInclination.value_or(0.0);
        p.sigmaAzimuthTool = row.sigmaAzimuthTool.value_or(0.0);
        p.sigmaInclinationTool = row.sigmaInclinationTool.value_or(0.0);
        p.source = row.source;
        points.push_back(p);
    }
    auto budget = core::oneAxisBudgetFromSurvey(points, true, options.tool.depth.scaleFactorSigma);
    if (!budget) {
        err << "apsida-cli: uncertainty: " << budget.error() << '\n';
        return 1;
    }
    err << "uncertainty: apsida-1ax from the file's σ: the tool's part one error common to the "
           "run, the rest of a station's independent, a continuous span's one common azimuth "
           "error; the depth scale factor "
        << io::formatFixed(options.tool.depth.scaleFactorSigma * 1e6, 0) << " ppm"
        << (survey.hasSigmaInclination ? ""
                                       : "; no sigma_inclination_deg column: inclination errors 0")
        << '\n';
    const auto result = core::propagateOneAxis(*budget);
    if (!result) {
        err << "apsida-cli: uncertainty: " << result.error() << '\n';
        return 1;
    }
    return writeCovariances(survey, result->covariance, options, out, err);
}

}  // namespace

int runUncertainty(const UncertaintyOptions& options, std::ostream& out, std::ostream& err) {
    if (options.model == core::kOneAxisModelName)
        return runOneAxisUncertainty(options, out, err);
    const core::ErrorModel model = io::loadErrorModel(options.model);
    const io::SurveyTable survey = io::readSurveyTable(options.surveyPath);
    const auto path = core::minimumCurvature(survey.stations());
    if (!path)
        throw io::InputError(options.surveyPath, path.error());
    for (const std::string& note : model.assumptions)
        err << "uncertainty: " << model.name << ": assumed " << note << '\n';
    const auto result =
        core::propagateErrorModel(model, path.value(), core::units::degToRad(options.latitudeDeg));
    if (!result) {
        err << "apsida-cli: uncertainty: " << result.error() << '\n';
        return 1;
    }
    return writeCovariances(survey, result->covariance, options, out, err);
}

}  // namespace apsida::cli
