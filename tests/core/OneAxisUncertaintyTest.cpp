#include "core/processing/RunUncertainty.h"
#include "core/uncertainty/OneAxisUncertainty.h"

#include <gtest/gtest.h>

#include "core/base/Units.h"
#include "core/simulation/SimulationScenarios.h"
#include "core/uncertainty/ErrorEllipse.h"

namespace apsida::test {
namespace {

using namespace apsida::core;

OneAxisBudget straightHorizontal(int points, double spacing) {
    OneAxisBudget b;
    for (int i = 0; i < points; ++i)
        b.survey.push_back({spacing * i, units::degToRad(90.0), 0.0});  // due north
    b.randomAzimuth.assign(b.survey.size(), 0.0);
    b.randomInclination.assign(b.survey.size(), 0.0);
    return b;
}

TEST(OneAxisUncertainty, CommonAzimuthErrorSwingsTheEnd) {
    OneAxisBudget b = straightHorizontal(11, 10.0);
    b.shared.push_back({"common", std::vector<double>(11, 0.01), std::vector<double>(11, 0.0)});
    auto u = propagateOneAxis(b);
    ASSERT_TRUE(u.ok()) << u.error();
    EXPECT_NEAR(u->covariance.front().norm(), 0.0, 1e-15);
    EXPECT_NEAR(u->covariance.back()(1, 1), 1.0, 1e-6);  // (100 m · 0.01)² east
    EXPECT_NEAR(u->covariance.back()(0, 0), 0.0, 1e-9);
    EXPECT_NEAR(u->covariance[5](1, 1), 0.25, 1e-6);
}

TEST(OneAxisUncertainty, IndependentErrorsAverage) {
    OneAxisBudget b = straightHorizontal(2, 100.0);
    b.randomAzimuth = {0.01, 0.01};
    b.randomInclination = {0.02, 0.0};
    auto u = propagateOneAxis(b);
    ASSERT_TRUE(u.ok()) << u.error();
    // Each end turns half the course: (50 · 0.01)² twice east; the first end's θ error 50 · 0.02
    // vertical.
    EXPECT_NEAR(u->covariance.back()(1, 1), 0.5, 1e-6);
    EXPECT_NEAR(u->covariance.back()(2, 2), 1.0, 1e-6);
    // Many independent stations: var grows like L·Δ σ², far below the common error's L² σ².
    OneAxisBudget m = straightHorizontal(101, 10.0);
    m.randomAzimuth.assign(101, 0.01);
    auto v = propagateOneAxis(m);
    ASSERT_TRUE(v.ok());
    EXPECT_NEAR(v->covariance.back()(1, 1), 100 * 100.0 * 1e-4 - 2 * 25.0 * 1e-4, 1e-6);
}

TEST(OneAxisUncertainty, RejectsMismatchedSizes) {
    OneAxisBudget b = straightHorizontal(3, 10.0);
    b.randomAzimuth.pop_back();
    EXPECT_FALSE(propagateOneAxis(b).ok());
    EXPECT_FALSE(propagateOneAxis(OneAxisBudget{}).ok());
}

// The inclinations move with the accelerometers' errors alone (the tool's z bias and scale factors,
// shared by the run; each station's own fit), and the gyro's errors move none of them. The
// inclination errors give the plan ellipse its minor axis along the hole (one source for a span's
// azimuth and inclination made the ellipse flat, its minor axis a few tenths of a millimetre on
// the paper's well): at least half what the inclinations alone spread.
TEST(OneAxisUncertainty, AzimuthAndInclinationSourcesAreApart) {
    ScenarioSettings settings = scenarioSettings("bystrinskoye").value();
    settings.sampleRate = 10.0;
    const auto sim = makeScenario("bystrinskoye", settings).value().simulate();
    ASSERT_TRUE(sim.ok()) << sim.error();
    const ProcessingSettings processing;
    const auto run = processLog(sim->log, processing);
    ASSERT_TRUE(run.ok()) << run.error();
    const auto budget = oneAxisBudget(*run, processing.tool);
    ASSERT_TRUE(budget.ok()) << budget.error();
    OneAxisBudget tiltsOnly = *budget;
    tiltsOnly.randomAzimuth.assign(tiltsOnly.survey.size(), 0.0);
    tiltsOnly.shared.clear();
    int tiltSources = 0;
    for (const OneAxisErrorSource& source : budget->shared) {
        const bool tilt = source.name.rfind("accelerometer", 0) == 0;
        for (std::size_t i = 0; i < source.azimuth.size() && !tilt; ++i)
            EXPECT_EQ(source.inclination[i], 0.0) << source.name;
        if (tilt) {
            ++tiltSources;
            OneAxisErrorSource inclinationOnly = source;
            inclinationOnly.azimuth.assign(source.azimuth.size(), 0.0);
            tiltsOnly.shared.push_back(inclinationOnly);
        }
    }
    EXPECT_EQ(tiltSources, 4);  // b_z, s_x, s_y, s_z
    const auto full = propagateOneAxis(*budget);
    const auto tilts = propagateOneAxis(tiltsOnly);
    ASSERT_TRUE(full.ok() && tilts.ok());
    const Eigen::Matrix3d& c = full->covariance.back();
    const Eigen::Matrix3d& t = tilts->covariance.back();
    const double tiltSpread = std::sqrt(t(0, 0) + t(1, 1));
    ASSERT_GT(tiltSpread, 1e-3);  // millimetres at 680 m: worth the check
    const Ellipse e = ellipseOf(c.topLeftCorner<2, 2>());
    EXPECT_GT(e.semiMinor, 0.5 * tiltSpread) << "minor " << e.semiMinor << " m";
}

}  // namespace
}  // namespace apsida::test
