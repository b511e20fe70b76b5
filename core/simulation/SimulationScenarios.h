#pragma once
// Named simulation scenarios: a well profile, a programme and a probe, ready for ProbeSimulator.
// Every scenario is built from a ScenarioSettings that callers may change (sampling rate, seed,
// dwell, station depths, the sensor magnitudes) and is deterministic for its seed.
//
//   stations      a deviated well to 89°: 14 stations 50…2600 m, θ 1° → 89°, latitude 60° N,
//                 the housing twisting between stations (the kind of ref-stations-1)
//   whipstock     near vertical: 4 stations at 300…900 m, θ 1.1…2.3°, the housing turned four
//                 ways about 90° apart (the kind of ref-whipstock-1)
//   bystrinskoye  the paper's 690 m well (shared/reference/bystrinskoye-profile.csv, smoothed over
//                 40 m): initial station at 10 m, continuous run at 1 m/s to 680 m with the frame
//                 held near the apsidal plane, closing station at 680 m; 100 Hz, the paper's
//                 sensor magnitudes (the kind of ref-continuous-1)
//   inout         the same well surveyed in and out at 10 Hz: station at 10 m, continuous down to
//                 680 m, station there, continuous back up to 10 m, station there (the bundled
//                 in-run / out-run sample, resources/samples/sample-inout.las)
//
// randomWell() makes the wells of Monte Carlo tests: random latitude, and per station a random
// azimuth, inclination and housing toolface.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/Result.h"
#include "core/base/Units.h"
#include "core/simulation/ProbeSimulator.h"
#include "core/simulation/SensorModel.h"
#include "core/simulation/WellProfile.h"

namespace apsida::core {

struct ScenarioSettings {
    double sampleRate = 50.0;    ///< [Hz]
    std::uint64_t seed = 1;      ///< sensor errors, frame angles, housing twist, noise
    double dwell = 50.0;         ///< per position [s]
    double turnTimePer90 = 5.0;  ///< [s]
    int positions = 5;           ///< per station (90° apart)
    /// Station depths [m], increasing; within the scenario's profile. In `bystrinskoye` the
    /// probe runs continuously from each station to the next.
    std::vector<double> stationDepths;
    double travelSpeed = 1.5;              ///< between point stations [m/s]
    double runSpeed = 1.0;                 ///< of a continuous span [m/s]
    double wiggle = 0.1 * units::kDegree;  ///< settle wiggle of the frame after a turn [rad]
    bool sensorErrors = true;  ///< false: a perfect probe (no error, no noise, no quantisation)
    SensorErrorMagnitudes magnitudes;
    double latitude = 0.0;  ///< [rad]
    /// Added to every azimuth of the scenario's profile [rad] (the same well turned, for Monte
    /// Carlo runs over directions); 0 = the scenario's own.
    double azimuthOffset = 0.0;
    double longitude = 0.0;         ///< [rad]
    double groundElevation = 45.0;  ///< [m]
};

struct Scenario {
    std::string name;
    std::string description;
    ScenarioSettings settings;
    WellProfile profile;
    SimulationSetup setup;

    [[nodiscard]] Result<Simulation> simulate() const;
};

/// The names scenarioByName() knows, in a stable order.
std::span<const std::string_view> scenarioNames();

/// The default settings of a named scenario.
Result<ScenarioSettings> scenarioSettings(std::string_view name);

/// A named scenario with its default settings.
Result<Scenario> scenarioByName(std::string_view name);

/// A named scenario with the settings given (start from scenarioSettings(name)).
Result<Scenario> makeScenario(std::string_view name, const ScenarioSettings& settings);

struct RandomWellSettings {
    ScenarioSettings base;  ///< rate, dwell, errors, seed; latitude and depths are drawn
    int stations = 6;
    double spacing = 100.0;  ///< MD between stations [m]
    double minInclination = 3.0 * units::kDegree;
    double maxInclination = 70.0 * units::kDegree;
    double minLatitude = 40.0 * units::kDegree;
    double maxLatitude = 70.0 * units::kDegree;
};

/// A random point-survey well (seeded by settings.base.seed): latitude uniform in the range, and
/// per station A uniform in 0…360°, θ uniform in the range, the housing toolface uniform
/// (the crew turns the housing between stations). The profile is monotone cubic through the
/// stations, so a station stands exactly at its drawn attitude.
Result<Scenario> randomWell(const RandomWellSettings& settings);

}  // namespace apsida::core
