#pragma once
// The probe simulator (the paper's "imitation modelling"): a well profile and a programme of
// stations, travels and continuous spans become a raw log (RawLog, as io reads it from LAS) and
// the truth it was made from.
//
// Kinematics (conventions §1, §6): the attitude is C(t) = bodyToEnu(A(md(t)), θ(md(t)), ψ(t)),
// ψ = ψ_h + F (housing toolface plus frame angle). The body rate is the analytic vee(Cᵀ Ċ) of that
// rotation sequence, x component θ̇ cos ψ − Ȧ sin θ sin ψ with θ̇ = θ'·ṁd, Ȧ = A'·ṁd (exactly 0
// when the probe stands still), plus Cᵀ Ω_enu. The specific force is Cᵀ (a_enu + g U)/g0 with g
// the WGS84 normal gravity at the wellhead and a_enu = t'(md)·ṁd² + t(md)·m̈d the path acceleration.
//
// Motions:
// * frame turns follow s(τ) = Δ (τ − sin 2πτ / 2π), τ = t/T (zero rate and acceleration at both
//   ends), T = turn time per 90° × |Δ|/90°; an optional settle wiggle a·e^(−t/τw)·sin(2πt/Tw) is
//   added at the start of each dwell that follows a turn;
// * depth moves accelerate and brake along half-cosine speed ramps, cruising in between;
// * the housing twists with the cable: ψ_h grows by a rate per metre travelled plus a random walk
//   in travelled distance (knots every 10 m, linear between); it is constant while the probe
//   stands still. A travel may instead bring the housing to a given toolface (a crew turning it);
// * during a continuous span the motor holds ψ = ψ_hold + e(t), e(t) two slow sinusoids of random
//   phase (a coarse stabilisation error of a few degrees); F = ψ − ψ_h follows the twist. Before
//   the span the frame turns (probe still) to the held angle; after it the frame stays locked.
//
// Sensors (SensorModel.h): the gyro sees the frame's whole rate through its (possibly misaligned)
// input axis, with the bias instability, the temperature's, the residual g-sensitivity; a
// station's frame positions carry indexing errors; the cable depth has a scale factor and an
// offset (the truth is given at the logged depth, conventions §8).
//
// Not modelled: Earth's transport rate and Coriolis (the wellhead ENU frame turns with the Earth),
// the lever arm of the sensors, gravity's change with depth, cable stretch and stick-slip,
// temperature effects on the accelerometers, gyro saturation.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <variant>
#include <vector>

#include "core/base/RawLog.h"
#include "core/base/Result.h"
#include "core/base/Units.h"
#include "core/simulation/SensorModel.h"
#include "core/simulation/WellProfile.h"

