#pragma once
// Point survey of a raw log: every station the segmenter found, solved from its position means,
// with its QC flags; rejected stations carry their reason (shared/spec/raw-log.md, cli.md). A run
// is segmented and its stations solved by processRun (RunSurvey.h), whose `point` this is.

#include <limits>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/base/EarthModel.h"
#include "core/base/RawLog.h"
#include "core/base/Units.h"
#include "core/segmentation/Segmentation.h"
#include "core/station/PositionMean.h"
#include "core/station/StationSolver.h"

namespace apsida::core {

/// The quadrant branch a user sets at a station (near horizontal a transverse gyro cannot tell A
/// from 180° − A): the formulas' own, or its mirror.
enum class QuadrantChoice { Formula, Mirror };

std::string_view toString(QuadrantChoice choice);
Result<QuadrantChoice> quadrantChoiceFromString(std::string_view name);

/// What the user changed at one station (the desktop app's review; a project file keeps it).
struct StationOverride {
    bool excluded = false;                       ///< leave the station out (reported as rejected)
    std::optional<FormulaPolicy> formula;        ///< the formula policy for this station only
    std::vector<std::size_t> excludedPositions;  ///< 0-based positions left out of the solution
    /// The quadrant branch; none: the run's rule (quadrantFromNeighbours). A station set so is
    /// firm for its neighbours' rule.
    std::optional<QuadrantChoice> quadrant;

    [[nodiscard]] bool empty() const {
        return !excluded && !formula && excludedPositions.empty() && !quadrant;
    }
};

struct PointSurveySettings {
    SegmentationSettings segmentation;
    StationSettings station;  ///< its gyro calibration is replaced by the log's
    /// A QC flag is raised when |measured − expected horizontal Earth rate| exceeds this many σ.
    double earthRateCheckSigmas = 3.0;
    /// ... or when a least-squares residual exceeds this many σ of its position mean.
    double residualSigmas = 4.0;
    /// ... or when the measured gravity differs from the normal gravity by more than this [g0].
    double gravityTolerance = 2e-3;
    /// ... or when a closed form (paper, corrected) takes positions whose measured angles are
    /// more than this far from its nominal 90° steps [rad]; the error that costs is in the σ.
    double angleOffNominalLimit = 0.5 * units::kDegree;
    /// Near horizontal a transverse gyro cannot tell A from 180° − A (the `quadrant` flag): such a
    /// station takes the mirror when its neighbouring stations with a firm quadrant clearly say so
    /// (resolveQuadrants). False: the formula's own quadrant stays, flagged.
    bool quadrantFromNeighbours = true;
    /// Per station, by its 0-based index in the segmentation (stable for a log and settings).
    std::map<std::size_t, StationOverride> overrides;
};

struct StationReport {
    StationSegment segment;
    bool ok = false;  ///< solved; false: rejected (segment.reason or the solver's message)
    /// Why rejected, or why the formula was chosen: what the user changed at the station first
    /// (PositionsExcludedByUser, FormulaSetByUser, QuadrantSetByUser), then the rejection (the
    /// segmenter's, ExcludedByUser, a solver's error) or the formula's reason.
    Messages reason;
    std::optional<StationResult> result;
    std::vector<PositionMean> positions;
    Messages flags;  ///< QC flags: EarthRateCheck, RateResidual, GravityCheck, Quadrant…
    /// The sign of cos A was within 3σ of zero (the `quadrant` flag); what the neighbouring
    /// stations made of it (quadrantFromNeighbours: kept, or taken as 180° − A — then
    /// result->quadrantMirrored), empty without a firm neighbour.
    bool quadrantWeak = false;
    Message quadrantNote;
    bool quadrantByUser = false;  ///< the branch was set by the user (StationOverride::quadrant)
    /// |specific force| averaged over the positions minus the normal gravity [g0] (NaN: rejected).
    double gravityError = std::numeric_limits<double>::quiet_NaN();
};

struct PointSurvey {
    Segmentation segmentation;
    std::vector<StationReport> stations;
};

/// How many σ the sign of cos A stands from zero: near horizontal it rests on C / cos θ = R cos A
/// alone, and below 3σ A and 180° − A are both possible (a transverse gyro cannot tell them
/// apart; the station is then quadrant-weak, below 3). The same for either branch (|cos A| is).
double quadrantSignificance(const StationResult& r, const EarthModel& earth);

/// The means and variances of one position's usable samples (NULLs skipped per curve).
PositionMean positionMean(const RawSamples& samples, const PositionSegment& position);

/// The quadrantFromNeighbours rule over solved stations (solveStations applies it before the QC
/// flags): a station with quadrantWeak takes 180° − A (mirrorQuadrant) when that lies nearer its
/// firm neighbours' azimuth at its MD than A does by more than 3σ of both (the station's σ_A, the
/// neighbours') plus a bound on the well's turn: the turn between the neighbours, 1°/10 m of MD to
/// the farther one, at least 10° (15° beside one neighbour only). quadrantNote says what was kept
/// or taken. Stations without a firm neighbour are left as they are.
void resolveQuadrants(std::vector<StationReport>& stations);

/// Solves the stations of an existing segmentation on the Earth at the wellhead.
std::vector<StationReport> solveStations(const RawLog& log, const Segmentation& segmentation,
                                         const PointSurveySettings& settings,
                                         const EarthModel& earth);

}  // namespace apsida::core
