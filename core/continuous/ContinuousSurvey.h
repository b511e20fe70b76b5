#pragma once
// The continuous survey of conventions §6: the azimuth integrated along a span in motion with the
// frame holding the gyro axis near the apsidal plane (ψ ≈ 90°), from the initial station's azimuth
// and gyro drift; with a closing station (beyond the paper) the initial azimuth and the drift are
// re-estimated from the misfit and the span corrected forward and backward.

#include <optional>
#include <string>
#include <vector>

#include "core/base/EarthModel.h"
#include "core/base/RawLog.h"
#include "core/base/Result.h"
#include "core/base/Units.h"
#include "core/segmentation/Segmentation.h"
#include "core/station/StationSettings.h"

namespace apsida::core {

struct ContinuousSettings {
    double filterWindow = 1.0;  ///< θ, ψ smoothed per sample over this window, twice [s]
    double rateSpan = 2.0;  ///< θ̇ by central difference over this span of the smoothed θ [s]
    /// Singular (not integrated, bridged and flagged) below this inclination [rad] …
    double minimumInclination = 2.0 * units::kDegree;
    double minimumSinToolface = 0.5;  ///< … or below this |sin ψ|
    double outputStep = 10.0;         ///< MD between output points [m]
    /// A span in motion is a continuous survey when this share of its samples has
    /// |sin ψ| ≥ heldSinToolface, ψ stays within heldSpread (5…95 %) and it runs at least
    /// minimumLength of MD.
    /// (Tight enough that a travel between point stations, the frame locked while the housing
    /// twists, is not taken for a survey: the motor's coarse hold is within a few degrees.)
    double heldShare = 0.9;
    double heldSinToolface = 0.9659258262890683;  // cos 15°
    double heldSpread = 20.0 * units::kDegree;
    double minimumLength = 20.0;  ///< [m]
    /// Close each span on the station after it (false: every span open-ended, for comparison).
    bool closeOnStations = true;
    /// … and, where the housing turned by more than this over the span (ψ_h = ψ − F, 5…95 %),
    /// the frame angle F turned at least half as much: the motor parried the housing. A frame
    /// locked to the housing turns with it (a travel between stations: F constant), whatever ψ
    /// it happens to sit at.
    double heldHousingTurn = 10.0 * units::kDegree;
};

/// What a station gives a continuous span at one of its ends.
struct StationFix {
    double time = 0.0;          ///< the station's middle [s]
    double azimuth = 0.0;       ///< [rad]
    double azimuthSigma = 0.0;  ///< [rad]
    double drift = 0.0;         ///< g-independent gyro drift at `time` [rad/s]
    double driftSigma = 0.0;    ///< [rad/s]
    double noiseDensity = 0.0;  ///< gyro white noise, the angle random walk [rad/√s]
    /// The station's fitted transverse accelerometer biases (b_x, b_y) [g0], removed from n_x, n_y
    /// along a span started from it: left in, b_y tilts ψ by b_y / sin θ and θ̇ cos ψ turns that
    /// into b_y (cot θ0 − cot θ1) of azimuth (0.08° per 1.5·10⁻⁴ g on the paper's well).
    double accelBiasX = 0.0, accelBiasY = 0.0;
};

struct ContinuousPoint {
    double time = 0.0;           ///< [s]
    double measuredDepth = 0.0;  ///< [m]
    double inclination = 0.0;    ///< θ from the smoothed accelerometers [rad]
    double azimuth = 0.0;        ///< after the closure, if any [rad, 0…2π)
    double azimuthOpen = 0.0;    ///< integrated forward only [rad, 0…2π)
    double azimuthSigma = 0.0;   ///< predicted 1σ of `azimuth` [rad]
    double frameToolface = 0.0;  ///< ψ from the accelerometers, smoothed [rad]
    bool bridged = false;  ///< inside or after a singular stretch that was held, not integrated
};

struct ContinuousClosure {
    bool closed = false;
    double misfit = 0.0;       ///< forward azimuth at the closing station minus its own [rad]
    double misfitSigma = 0.0;  ///< predicted 1σ of the misfit [rad]
    double initialAzimuthCorrection = 0.0;  ///< subtracted at the start [rad]
    double driftCorrectionStart = 0.0;      ///< [rad/s]
    double driftCorrectionEnd = 0.0;        ///< [rad/s]
};

/// An azimuth with its predicted 1σ [rad].
struct AzimuthEstimate {
    double value = 0.0;
    double sigma = 0.0;
};

struct ContinuousResult {
    SampleSpan span;
    bool downward = true;                 ///< in-run (MD increasing) or out-run
    std::vector<ContinuousPoint> points;  ///< at every multiple of outputStep crossed
    ContinuousClosure closure;
    /// The azimuth at the start and at the end of the span after the closure (the stations' own
    /// values fused with the run; open-ended: the start fix and the forward integration).
    AzimuthEstimate startAzimuth, endAzimuth;
    double singularSeconds = 0.0;   ///< time held instead of integrated
    std::size_t filledSamples = 0;  ///< NULL samples interpolated
    Messages flags;                 ///< SpanSingular, SpanSingularToEnd, ClosureMisfit
};

/// Whether a span in motion holds the frame near the apsidal plane (the settings' criteria).
bool isHeldSpan(const RawSamples& samples, const SampleSpan& span, const ContinuousSettings& cfg);

/// Integrates the span from the start fix; with an end fix, closes on it. Errors: a span too short,
/// no usable gyro or accelerometer samples, settings out of range.
Result<ContinuousResult> solveContinuous(const RawSamples& samples, const SampleSpan& span,
                                         const StationFix& start,
                                         const std::optional<StationFix>& end,
                                         const EarthModel& earth, const GyroCalibration& gyro,
                                         const ContinuousSettings& cfg);

}  // namespace apsida::core
