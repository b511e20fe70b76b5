#pragma once
// The in-run / out-run comparison of the same well (conventions §6, beyond the paper): the
// continuous passes down and up compared at the depths both reached, and point stations surveyed
// twice at the same depth, against the usual acceptance of the trade.

#include <vector>

#include "core/base/Units.h"
#include "core/processing/RunSurvey.h"

namespace apsida::core {

struct ComparisonSettings {
    double inclinationTolerance = 0.23 * units::kDegree;  ///< |ΔInc| at most [rad]
    double azimuthTolerance = 1.0 * units::kDegree;       ///< |ΔAz| at most, above … [rad]
    double azimuthToleranceLow = 5.0 * units::kDegree;    ///< … and below …
    double lowInclination = 10.0 * units::kDegree;        ///< … this inclination [rad]
    double stationDepthTolerance = 1.0;  ///< two stations are at the same depth within [m]
};

struct ComparisonRow {
    enum class Kind { Continuous, Station };
    Kind kind = Kind::Continuous;
    double measuredDepth = 0.0;                        ///< [m]
    double inclinationIn = 0.0, inclinationOut = 0.0;  ///< [rad]
    double azimuthIn = 0.0, azimuthOut = 0.0;          ///< [rad]
    double inclinationDifference = 0.0;                ///< out − in [rad]
    double azimuthDifference = 0.0;                    ///< out − in, wrapped to (−π, π] [rad]
    double azimuthTolerance = 0.0;  ///< the one that applies at this inclination [rad]
    bool accepted = false;
};

/// The rows in MD order; empty when the run has no second pass.
std::vector<ComparisonRow> compareInRunOutRun(const RunSurvey& run,
                                              const ComparisonSettings& settings = {});

}  // namespace apsida::core
