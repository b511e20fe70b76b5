#pragma once
// The continuous survey of conventions §6: the azimuth integrated along a span in motion with the
// frame holding the gyro axis near the apsidal plane (ψ ≈ 90°), from the initial station's azimuth
// and gyro drift; with a closing station (beyond the paper) the initial azimuth and the drift are
// re-estimated from the misfit and the span corrected forward and backward.

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/base/EarthModel.h"
#include "core/base/RawLog.h"
#include "core/base/Result.h"
#include "core/base/Units.h"
#include "core/segmentation/Segmentation.h"
#include "core/sensor/ToolModel.h"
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
    /// Across a bridged stretch the azimuth is carried, not integrated, while the well may turn:
    /// 1σ of its turn rate there [rad/m] (0.05°/m: a well rarely turns 1°/10 m, taken as 2σ).
    double bridgedTurnRateSigma = 0.05 * units::kDegree;
    /// The gyro's data sheet (conventions §8; the tool model's, processLog sets it): the run's
    /// own sensitivity to the tool's errors is integrated along the span (ContinuousPoint::
    /// toolSensitivity) and its σ weighs the closure. Zero σ: not integrated.
    GyroDataSheet gyroErrors = zeroGyroErrors();
    double latitudeSigma = 0.0;  ///< [rad]
    /// A long span's per-sample stages (θ, ψ, the rate, the smoothings) on a second thread while
    /// this one integrates; the results are the same either way, bit for bit.
    bool secondThread = true;

    static GyroDataSheet zeroGyroErrors();
};

/// The tool errors a continuous span is sensitive to of its own (beside its stations'): the
/// gyro's scale factor k, the latitude φ, the input axis misalignment m_y and m_z, the residual
/// g-sensitivity δK_x, δK_y, δK_z and the bias temperature coefficient k_T (conventions §8), in
/// that order. The stations' drift estimates absorb what each is at the station (m_z ω_z, δK_z n_z,
/// k_T (T − T0) are constants there); the span sees the rest.
enum ContinuousToolTerm : int {
    kTermScale = 0,
    kTermLatitude,
    kTermMisalignmentY,
    kTermMisalignmentZ,
    kTermGSensitivityX,
    kTermGSensitivityY,
    kTermGSensitivityZ,
    kTermTemperature,
    kContinuousToolTerms
};

/// The 1σ of each ContinuousToolTerm in a data sheet (k [1], φ [rad], m [rad], δK [rad/s per
/// g0], k_T [rad/s per °C]).
std::array<double, kContinuousToolTerms> continuousToolSigmas(const GyroDataSheet& gyro,
                                                              double latitudeSigma);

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
    double inclination = 0.0;  ///< θ at the station [rad]
    double temperature = 0.0;  ///< the probe's mean temperature there [°C] (0 without TEMP)
    bool hasTemperature = false;
};

struct ContinuousPoint {
    double time = 0.0;           ///< [s]
    double measuredDepth = 0.0;  ///< [m]
    double inclination = 0.0;    ///< θ from the smoothed accelerometers [rad]
    double azimuth = 0.0;        ///< after the closure, if any [rad, 0…2π)
    double azimuthOpen = 0.0;    ///< integrated forward only [rad, 0…2π)
    double azimuthSigma = 0.0;   ///< predicted 1σ of `azimuth` [rad]
    double frameToolface = 0.0;  ///< ψ from the accelerometers, smoothed [rad]
    /// Inside or after a singular stretch that was held, not integrated: flagged until the
    /// closing station (the next fix).
    bool bridged = false;
    /// The open-loop azimuth's sensitivities (the solver's Integrals): to an error of the initial
    /// azimuth (the transition Φ(t, t0)), to a drift error at the start and at the end [rad per
    /// rad/s], the random walk's variance per unit noise density² [s], and to each tool term per
    /// unit of it (ContinuousToolTerm).
    double h0 = 1.0, w0 = 0.0, w1 = 0.0, v = 0.0;
    std::array<double, kContinuousToolTerms> toolSensitivity{};
};

/// A stretch held instead of integrated (a bridge): while held the carried azimuth misses the
/// well's turn, by up to bridgedTurnRateSigma per metre.
struct BridgedStretch {
    double fromDepth = 0.0, toDepth = 0.0;  ///< [m]
    double fromTime = 0.0, toTime = 0.0;    ///< [s]
    double h0AtEnd = 1.0;                   ///< Φ(t_end, t0): to carry its error on
};

struct ContinuousClosure {
    bool closed = false;
    /// The estimator's gain: x̂ = gain · misfit, x = (initial azimuth error, drift error at the
    /// start, at the end). A point's corrected azimuth responds to the misfit by (h0, w0, w1)·gain.
    Eigen::Vector3d gain = Eigen::Vector3d::Zero();
    double h0 = 1.0, w0 = 0.0, w1 = 0.0, v = 0.0;  ///< the sensitivities at the closing station
    std::array<double, kContinuousToolTerms> toolSensitivity{};  ///< … likewise
    /// The priors the closure took: the start station's azimuth and drift σ, the end's drift σ
    /// [rad, rad/s], and the end station's azimuth σ [rad].
    double startAzimuthSigma = 0.0, startDriftSigma = 0.0, endDriftSigma = 0.0;
    double endAzimuthSigma = 0.0;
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
    double singularSeconds = 0.0;  ///< time held instead of integrated
    std::vector<BridgedStretch> bridges;
    double bridgedTurnRateSigma = 0.0;  ///< the settings' [rad/m], for the bridges' budget
    double noiseDensity2 = 0.0;         ///< the gyro's white noise density² it used [rad²/s]
    std::size_t filledSamples = 0;      ///< NULL samples interpolated
    Messages flags;                     ///< SpanSingular, SpanSingularToEnd, ClosureMisfit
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
