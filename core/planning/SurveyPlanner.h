#pragma once
// The survey programme planner (issue 16): before the run, how to survey a planned well with a
// given tool so that it meets a stated accuracy, and whether any programme within the tool's
// limits does.
//
// A programme's predicted accuracy is the run's own: each station is predicted as the processing
// will solve it (StationPrediction.h), the stations make a run as processLog would return it, and
// that run's budget is propagated by the same one-axis model (`apsida-1ax`, oneAxisBudget and
// propagateOneAxis) to the 95 % horizontal ellipse and TVD interval at every station, relative to
// the first. To the instrument's error the planner adds what no instrument states but the truth
// holds: the error of minimum curvature between the stations against the planned path (the plan
// taken as the true well, interpolated shape-preserving as its simulated runs take it:
// planWellProfile), as a bias at TD.
//
// Point survey: stations at the user's spacing, or at the spacing of the cheapest programme that
// meets the tolerance; the dwell per position from the tool's Allan parameters (no longer than
// the dwell at which the gyro's Allan deviation — angle random walk and the Gauss–Markov bias
// instability, conventions §8 — stops falling, within the tool's shortest and longest dwell);
// the number of positions with it (the station programmes, positions × dwell, tried from the
// least rig time a station takes); every station's formula (sin or tg by the predicted σ) and the
// quadrant-weak ones with what to do. The cheapest programme is the one of least rig time.

#include <cstdint>
#include <optional>
#include <vector>

#include "core/base/Result.h"
#include "core/planning/StationPrediction.h"
#include "core/sensor/ToolModel.h"
#include "core/trajectory/SurveyStation.h"
#include "core/uncertainty/ErrorEllipse.h"

