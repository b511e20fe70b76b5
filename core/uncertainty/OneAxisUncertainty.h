#pragma once
// The one-axis tool's own position-uncertainty model, `apsida-1ax` (conventions §3–§8): a survey's
// angle budget and its propagation. A budget (OneAxisBudget) is the survey, each point's
// independent 1σ azimuth and inclination error, and the errors several points share
// (OneAxisErrorSource: a 1σ effect on every point's angles, and a depth scale factor that stretches
// every course). propagateOneAxis takes each through the minimum-curvature courses (§7) to the
// covariance of north, east and vertical, relative to the first survey point: the course from a
// tie-on above it, and a depth offset (which moves every point alike), are not included.
//
// Two builders fill a budget:
// * processing/RunUncertainty (oneAxisBudget) for a processed run, from its stations' states and
//   its spans' integrals: each of the tool model's errors one source common to the run, each
//   station's own azimuth and drift, the gyro's random walk along each span, each bridged stretch,
//   the cable depth's scale factor — see RunUncertainty.h;
// * oneAxisBudgetFromSurvey here, for a survey as a file has it (trajectory.csv's σ columns,
// without
//   the states): the tool parts of the points' σ as one source common to the run, the rest
//   independent per station, a continuous span with its bounding stations one common azimuth
//   error and its continuous points one common inclination error, and the depth scale factor as a
//   source of its own.
// OneAxisSettings{false, false} makes every point independent with its whole σ (the comparison the
// tests make: it underestimates the plan error).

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
    /// The run's shared sources kept as such (the tool's errors common to the run, the stations'
    /// errors reaching their spans). False in either: every point independent with its whole σ
    /// (oneAxisBudget drops every shared source into the points' own errors).
    bool sharedScaleFactor = true;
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
