#pragma once
// `apsida-cli process LOG.las ...` (shared/spec/cli.md): finds the stations of a raw log, solves
// them, writes stations.csv and trajectory.csv into the output folder and prints a summary.

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "core/base/RawLog.h"
#include "core/station/RateSolver.h"
#include "core/station/StationSettings.h"

namespace apsida::cli {

struct ProcessOptions {
    std::string logPath;
    std::string outDir;                 ///< empty: `<log name without .las>-apsida/` beside the log
    std::optional<double> latitudeDeg;  ///< overrides the log's LATI
    core::RateEstimator estimator = core::RateEstimator::LeastSquares;
    core::FormulaPolicy formula = core::FormulaPolicy::Auto;
    double step = 10.0;                ///< between output points of a continuous span [m]
    std::optional<core::TieOn> tieOn;  ///< overrides the log's TIE* parameters
    bool openEnded = false;            ///< do not close continuous spans on the next station
    std::string grid = "utm";          ///< map grid (geodesy::GridSystem::parse); "none": no grid
    std::string reportPath;            ///< the well passport (PDF); empty: none
    std::string language = "en";       ///< of the passport: en or ru
    /// Exports written beside stations.csv: any of csv (survey.csv), las (survey.las), witsml
    /// (trajectory.xml), json (result.json).
    std::vector<std::string> exports;
    std::string csvLocale = "point";  ///< survey.csv: point (",", ".") or comma (";", ",", Russian)
};

/// Returns the exit code. Throws io::InputError on a bad log (nothing is written then).
int runProcess(const ProcessOptions& options, std::ostream& out, std::ostream& err);

}  // namespace apsida::cli
