#include "core/planning/ProgrammeSimulation.h"

#include <random>

#include "core/base/Units.h"
#include "core/simulation/SensorModel.h"

namespace apsida::core {

Result<WellProfile> planWellProfile(const std::vector<SurveyStation>& plan) {
    std::vector<ProfilePoint> points;
    for (const SurveyStation& s : plan)
        points.push_back({s.measuredDepth, s.inclination, s.azimuth});
    ProfileOptions options;
    options.interpolation = ProfileInterpolation::Monotone;
    return WellProfile::fromPoints(points, options);
}

namespace {

Result<Scenario> programmeScenario(const std::vector<SurveyStation>& plan,
                                   const std::vector<double>& depths,
                                   const StationProgramme& programme, double runSpeed,
                                   const ToolModel& tool, double latitude, std::uint64_t seed) {
    const bool continuous = runSpeed > 0.0;
    Result<WellProfile> profile = planWellProfile(plan);
    if (!profile)
        return profile.failure();
    if (depths.empty())
        return Error{"no station depths"};
    ScenarioSettings s;
    s.sampleRate = tool.limits.sampleRate;
    s.seed = seed;
    s.dwell = tool.limits.settleTime + programme.dwell;
    s.turnTimePer90 = tool.limits.turnTime;
    // The tool's turn time is per position (stationRigTime), the simulator's per 90°: a station's
    // turns of 360° / (K − 1) each take the tool's turn time.
    const double stationTurnPer90 =
        tool.limits.turnTime * (units::kPi / 2.0) / programme.positionStep();
    s.positions = programme.positions;
    s.stationDepths = depths;
    s.travelSpeed = tool.limits.maxSpeed;
    s.latitude = latitude;
    s.magnitudes = SensorErrorMagnitudes::fromToolModel(tool, s.magnitudes.calibration);

    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    SimulationSetup setup;
    setup.site.latitude = latitude;
    setup.sampleRate = s.sampleRate;
    setup.errors = SensorErrors::draw(s.magnitudes, rng);
    setup.startDepth = depths.front();
    setup.twist.initial = 2.0 * units::kPi * uniform(rng);
    if (continuous) {
        s.runSpeed = runSpeed;
        setup.startFrameAngle = 2.0 * units::kPi * uniform(rng);
    }
    for (std::size_t i = 0; i < depths.size(); ++i) {
        if (i > 0 && continuous) {
            ContinuousSpan span;
            span.toDepth = depths[i];
            span.speed = runSpeed;
            span.turnTimePer90 = s.turnTimePer90;
            setup.programme.emplace_back(span);
        } else if (i > 0) {
            Travel tr;
            tr.toDepth = depths[i];
            tr.speed = s.travelSpeed;
            setup.programme.emplace_back(tr);
        }
        PointStation st;
        st.measuredDepth = depths[i];
        st.positions = programme.positions;
        st.positionStep = programme.positionStep();
        st.dwell = s.dwell;
        st.turnTimePer90 = stationTurnPer90;
        st.wiggleAmplitude = s.wiggle;
        if (!continuous)
            st.startFrameAngle = 2.0 * units::kPi * uniform(rng);
        setup.programme.emplace_back(st);
    }
    setup.seed = rng();
    return Scenario{"plan",
                    continuous ? "a planned continuous programme" : "a planned point programme", s,
                    std::move(profile).value(), std::move(setup)};
}

}  // namespace

Result<Scenario> pointProgrammeScenario(const std::vector<SurveyStation>& plan,
                                        const std::vector<double>& depths,
                                        const StationProgramme& programme, const ToolModel& tool,
                                        double latitude, std::uint64_t seed) {
    return programmeScenario(plan, depths, programme, 0.0, tool, latitude, seed);
}

Result<Scenario> continuousProgrammeScenario(const std::vector<SurveyStation>& plan,
                                             const std::vector<double>& depths,
                                             const StationProgramme& programme, double speed,
                                             const ToolModel& tool, double latitude,
                                             std::uint64_t seed) {
    if (!(speed > 0.0))
        return Error{"the run speed must be > 0"};
    return programmeScenario(plan, depths, programme, speed, tool, latitude, seed);
}

}  // namespace apsida::core
