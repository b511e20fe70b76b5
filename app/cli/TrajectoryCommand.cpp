#include "TrajectoryCommand.h"

#include <ostream>
#include <sstream>
#include <vector>

#include "core/base/Units.h"
#include "core/trajectory/MinimumCurvature.h"
#include "io/AtomicFile.h"
#include "io/InputError.h"
#include "io/NumberParsing.h"
#include "io/TrajectoryTable.h"

namespace apsida::cli {

core::TieOn parseTieOn(const std::string& text) {
    std::vector<double> v;
    std::stringstream ss(text);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
        const std::optional<double> x = io::parseDouble(cell);
        if (!x)
            throw io::InputError("--tie-on", "'" + cell + "' is not a number");
        v.push_back(*x);
    }
    if (v.size() != 4 && v.size() != 6)
        throw io::InputError("--tie-on", "expected MD,TVD,N,E or MD,TVD,N,E,INC,AZ");
    core::TieOn tie{v[0], v[1], v[2], v[3], std::nullopt, std::nullopt};
    if (v.size() == 6) {
        if (v[4] < 0.0 || v[4] > 180.0)
            throw io::InputError("--tie-on", "inclination outside 0...180 deg");
        tie.inclination = core::units::degToRad(v[4]);
        tie.azimuth = core::units::wrapTwoPi(core::units::degToRad(v[5]));
    }
    return tie;
}

int runTrajectory(const std::string& surveyPath, const std::string& outPath,
                  const std::optional<core::TieOn>& tieOn, std::ostream& out, std::ostream& err) {
    const io::SurveyTable survey = io::readSurveyTable(surveyPath);
    const auto path = core::minimumCurvature(survey.stations(), tieOn);
    if (!path)
        throw io::InputError(surveyPath, path.error());
    const std::string csv = io::trajectoryCsv(path.value());
    if (outPath.empty()) {
        out << csv;
    } else {
        io::writeFileAtomically(outPath, csv);
        err << "trajectory: " << survey.rows.size() << " stations written to " << outPath << '\n';
    }
    return 0;
}

}  // namespace apsida::cli
