#pragma once
// The one-axis tool's own model (`apsida-1ax`, uncertainty/OneAxisUncertainty.h) for a processed
// run: every error source of the tool model (conventions §8) followed through the run's own
// processing to each survey point's azimuth and inclination, and through the minimum-curvature
// courses to the NEV covariance per point.
//
// The sources and how each reaches the survey (all linear, 1σ):
// * the tool's errors, one value per run and so shared by every point: the gyro scale factor,
//   the latitude, the input-axis misalignment (m_y, m_z), the residual g-sensitivity (δK_x, δK_y,
//   δK_z), the bias's temperature coefficient, the z accelerometer's bias and the accelerometers'
//   scale factors. A station responds through the slope of its reported formula (sin, tg or ML,
//   at the state its σ is linearised at; the mirror's sign where the quadrant was mirrored); a
//   continuous point through its span's stations and its own integrated sensitivity
//   (ContinuousPoint::toolSensitivity), as the closure left them: δA(t) = c_s(t) δA_start +
//   g(t) δA_end + s(t) − g(t) s(T), g(t) = (h0, w0, w1)(t)·gain, c_s(t) = h0(t) − g(t) h0(T);
// * each station's own error (the noise of its position means, the accelerometers' fit, its
//   frame-angle reading): its azimuth error is a source of its own, which reaches the spans it
//   bounds with the weights above; its inclination error is independent;
// * each station's drift estimate's error, through the spans it starts (w0) or closes (w1);
// * the gyro's random walk along each span, one source per output interval (its increment
//   carried on by the transition and taken back by the closure);
// * each bridged stretch of a span (the well's turn while the azimuth was held);
// * the cable depth's scale factor (OneAxisErrorSource::depthScale).
//
// The covariance is relative to the first survey point (the trajectory tied there): the course
// from a tie-on above the first station, and the depth offset, which moves every point alike, are
// not included.

#include "core/base/Result.h"
#include "core/processing/Processing.h"
#include "core/sensor/ToolModel.h"
#include "core/uncertainty/OneAxisUncertainty.h"

namespace apsida::core {

/// The angle budget of a processed run under a tool model. Errors: an empty survey, a station of
/// the survey not found among the solved stations.
Result<OneAxisBudget> oneAxisBudget(const ProcessedRun& run, const ToolModel& tool,
                                    const OneAxisSettings& settings = {});

/// The same sources at chosen points of the run instead of its survey (the in-run / out-run
/// comparison's, RunComparison.h): each point a solved station (by its depth and middle time; its
/// own azimuth, not the one fused with a span) or a continuous point of either pass (by time).
/// The budget's survey is the points in the order given (not for propagateOneAxis: MD need not
/// increase). Errors: no points, a point found neither among the stations nor the spans.
Result<OneAxisBudget> oneAxisBudgetAtPoints(const RunSurvey& run, const ToolModel& tool,
                                            const std::vector<SurveyPoint>& points);

/// oneAxisBudget, then propagateOneAxis.
Result<OneAxisUncertainty> oneAxisUncertainty(const ProcessedRun& run, const ToolModel& tool,
                                              const OneAxisSettings& settings = {});

/// The run's covariance split into two independent parts that sum to it (relative to the first
/// point, per survey point): the stations' own azimuth errors — the alignment: each station's
/// noise of its position means, accelerometers' fit and frame reading, carried along the spans it
/// bounds as the closure weights it — and every other source (the tool's shared errors, which move
/// the stations' azimuths and the integration alike, the drift estimates, the random walk, the
/// bridges, the inclinations, the depth). Errors: those of oneAxisBudget.
struct OneAxisAlignmentSplit {
    std::vector<Eigen::Matrix3d> alignment, rest;
};
Result<OneAxisAlignmentSplit> oneAxisAlignmentSplit(const ProcessedRun& run, const ToolModel& tool);

/// A survey point's 1σ under the budget [rad] (the root sum of squares of its independent and
/// shared parts): what a run states per point; and the parts of it that are the tool's errors.
struct PointSigma {
    double azimuth = 0.0, inclination = 0.0;
    double azimuthTool = 0.0, inclinationTool = 0.0;
};

std::vector<PointSigma> pointSigmas(const OneAxisBudget& budget);

}  // namespace apsida::core
