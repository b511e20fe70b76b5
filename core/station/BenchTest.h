#pragma once
// The dividing-head bench test of the seed paper: five positions of a gyro whose input axis is
// horizontal, turned about the local vertical; "azimuth" = atan2(ω1, ω2) (paper-digest.md).

#include <optional>
#include <span>

#include "core/base/Result.h"
#include "core/station/RateSolver.h"

namespace apsida::core {

struct BenchRow {
    double w0First = 0.0, w90 = 0.0, w180 = 0.0, w270 = 0.0, w0Second = 0.0;  ///< [rad/s]
    std::optional<double> referenceAzimuth;                                   ///< [rad]
};

struct BenchResult {
    double omega1 = 0.0, omega2 = 0.0;  ///< [rad/s]
    double azimuth = 0.0;               ///< atan2(ω1, ω2) in [0, 2π)
    std::optional<double> error;        ///< azimuth − reference in (−π, π]
};

/// One row: the five means at nominal angles 0, 90, 180, 270, 360° and equal time steps.
Result<BenchResult> evaluateBenchRow(const BenchRow& row, RateEstimator estimator);

}  // namespace apsida::core