namespace apsida::core {

/// A multi-position station: the probe stands at md, the frame dwells at `positions` angles
/// `positionStep` apart (5 × 90° by default: back to the first angle).
struct PointStation {
    double measuredDepth = 0.0;  ///< [m]; the probe must already be there
    int positions = 5;
    double positionStep = units::kPi / 2.0;  ///< [rad], signed
    /// Frame angle F of the first position [rad]; none = where the frame already is.
    std::optional<double> startFrameAngle;
    double dwell = 50.0;           ///< per position [s]
    double turnTimePer90 = 5.0;    ///< [s]
    double wiggleAmplitude = 0.0;  ///< settle wiggle after each turn [rad]
    double wiggleDecay = 0.3;      ///< its time constant τw [s]
    double wigglePeriod = 0.5;     ///< its period Tw [s]
};

/// A move in depth with the frame locked to the housing.
struct Travel {
    double toDepth = 0.0;   ///< [m]
    double speed = 1.0;     ///< cruise speed [m/s] > 0
    double rampTime = 5.0;  ///< time of each speed ramp [s]
    /// Housing toolface ψ_h to arrive with [rad] (turned smoothly along the move, in place of the
    /// twist model); none = the twist model.
    std::optional<double> arriveHousingToolface;
};

/// A continuous run from the current depth to `toDepth` with the frame motor holding ψ.
struct ContinuousSpan {
    double toDepth = 0.0;                      ///< [m]
    double speed = 1.0;                        ///< [m/s] > 0
    double rampTime = 5.0;                     ///< [s]
    double holdToolface = units::kPi / 2;      ///< ψ_hold [rad]: gyro axis on the high side
    double holdError1 = 2.0 * units::kDegree;  ///< amplitude of the first error sinusoid [rad]
    double holdPeriod1 = 37.0;                 ///< [s]
    double holdError2 = 1.0 * units::kDegree;  ///< second sinusoid [rad]
    double holdPeriod2 = 9.0;                  ///< [s]
    double turnTimePer90 = 5.0;                ///< the turn to the held angle before the span [s]
};

using ProgrammeItem = std::variant<PointStation, Travel, ContinuousSpan>;

/// How the housing twists with the cable.
struct HousingTwist {
    double initial = 0.0;                             ///< ψ_h at the start [rad]
    double perMetre = 15.0 * units::kDegree / 100.0;  ///< [rad/m] travelled
    double randomWalk = 5.0 * units::kDegree / 10.0;  ///< [rad/√m] (5° per √100 m)
};

struct SimulationSetup {
    WellSite site;  ///< latitude for the Earth rate; ground elevation for gravity (default 0)
    double sampleRate = 50.0;              ///< [Hz]
    double startDepth = 0.0;               ///< [m]
    double startFrameAngle = 0.0;          ///< F at the start [rad]
    std::vector<ProgrammeItem> programme;  ///< in time order
    HousingTwist twist;
    SensorErrors errors;               ///< the realisation applied; SensorErrors::none() = perfect
    double depthNoise = 0.0;           ///< white cable-depth noise per sample [m]
    double surfaceTemperature = 25.0;  ///< [°C]
    double temperatureGradient = 0.015;  ///< [°C/m] of MD
    std::uint64_t seed = 1;              ///< white noise, housing random walk, hold-error phases
    bool recordTrace = false;  ///< keep the true motion per sample (SimulationTruth::trace)
};

/// Truth of one point station.
struct StationTruthRow {
    double measuredDepth = 0.0;      ///< as the log reads it [m] (with the cable's depth error)
    double trueMeasuredDepth = 0.0;  ///< where the probe truly stood [m]
    double inclination = 0.0;        ///< [rad]
    double azimuth = 0.0;            ///< true [rad], [0, 2π)
    double housingToolface = 0.0;    ///< gravity toolface of the housing mark, trade's sense [rad]
    double housingHeading = 0.0;     ///< A + TF [rad], [0, 2π)
    double startTime = 0.0;          ///< start of the first dwell [s]
    double endTime = 0.0;            ///< end of the last dwell [s]
    double frameToolface = 0.0;      ///< ψ1, the true frame toolface at the first position [rad]
    double frameAngle = 0.0;         ///< F1, the true (unquantised) frame angle there [rad]

    /// Column names and the values in their units, exactly the sample-logs README's columns.
    static constexpr std::array<std::string_view, 7> kColumns = {"md_m",
                                                                 "inclination_deg",
                                                                 "azimuth_deg",
                                                                 "housing_toolface_deg",
                                                                 "housing_heading_deg",
                                                                 "t_start_s",
                                                                 "t_end_s"};
    [[nodiscard]] std::array<double, 7> values() const;
};

/// Truth along a continuous run, every 10 m.
struct PathTruthRow {
    double measuredDepth = 0.0;  ///< as the log reads it [m]; the rest where the probe truly was
    double inclination = 0.0;    ///< [rad]
    double azimuth = 0.0;        ///< [rad]
    double verticalDepth = 0.0;  ///< TVD from MD 0 of the profile [m]
    double north = 0.0;          ///< [m]
    double east = 0.0;           ///< [m]

    static constexpr std::array<std::string_view, 6> kColumns = {
        "md_m", "inclination_deg", "azimuth_deg", "tvd_m", "north_m", "east_m"};
    [[nodiscard]] std::array<double, 6> values() const;
};

/// The true motion per sample (only with SimulationSetup::recordTrace): what a test needs to
/// rebuild C(t) independently.
struct SimulationTrace {
    std::vector<double> measuredDepth;    ///< md [m]
    std::vector<double> depthRate;        ///< dmd/dt [m/s]
    std::vector<double> frameToolface;    ///< ψ [rad], not wrapped
    std::vector<double> housingToolface;  ///< ψ_h [rad], not wrapped
    std::vector<double> frameAngle;       ///< F [rad], not wrapped nor quantised
};

struct SimulationTruth {
    std::vector<StationTruthRow> stations;
    std::vector<PathTruthRow> path;  ///< empty without a continuous span
    SensorErrors errors;             ///< the realisation that was applied
    SimulationTrace trace;           ///< empty unless recordTrace
};

struct Simulation {
    RawLog log;
    SimulationTruth truth;
};

class ProbeSimulator {
  public:
    ProbeSimulator(WellProfile profile, SimulationSetup setup);

    /// Runs the programme. Errors: an empty programme, a station away from the probe's depth, a
    /// depth outside the profile, a rate or speed ≤ 0.
    [[nodiscard]] Result<Simulation> run() const;

    [[nodiscard]] const WellProfile& profile() const { return profile_; }
    [[nodiscard]] const SimulationSetup& setup() const { return setup_; }

  private:
    WellProfile profile_;
    SimulationSetup setup_;
};

}  // namespace apsida::core
