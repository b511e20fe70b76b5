#pragma once
// Williamson's propagation (SPE 67616) of an ISCWSA error model along a survey to the covariance
// of north, east and vertical (down) at every station, with the gyro specifics of SPE 90408:
// inclination gating, the stationary initialisation carried into the continuous section (at the
// gate inclination, interpolated between the stations that bracket it), re-initialisation on every
// return to the stationary section, and the drift / random-walk recurrences of the continuous mode.

#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

#include "core/base/Result.h"
#include "core/trajectory/MinimumCurvature.h"
#include "core/uncertainty/ErrorModel.h"

namespace apsida::core {

struct PositionUncertainty {
    /// 1σ covariance of (north, east, vertical) [m²] at every station, in the survey's azimuth
    /// reference.
    std::vector<Eigen::Matrix3d> covariance;
    /// The same per term, in the model's order (filled only when asked for).
    std::vector<std::vector<Eigen::Matrix3d>> perTerm;
};

/// Propagates the model along the trajectory (from minimumCurvature; its azimuths are the AzT of
/// the weighting functions). latitude φ [rad]. Errors: a term that cannot be evaluated at some
/// station (the message names the term and the station), an inclination beyond the model's range,
/// a latitude at a pole, an empty trajectory.
Result<PositionUncertainty> propagateErrorModel(const ErrorModel& model,
                                                std::span<const TrajectoryPoint> trajectory,
                                                double latitude, bool keepPerTerm = false);

}  // namespace apsida::core
