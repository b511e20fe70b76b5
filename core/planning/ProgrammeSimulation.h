#pragma once
// A planned point-survey programme as the simulator runs it (core/simulation): the planned path as
// the true well, the probe standing at each planned depth for each position's settle and dwell, a
// tool drawn from the tool model. For the planner's evidence: simulate the programme, process the
// log as a user would, score against the truth.

#include <cstdint>
#include <vector>

#include "core/base/Result.h"
#include "core/planning/StationPrediction.h"
#include "core/simulation/SimulationScenarios.h"
#include "core/trajectory/SurveyStation.h"

namespace apsida::core {

/// The planned path as the true well, as the planner and its simulated runs take it: a
/// shape-preserving interpolation through the plan's rows (monotone cubic Hermite, Fritsch–Carlson:
/// between two rows the inclination and the azimuth stay within those rows' values; a natural
/// spline would dip below a slowly building top, e.g. to 0.25° between 0.8° and 1.5°). Errors:
/// those of WellProfile::fromPoints.
Result<WellProfile> planWellProfile(const std::vector<SurveyStation>& plan);

/// The scenario of a point-survey programme on a planned path (planWellProfile). `seed` draws the
/// tool (SensorErrors::draw of the tool model's magnitudes), the frame's first angles, the housing
/// and the noise.
Result<Scenario> pointProgrammeScenario(const std::vector<SurveyStation>& plan,
                                        const std::vector<double>& depths,
                                        const StationProgramme& programme, const ToolModel& tool,
                                        double latitude, std::uint64_t seed);

/// A continuous programme: stations at `depths` (the first the initial, the last the closing), the
/// probe running continuously from each to the next at `speed` with the frame held near the
/// apsidal plane.
Result<Scenario> continuousProgrammeScenario(const std::vector<SurveyStation>& plan,
                                             const std::vector<double>& depths,
                                             const StationProgramme& programme, double speed,
                                             const ToolModel& tool, double latitude,
                                             std::uint64_t seed);

}  // namespace apsida::core
