#pragma once
// The σ a station will have before it is surveyed: its programme (positions, dwell) at a planned
// attitude (inclination, azimuth), a latitude and a tool model. The station's position means are
// synthesised as the processing will see them — the Earth rate and gravity at each frame position,
// noise-free, over the part of each dwell the segmenter keeps (raw-log.md: the settling cut at the
// start of a position, the departure guard at the end of the last) — with the variances the tool's
// data sheet implies (the gyro's angle random walk over the dwell, the accelerometers' noise per
// sample over the samples), and solved by the same station solver with the same budget as a
// processed log (core::solveStation, ErrorBudget::fromToolModel). So the predicted σ is the σ the
// processing will state for that station, save for the scatter of the noise the data will show.

#include <optional>
#include <vector>

#include "core/base/Result.h"
#include "core/processing/PointSurvey.h"
#include "core/sensor/ToolModel.h"
#include "core/station/PositionMean.h"
#include "core/station/StationSolver.h"
#include "core/trajectory/SurveyStation.h"

namespace apsida::core {

/// What the crew does at one station.
struct StationProgramme {
    /// Frame positions K ≥ 4: K − 1 angles spread evenly over the circle, then back at the first
    /// (raw-log.md: a station ends when the frame has been back at its first angle). The paper's
    /// five are four 90° apart and the return.
    int positions = 5;
    double dwell = 40.0;  ///< per position, after the settle [s]
    /// The frame's turn from one position to the next: 360° / (K − 1) [rad].
    [[nodiscard]] double positionStep() const;
};

/// The most positions a station can have whose turns stay at least the segmenter's separation
/// plus its return tolerance apart (raw-log.md: 30° and 5°, so 11 positions 36° apart): a frame
/// that misses its angle still keeps the separation.
int maximumPositions(const SegmentationSettings& segmentation);

/// The time one station takes at the rig [s]: K (settle + dwell) + (K − 1) turns.
double stationRigTime(const StationProgramme& programme, const OperationalLimits& limits);

struct StationPrediction {
    SurveyStation at;  ///< the planned MD and attitude
    StationProgramme programme;
    std::vector<PositionMean> positions;  ///< the synthesised means and their variances
    StationResult result;                 ///< solved as the processing will solve it
    double startTime = 0.0, endTime = 0.0;
    /// How many σ the sign of cos A stands from zero (quadrantSignificance); below 3 the station is
    /// quadrant-weak.
    double quadrantSigmas = 0.0;
    bool quadrantWeak = false;
    double housingToolface = 0.0;  ///< the one solved at [rad]
    /// With the housing's toolface unknown: the root mean square of σ_A over the 8 toolfaces, and
    /// the largest [rad] (σ_A of `result` otherwise).
    double sigmaAzimuthRms = 0.0, sigmaAzimuthMax = 0.0;
};

struct PredictionSettings {
    StationSettings station;  ///< estimator, formula policy; its budget is the tool model's
    SegmentationSettings segmentation;
    /// Frame angle of the first position, as from the housing [rad] (the σ of the azimuth hardly
    /// depends on it).
    double firstFrameAngle = 0.0;
    /// The housing's toolface at the station [rad]. None (a plan does not know where the housing
    /// will face): the station is solved at 8 toolfaces 45° apart — its σ_A depends on where the
    /// frame's positions fall — and the solution whose σ_A is nearest the root mean square of the
    /// eight is the prediction (its toolface in StationPrediction::housingToolface).
    std::optional<double> housingToolface;
};

/// Predicts one station. `startTime` places it in the run's clock (the drift's trend and the
/// budget's times are relative to it). Errors: K < 4, K beyond maximumPositions, a dwell the
/// segmenter would reject.
Result<StationPrediction> predictStation(const SurveyStation& at, const StationProgramme& programme,
                                         double latitude, const ToolModel& tool,
                                         const PredictionSettings& settings = {},
                                         double startTime = 0.0);

}  // namespace apsida::core
