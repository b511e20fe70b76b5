#pragma once
// What the segmenter finds in a raw log: stations with their frame positions, stops without frame
// turns, and the spans where the probe moves (shared/spec/raw-log.md "What counts as a station").

#include <cstddef>
#include <vector>

#include "core/base/Message.h"
#include "core/base/Units.h"

namespace apsida::core {

/// The rules of raw-log.md, every one a setting; the defaults are the spec's.
struct SegmentationSettings {
    double depthTolerance = 0.05;                      ///< still: depth within ± this [m]
    double frameRateTolerance = 0.2 * units::kDegree;  ///< a position: |dF/dt| below [rad/s]
    double frameRateWindow = 1.0;                      ///< dF/dt taken over this window [s]
    double minimumPositionDuration = 10.0;             ///< a position lasts at least [s]
    double settlingTime = 2.0;                         ///< cut at the start of a position [s]
    /// Cut at the end of a position that the probe leaves by moving [s]: within ±depthTolerance
    /// the cable already accelerates, and a second of motion spoils the position's mean.
    double departureGuard = 2.0;
    int minimumPositions = 4;                          ///< per station, the return included
    double minimumSeparation = 30.0 * units::kDegree;  ///< between consecutive positions [rad]
    double returnTolerance = 5.0 * units::kDegree;     ///< "back at the first angle" [rad]
    /// A steady frame shorter than the minimum but longer than this is a position that was too
    /// short (the station is rejected); shorter ones are transients of a turn [s].
    double shortPositionDuration = 3.0;
    /// The housing turned during a station when the transverse gravity in housing axes moves by
    /// more than max(housingTurnForce, housingTurnAngle × its magnitude) between positions.
    double housingTurnForce = 6e-4;                  ///< [g0]
    double housingTurnAngle = 1.0 * units::kDegree;  ///< [rad]
    /// A position needs at least this share of usable (non-NULL) samples after the cut.
    double minimumUsableShare = 0.5;
};

/// One frame position: the samples [begin, end) used for its means (after the settling cut).
struct PositionSegment {
    std::size_t steadyBegin = 0;  ///< where the frame became steady
    std::size_t begin = 0;        ///< first sample used (steadyBegin + settling)
    std::size_t end = 0;          ///< one past the last sample
    double frameAngle = 0.0;      ///< circular mean of F over [begin, end) [rad]
    double duration = 0.0;        ///< steady duration [s]
    std::size_t usableSamples = 0;
};

struct StationSegment {
    std::size_t begin = 0;  ///< first sample of the station (its first position's steady start)
    std::size_t end = 0;    ///< one past its last position's last sample
    double depth = 0.0;     ///< median depth while standing [m]
    double startTime = 0.0, endTime = 0.0;  ///< [s]
    std::vector<PositionSegment> positions;
    bool rejected = false;
    Message reason;  ///< why rejected (its kind and numbers); empty when accepted
};

/// A still period without a frame turn, or a span of motion, as sample ranges [begin, end).
struct SampleSpan {
    std::size_t begin = 0;
    std::size_t end = 0;
    double startDepth = 0.0, endDepth = 0.0;  ///< [m]
    double startTime = 0.0, endTime = 0.0;    ///< [s]
};

struct Segmentation {
    std::vector<StationSegment> stations;  ///< in time order, rejected ones included
    std::vector<SampleSpan> stops;         ///< standing still, frame not turned
    std::vector<SampleSpan> moving;        ///< depth changing: travel or continuous survey
};

}  // namespace apsida::core
