#include "UncertaintyCommand.h"

#include <cstdio>
#include <ostream>
#include <string>

#include "core/MinimumCurvature.h"
#include "core/PositionUncertainty.h"
#include "core/Units.h"
#include "io/AtomicFile.h"
#include "io/ErrorModelReader.h"
#include "io/InputError.h"
#include "io/TrajectoryTable.h"

namespace apsida::cli {

int runUncertainty(const UncertaintyOptions& options, std::ostream& out, std::ostream& err) {
    const core::ErrorModel model = io::loadErrorModel(options.model);
    const io::SurveyTable survey = io::readSurveyTable(options.surveyPath);
    const auto path = core::minimumCurvature(survey.stations);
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
    std::string csv = "md_m,nn_m2,ne_m2,nv_m2,ee_m2,ev_m2,vv_m2\n";
    char line[256];
    for (std::size_t k = 0; k < survey.stations.size(); ++k) {
        const auto& c = result->covariance[k];
        std::snprintf(line, sizeof line, "%.4f,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n",
                      survey.stations[k].measuredDepth, c(0, 0), c(0, 1), c(0, 2), c(1, 1), c(1, 2),
                      c(2, 2));
        csv += line;
    }
    if (options.outPath.empty()) {
        out << csv;
    } else {
        io::writeFileAtomically(options.outPath, csv);
        err << "uncertainty: " << survey.stations.size() << " stations written to "
            << options.outPath << '\n';
    }
    return 0;
}

}  // namespace apsida::cli
