#pragma once
// Simulated logs with continuous spans for the benchmarks and the RSS probe, on the paper's well
// (`bystrinskoye`, 61.1° N, the paper's sensor errors, 100 Hz):
//
// * longContinuousRun(speed): the scenario as it is (initial station at 10 m, continuous run to
//   the closing station at 680 m), the run at `speed` (0.1 m/s: 6700 s, 0.67 M samples in the
//   held span);
// * continuousRoundTrips(hours): in-runs and out-runs 10 ↔ 680 m at 0.5 m/s with a five-position
//   station every 134 m (six per pass), as many passes as make at least `hours` of log.

#include <cmath>
#include <cstdint>
#include <variant>
#include <vector>

#include "core/simulation/ProbeSimulator.h"
#include "core/simulation/SimulationScenarios.h"

namespace apsida::bench {

inline core::Simulation longContinuousRun(double speed = 0.1, double rate = 100.0) {
    core::ScenarioSettings s = core::scenarioSettings("bystrinskoye").value();
    s.sampleRate = rate;
    s.runSpeed = speed;
    return core::makeScenario("bystrinskoye", s).value().simulate().value();
}

inline core::Simulation continuousRoundTrips(double hours, double rate = 100.0) {
    core::ScenarioSettings s = core::scenarioSettings("bystrinskoye").value();
    s.sampleRate = rate;
    s.seed = 3;
    s.runSpeed = 0.5;
    const std::vector<double> depths = {10, 144, 278, 412, 546, 680};
    s.stationDepths = depths;
    core::Scenario sc = core::makeScenario("bystrinskoye", s).value();
    // The scenario's programme is the first in-run: station, span, station, … (its first item
    // the station at 10 m). A pass (five spans and the stations after them) takes about 2750 s:
    // 5 × 50 s and the turns per station, 134 m at 0.5 m/s with its ramps per span.
    const double passSeconds = 2750.0;
    const auto passes = static_cast<int>(std::ceil(hours * 3600.0 / passSeconds));
    const std::vector<core::ProgrammeItem> down = sc.setup.programme;
    std::vector<core::ProgrammeItem> up;  // from 680 m back to 10 m
    for (std::size_t i = depths.size() - 1; i-- > 0;) {
        core::ContinuousSpan span = std::get<core::ContinuousSpan>(down[2 * i + 1]);
        span.toDepth = depths[i];
        up.emplace_back(span);
        core::PointStation st = std::get<core::PointStation>(down[2 * i]);
        up.emplace_back(st);
    }
    for (int p = 1; p < passes; ++p) {
        const std::vector<core::ProgrammeItem>& leg = p % 2 ? up : down;
        // Each leg starts at the station the previous one ended on: drop its first station.
        const std::size_t from = p % 2 ? 0 : 1;
        sc.setup.programme.insert(sc.setup.programme.end(),
                                  leg.begin() + static_cast<std::ptrdiff_t>(from), leg.end());
    }
    return sc.simulate().value();
}

}  // namespace apsida::bench
