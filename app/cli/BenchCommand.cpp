#include "BenchCommand.h"

#include <cmath>
#include <ostream>
#include <sstream>

#include "core/base/Units.h"
#include "core/station/BenchTest.h"
#include "io/BenchTableReader.h"
#include "io/CsvFormat.h"
#include "io/InputError.h"

namespace apsida::cli {

using core::units::radpsToDegph;
using io::formatDegrees;
using io::formatFixed;

int runBench(const std::string& tablePath, core::RateEstimator estimator, std::ostream& out,
             std::ostream& log) {
    const auto rows = io::readBenchTable(tablePath);
    // Everything is computed before anything is printed: no half-written output.
    std::ostringstream csv;
    csv << "reference_deg,omega1_degph,omega2_degph,azimuth_deg,error_deg\n";
    double maxError = 0.0, sumSq = 0.0;
    int withReference = 0;
    for (const auto& r : rows) {
        const auto result = core::evaluateBenchRow(r.row, estimator);
        if (!result)
            throw io::InputError(tablePath, r.line, result.error());
        if (result->error) {
            maxError = std::max(maxError, std::abs(*result->error));
            sumSq += *result->error * *result->error;
            ++withReference;
        }
        csv << formatDegrees(r.row.referenceAzimuth) << ','
            << formatFixed(radpsToDegph(result->omega1)) << ','
            << formatFixed(radpsToDegph(result->omega2)) << ',' << formatDegrees(result->azimuth)
            << ',' << formatDegrees(result->error) << '\n';
    }
    out << csv.str();
    log << "bench: " << rows.size() << " rows, estimator " << core::toString(estimator);
    if (withReference > 0) {
        log << ", max |error| " << formatDegrees(maxError) << " deg, rms "
            << formatDegrees(std::sqrt(sumSq / withReference)) << " deg";
    }
    log << '\n';
    return 0;
}

}  // namespace apsida::cli
