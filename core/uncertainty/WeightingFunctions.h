#pragma once
// The weighting functions of the ISCWSA error models evaluated at one survey station: the
// sensitivity of measured depth, inclination and azimuth to a unit error (SPE 67616 eq. 2), the
// singularity substitutes at a vertical station, and the continuous-gyro recurrences of SPE 90408
// (Tables 6–8). A function that cannot be evaluated (cos I = 0 under a 1/cos I, a missing running
// speed) returns an error, never a zero.

#include <Eigen/Core>
#include <optional>

#include "core/base/Result.h"
#include "core/uncertainty/ErrorModel.h"

namespace apsida::core {

/// One survey station as the weighting functions see it (SI, true azimuth).
struct WeightStation {
    double measuredDepth = 0.0;  ///< [m]
    double inclination = 0.0;    ///< [rad]
    double azimuth = 0.0;        ///< [rad]
    double verticalDepth = 0.0;  ///< TVD [m]
};

struct WeightContext {
    WeightStation station;
    std::optional<WeightStation> previous;  ///< none at the first station
    double latitude = 0.0;                  ///< φ [rad]
    ToolParameters tool;
};

/// The weight of one term at one station.
struct Weight {
    /// ∂(MD, I, A)/∂ε, in m and rad per unit of the term's SI magnitude.
    Eigen::Vector3d dia = Eigen::Vector3d::Zero();
    /// At a vertical station, where the azimuth weight is singular: the limit of
    /// (∂r/∂I·dI + ∂r/∂A·dA) per half course length, in north/east/vertical; it replaces the
    /// inclination and azimuth part of the propagation (ISCWSA Rev 4 "singularities").
    std::optional<Eigen::Vector3d> singularNev;
    /// For the course terms (XCL): the error of the course that ends at this station, directly in
    /// north/east/vertical [m per unit ε]; the term then does not go through ∂r/∂p.
    std::optional<Eigen::Vector3d> courseNev;
};

/// sin I below which a station counts as vertical for the singularity substitutes.
inline constexpr double kVerticalSine = 1e-9;

/// The weight of a non-recurrence function at the context's station.
Result<Weight> evaluateWeight(WeightingFunction function, const WeightContext& context);

/// One step of a continuous-mode recurrence from the previous station to this one: the new state
/// h [s for the drifts, √s for the random walks] from the previous state. Needs a previous station
/// and the running speed.
Result<double> recurrenceStep(WeightingFunction function, double state,
                              const WeightContext& context);

}  // namespace apsida::core
