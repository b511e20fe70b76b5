#include "core/station/BenchTest.h"

#include <array>
#include <cmath>

#include "core/base/Units.h"

namespace apsida::core {

Result<BenchResult> evaluateBenchRow(const BenchRow& row, RateEstimator estimator) {
    const std::array<double, 5> rates{row.w0First, row.w90, row.w180, row.w270, row.w0Second};
    std::array<RateObservation, 5> obs{};
    for (std::size_t k = 0; k < obs.size(); ++k) {
        obs[k].angleIncrement = static_cast<double>(k) * units::kPi / 2.0;
        obs[k].time = static_cast<double>(k);  // equal dwells; the unit of time cancels
        obs[k].rate = rates[k];
        obs[k].variance = 1.0;  // equal weights: the bench gives no scatter
    }
    Result<RateSolution> s = solveRates(obs, estimator);
    if (!s)
        return Error{s.error()};
    BenchResult r;
    r.omega1 = s->omega1;
    r.omega2 = s->omega2;
    r.azimuth = units::wrapTwoPi(std::atan2(r.omega1, r.omega2));
    if (row.referenceAzimuth)
        r.error = units::wrapPi(r.azimuth - *row.referenceAzimuth);
    return r;
}

}  // namespace apsida::core
