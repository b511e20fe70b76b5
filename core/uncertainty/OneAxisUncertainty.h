#pragma once
// The one-axis tool's own position-uncertainty model, `apsida-1ax` (conventions §3–§7): the angle
// budget of a survey and its propagation (processing/RunUncertainty builds the budget of a
// processed run). Every survey point carries the σ its own processing
// predicted — a five-position station the σ_A of the formula selected for it (§4) and its σ_θ; a
// continuous point the σ_A after the closure (§6) — and those angle errors are propagated through
// the minimum-curvature courses (§7) to the covariance of north, east and vertical.
//
// Correlation from point to point:
// * a station's azimuth error is split into the part from the run's residual gyro scale factor
//   (one value per run, so shared by every station: δA_i = ∂A_i/∂k · k) and the rest (the noise
//   of the position means, the accelerometers), independent from station to station;
// * the latitude's share likewise (one value per run);
// * a continuous span's azimuth error is dominated by the initial (and closing) station's azimuth,
//   carried along the span: it is taken as one common error over the span, σ per point the
//   point's own; the span's bounding stations join it. Its inclination error (the accelerometers'
//   residual bias after the start station's fit) likewise, with the start station's σ_θ, as a
//   second source independent of the first;
// * a station's inclination error is independent from station to station.
//
// The covariance is relative to the first survey point (the trajectory tied there): the course
// from a tie-on above the first station is not included.

#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

#include "core/base/Result.h"
#include "core/trajectory/MinimumCurvature.h"
#include "core/trajectory/SurveyStation.h"

namespace apsida::core {

/// One error of the run shared by several points: its 1σ effect on each point's angles, and on
/// its measured depth.
struct OneAxisErrorSource {
    std::string name;                 ///< "gyro-scale", "latitude", "span 1 azimuth", …
    std::vector<double> azimuth;      ///< δA per survey point for a 1σ of the source [rad]
    std::vector<double> inclination;  ///< δθ per survey point [rad]
    /// A 1σ scale-factor error of the measured depth [1] (the cable's, conventions §8): every
    /// course is stretched by it, so that a point moves by depthScale (r_k − r_1) relative to the
    /// first (exact under minimum curvature: a course's displacement is linear in its length at
    /// fixed end attitudes). An offset of the depth moves every point alike and so nothing
    /// relative to the first.
    double depthScale = 0.0;
    /// One of the tool's own errors (the data sheet's), as against a station's or a span's.
    bool tool = false;
};

/// The angle errors of a survey: independent per point, and the shared sources.
struct OneAxisBudget {
    std::vector<SurveyStation> survey;
    std::vector<double> randomAzimuth;      ///< 1σ [rad], independent per point
    std::vector<double> randomInclination;  ///< 1σ [rad], independent per point
    std::vector<OneAxisErrorSource> shared;
};

struct OneAxisSettings {
    /// Split the stations' σ_A into the shared scale-factor / latitude part and the rest (false:
    /// every station's whole σ_A independent).
    bool sharedScaleFactor = true;
    /// A continuous span's azimuth (and inclination) error as one error common to the span
    /// (false: independent per point, which underestimates the plan error).
    bool correlatedSpans = true;
};

struct OneAxisUncertainty {
    /// 1σ covariance of (north, east, vertical down) [m²] per survey point, relative to the first.
    std::vector<Eigen::Matrix3d> covariance;
};

inline constexpr const char* kOneAxisModelName = "apsida-1ax";

/// A survey point with the σ its processing stated (a row of process's trajectory.csv).
struct OneAxisSurveyPoint {
    SurveyStation station;
    double sigmaAzimuth = 0.0;      ///< 1σ [rad]
    double sigmaInclination = 0.0;  ///< 1σ [rad]; 0 when not known
    SurveySource source = SurveySource::Station;
    /// The parts of those σ that are the tool's own errors, common to the run [rad]; 0 when not
    /// known.
    double sigmaAzimuthTool = 0.0;
    double sigmaInclinationTool = 0.0;
};

/// The budget of a survey as a file has it (the trajectory CSV's sigma_azimuth_deg,
/// sigma_inclination_deg, their tool parts and source columns). Without the stations' states the
/// tool's several errors are taken as one source common to the run (each point's tool part; more
/// correlated than the run's own budget, which keeps them apart), the rest as before: stations
/// independent, a continuous span (with its bounding stations) one common azimuth error, and its
/// continuous points one common inclination error; `depthScale` the cable's scale factor [1].
/// Errors: an empty survey.
Result<OneAxisBudget> oneAxisBudgetFromSurvey(std::span<const OneAxisSurveyPoint> survey,
                                              bool correlatedSpans = true, double depthScale = 0.0);

/// The spans of a survey: maximal runs of continuous points with the stations that bound them (a
/// station between two spans goes with the first), numbered from 0; −1 for a point outside every
/// span.
std::vector<int> spanGroups(std::span<const SurveySource> sources);

/// Propagates a budget through the minimum-curvature courses (derivatives of each course's
/// displacement by its end angles, numerically). Errors: sizes that do not match the survey, MD
/// not increasing.
Result<OneAxisUncertainty> propagateOneAxis(const OneAxisBudget& budget);

}  // namespace apsida::core
