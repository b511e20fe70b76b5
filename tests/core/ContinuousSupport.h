#pragma once
// Helpers of the continuous-survey tests: a simulated run, its held span, the truth along it as a
// StationFix, and the plan position of a survey tied to the truth.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "core/base/Units.h"
#include "core/continuous/ContinuousSurvey.h"
#include "core/segmentation/Segmenter.h"
#include "core/simulation/SimulationScenarios.h"
#include "core/trajectory/MinimumCurvature.h"

namespace apsida::test {

inline core::Simulation simulateBystrinskoye(const core::ScenarioSettings& s) {
    auto scenario = core::makeScenario("bystrinskoye", s);
    EXPECT_TRUE(scenario.ok()) << scenario.error();
    auto sim = scenario->simulate();
    EXPECT_TRUE(sim.ok()) << sim.error();
    return std::move(sim).value();
}

/// The first span in motion that holds the frame near the apsidal plane.
inline std::optional<core::SampleSpan> heldSpan(const core::RawSamples& samples,
                                                const core::ContinuousSettings& cfg = {}) {
    auto seg = core::segmentRawLog(samples);
    EXPECT_TRUE(seg.ok()) << seg.error();
    for (const core::SampleSpan& m : seg->moving)
        if (core::isHeldSpan(samples, m, cfg))
            return m;
    return std::nullopt;
}

/// The truth row at md (every 10 m of the run, plus its end).
inline const core::PathTruthRow* truthAt(const core::Simulation& sim, double md) {
    for (const core::PathTruthRow& r : sim.truth.path)
        if (std::abs(r.measuredDepth - md) < 1e-6)
            return &r;
    return nullptr;
}

/// A fix at station i from the truth: its true azimuth, exact (σ 0), the drift given.
inline core::StationFix truthFix(const core::Simulation& sim, std::size_t i, double drift) {
    const core::StationTruthRow& st = sim.truth.stations.at(i);
    core::StationFix fix;
    fix.time = 0.5 * (st.startTime + st.endTime);
    fix.azimuth = st.azimuth;
    fix.drift = drift;
    return fix;
}

/// Signed a − b wrapped to (−180°, 180°] [deg].
inline double diffDeg(double a, double b) {
    return core::units::radToDeg(core::units::wrapPi(a - b));
}

/// Horizontal distance at `md` between the minimum-curvature path of `stations` (tied to the truth
/// at `tieMd`) and the truth [m]; NaN when the survey does not reach md.
inline double planError(const core::Simulation& sim, std::vector<core::SurveyStation> stations,
                        double tieMd, double md) {
    const core::PathTruthRow* tie = truthAt(sim, tieMd);
    const core::PathTruthRow* at = truthAt(sim, md);
    EXPECT_TRUE(tie && at);
    if (!tie || !at)
        return std::nan("");
    std::sort(stations.begin(), stations.end(),
              [](const auto& a, const auto& b) { return a.measuredDepth < b.measuredDepth; });
    core::TieOn t;
    t.measuredDepth = tie->measuredDepth;
    t.verticalDepth = tie->verticalDepth;
    t.north = tie->north;
    t.east = tie->east;
    if (stations.front().measuredDepth > tieMd + 1e-6) {
        t.inclination = tie->inclination;
        t.azimuth = tie->azimuth;
    }
    auto path = core::minimumCurvature(stations, t);
    EXPECT_TRUE(path.ok()) << path.error();
    if (!path)
        return std::nan("");
    for (std::size_t i = 0; i < path->size(); ++i) {
        const core::TrajectoryPoint& p = (*path)[i];
        if (std::abs(p.station.measuredDepth - md) < 1e-6)
            return std::hypot(p.north - at->north, p.east - at->east);
        if (i > 0 && p.station.measuredDepth > md) {
            const core::TrajectoryPoint q = core::interpolateOnArc((*path)[i - 1], p, md);
            return std::hypot(q.north - at->north, q.east - at->east);
        }
    }
    return std::nan("");
}

}  // namespace apsida::test