namespace apsida::core {

enum class SurveyMode { Point, Continuous };

struct PlanSettings {
    double latitude = 0.0;  ///< [rad]
    SurveyMode mode = SurveyMode::Point;
    /// 95 % horizontal semi-major axis and 95 % TVD half-width at TD [m]; none: not bounded.
    std::optional<double> toleranceHorizontal;
    std::optional<double> toleranceVertical;
    /// The predicted 1σ azimuth of every station that has one (not those solved as vertical)
    /// [rad]; none: not bounded.
    std::optional<double> toleranceAzimuth;
    /// Station spacing along MD [m]; none: the planner's choice (the fewest stations that meet).
    std::optional<double> spacing;
    /// The spacings the planner tries, widest first [m].
    std::vector<double> spacings{500.0, 300.0, 200.0, 150.0, 100.0, 60.0, 30.0};
    /// The dwells it tries [s] (clipped to the tool's limits and the Allan dwell).
    std::vector<double> dwells{20.0, 30.0, 40.0, 60.0, 90.0, 120.0, 180.0, 240.0, 300.0};
    /// The positions per station [K ≥ 4]; none: the planner's choice among `positionsTried`.
    std::optional<int> positions;
    /// The numbers of positions it tries. Each with each dwell tried is a station programme; the
    /// programmes are tried in the order of a station's rig time, so that where a longer dwell no
    /// longer pays (beyond the Allan dwell) more positions are tried instead.
    std::vector<int> positionsTried{5, 6, 7, 8, 9};
    /// Continuous survey: the stations' dwells tried [s], the most intermediate stations tried,
    /// and the seed of the simulated run whose stated accuracy is the prediction.
    std::vector<double> continuousDwells{20.0, 40.0, 90.0, 180.0};
    int maxIntermediate = 6;
    std::uint64_t predictionSeed = 1;
    PredictionSettings prediction;
};

/// What the planner says about a planned stop (codes; the front ends word them).
enum class StopNote {
    None,
    Initial,            ///< the first station (the tie of the run)
    Closing,            ///< the station at TD
    QuadrantExtra,      ///< quadrant-weak: one more position makes the sign of cos A firm
    QuadrantNeighbour,  ///< quadrant-weak even so: a firm neighbour station nearer tells the branch
    Intermediate,       ///< continuous: a station that bounds the drift between the others
    AfterBridge,        ///< continuous: the first station after a near-vertical (bridged) stretch
};

/// A continuous span of the programme.
struct PlannedSpan {
    double fromDepth = 0.0, toDepth = 0.0;  ///< [m]
    double speed = 0.0;                     ///< [m/s]
};

struct PlannedStop {
    double measuredDepth = 0.0;  ///< [m]
    StationProgramme programme;
    AzimuthFormula formula = AzimuthFormula::Vertical;
    double sigmaAzimuth = 0.0;      ///< predicted 1σ [rad]; 0 for a vertical station
    double sigmaInclination = 0.0;  ///< [rad]
    bool quadrantWeak = false;
    double quadrantSigmas = 0.0;
    StopNote note = StopNote::None;
};

/// The predicted accuracy at one station (relative to the first).
struct PredictedPoint {
    double measuredDepth = 0.0;
    PointAccuracy accuracy;
    /// The 1σ covariance of (north, east, vertical down) [m²] it comes from (the views draw it).
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
};

enum class Binding {
    None,        ///< no tolerance given
    Horizontal,  ///< the 95 % horizontal semi-major axis is the nearer to its tolerance
    Vertical,    ///< the 95 % TVD half-width
    Azimuth,     ///< a station's predicted σ azimuth (PlanSettings::toleranceAzimuth)
};

/// Why no programme within the limits meets the tolerance.
enum class Limit {
    None,
    Dwell,    ///< the longest useful dwell (the tool's maxDwell or the Allan dwell) is not enough
              ///< (for the azimuth tolerance: at the worst station)
    Spacing,  ///< the closest spacing tried leaves minimum curvature's error over the tolerance
};

struct ProgrammeEvaluation {
    std::vector<PlannedStop> stops;
    std::vector<PlannedSpan> spans;        ///< continuous survey: between the stops
    std::vector<PredictedPoint> accuracy;  ///< one per stop (continuous: per survey point)
    /// Minimum curvature through the stations against the planned path at TD (N, E, TVD) [m].
    Eigen::Vector3d methodError = Eigen::Vector3d::Zero();
    double horizontal95 = 0.0;  ///< at TD: the ellipse's semi-major axis + |method error in plan|
    double vertical95 = 0.0;    ///< at TD: the TVD half-width + |method error in TVD|
    /// The largest predicted 1σ azimuth of the stations that have one [rad] (0: none has) and the
    /// MD of that station [m].
    double worstSigmaAzimuth = 0.0, worstSigmaAzimuthDepth = 0.0;
    double rigTime = 0.0;  ///< stations and travel [s]
    bool meets = false;
    Binding binding = Binding::None;
    /// max over the tolerances given of predicted / tolerance (≤ 1 meets); 0 without tolerance.
    double ratio = 0.0;
};

struct SurveyPlan {
    SurveyMode mode = SurveyMode::Point;
    ProgrammeEvaluation programme;  ///< the recommended one (the best tried when none meets)
    bool meets = false;
    Limit limit = Limit::None;  ///< when none meets
    double allanDwell = 0.0;    ///< the dwell at which the gyro's Allan deviation is least [s]
    double spacing = 0.0;       ///< of the recommended programme [m]; continuous: 0
    double speed = 0.0;         ///< continuous: the run speed [m/s]
    /// One notch cheaper: the next cheaper station programme (positions × dwell, by a station's
    /// rig time) at the same spacing, and one station fewer (the next wider spacing) at the same
    /// station programme; none where there is no such notch.
    std::optional<ProgrammeEvaluation> cheaperStation, fewerStations;
    StationProgramme cheaperStationProgramme;
    double fewerStationsSpacing = 0.0;
    /// How many programmes the search evaluated (the notch of one station fewer apart).
    std::size_t programmesEvaluated = 0;
};

/// The Allan deviation [rad/s] of the tool's gyro at averaging time τ [s]: angle random walk and
/// the first-order Gauss–Markov bias instability (conventions §8).
double gyroAllanDeviation(const GyroDataSheet& gyro, double tau);
/// The τ within [lo, hi] of least gyroAllanDeviation [s].
double allanDwell(const GyroDataSheet& gyro, double lo, double hi);

/// The station programmes tried, in the order of a station's rig time (stationRigTime; on a tie
/// the fewer positions first): each of `positions` with each of `dwells`.
std::vector<StationProgramme> stationProgrammesTried(const std::vector<int>& positions,
                                                     const std::vector<double>& dwells,
                                                     const OperationalLimits& limits);

/// The stations' MDs of a spacing from the plan's first MD to its last (the last always one).
std::vector<double> stationDepths(double first, double last, double spacing);

/// Evaluates one point-survey programme on a planned path (MD increasing, ≥ 2 rows).
Result<ProgrammeEvaluation> evaluatePointProgramme(const std::vector<SurveyStation>& plan,
                                                   const std::vector<double>& depths,
                                                   const StationProgramme& programme,
                                                   const ToolModel& tool,
                                                   const PlanSettings& settings);

/// The run speed a continuous span may have [m/s]: at most 1 cm of hole per sample (the frame's
/// hold and the angles' filter follow the well's turn sample by sample), within the tool's speeds.
double continuousSpeedLimit(const ToolModel& tool);

/// Where the planned path climbs out of a stretch the continuous integration bridges (below
/// `minimumInclination`): the first MD at 1.5× that inclination after each such stretch [m].
std::vector<double> bridgeEnds(const std::vector<SurveyStation>& plan, double minimumInclination);

/// Evaluates one continuous programme: the run is simulated with a tool of the model (the seed
/// settings.predictionSeed) and processed as processLog processes a log; its stated accuracy
/// (apsida-1ax) is the prediction. `depths` are the stations, the first the initial, the last the
/// closing one.
Result<ProgrammeEvaluation> evaluateContinuousProgramme(const std::vector<SurveyStation>& plan,
                                                        const std::vector<double>& depths,
                                                        const StationProgramme& programme,
                                                        double speed, const ToolModel& tool,
                                                        const PlanSettings& settings);

/// The chance that the true horizontal error at TD (relative to the first station) lies within
/// `tolerance` [m]: P(‖b + e‖ ≤ R) for e normal of the predicted plan covariance at TD (its 95 %
/// ellipse's axes and orientation) and b minimum curvature's error against the plan in its own
/// direction, by quadrature (deterministic). A tolerance on the 95 % semi-major axis is stricter
/// than this chance at 95 %: a circle of that radius holds more than 95 % of a flat ellipse.
double chanceWithinHorizontal(const ProgrammeEvaluation& evaluation, double tolerance);
/// The same for the TVD at TD: P(|b + e| ≤ T), e normal of the predicted 95 % half-width.
double chanceWithinVertical(const ProgrammeEvaluation& evaluation, double tolerance);

/// The programme the planner recommends. Errors: a plan of fewer than 2 rows, MD not increasing.
Result<SurveyPlan> planSurvey(const std::vector<SurveyStation>& plan, const ToolModel& tool,
                              const PlanSettings& settings);

}  // namespace apsida::core
