// Validation of the one-axis tool's own model (`apsida-1ax`, core/uncertainty/OneAxisUncertainty.h)
// by Monte Carlo: the same well simulated with different seeds (sensor errors and noise), each run
// processed as a user has it (processLog), its trajectory tied at the first survey point to the
// truth; the sample covariance of the north/east error at the last point against the model's mean
// prediction. The acceptance: the predicted horizontal variance (trace of the N/E block) within
// 15 % of the observed one, ≥ 500 runs at the scenario's own rate (`ctest -L accuracy`:
// accuracy.one_axis_monte_carlo). CI runs the same with APSIDA_1AX_RUNS (default 60) draws at
// APSIDA_1AX_RATE (default 10 Hz, the accelerometer noise scaled to keep its density; ≤ 0: the
// scenario's own rate) and a looser check (40 %). APSIDA_1AX_DEBUG=1 prints every station's error.
// The draws run on all cores (Parallel.h), each seeded by its index: the figures do not depend on
// the threads.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "ContinuousSupport.h"
#include "Parallel.h"
#include "core/base/Units.h"
#include "core/processing/Processing.h"
#include "core/processing/RunUncertainty.h"
#include "core/simulation/SimulationScenarios.h"
#include "core/trajectory/MinimumCurvature.h"
#include "core/uncertainty/OneAxisUncertainty.h"

namespace apsida::test {
namespace {

using namespace apsida::core;

int runs() {
    const char* env = std::getenv("APSIDA_1AX_RUNS");
    const int n = env ? std::atoi(env) : 0;
    return n >= 10 ? n : 60;
}

double sampleRate() {
    const char* env = std::getenv("APSIDA_1AX_RATE");
    if (!env)
        return 10.0;
    return std::atof(env);  // ≤ 0: the scenario's own rate
}

struct Draw {
    bool ok = false;
    Eigen::Vector2d error = Eigen::Vector2d::Zero();  ///< N, E at the last point [m]
    double predicted = 0.0;                           ///< trace of the model's N/E block [m²]
    double predictedIndependent = 0.0;                ///< every error independent
    /// A station whose azimuth is off by more than 10 of its σ (a gross error, outside any
    /// Gaussian model): the draw is counted, not compared.
    bool gross = false;
};

/// The survey's end relative to its first point, by minimum curvature.
Eigen::Vector3d endOffset(const std::vector<SurveyStation>& stations) {
    auto t = minimumCurvature(stations);
    EXPECT_TRUE(t.ok()) << t.error();
    if (!t)
        return Eigen::Vector3d::Constant(std::nan(""));
    return {t->back().north - t->front().north, t->back().east - t->front().east,
            t->back().verticalDepth - t->front().verticalDepth};
}

Draw draw(const std::string& scenario, std::uint64_t seed) {
    Draw d;
    ScenarioSettings s = scenarioSettings(scenario).value();
    const double nominalRate = s.sampleRate;
    if (sampleRate() > 0.0)
        s.sampleRate = sampleRate();
    s.seed = seed;
    s.magnitudes.accelNoise *= std::sqrt(s.sampleRate / nominalRate);
    auto sc = makeScenario(scenario, s);
    EXPECT_TRUE(sc.ok()) << sc.error();
    if (!sc)
        return d;
    auto sim = sc->simulate();
    EXPECT_TRUE(sim.ok()) << sim.error();
    if (!sim)
        return d;
    // The idealised scenarios' errors are the idealised tool's: the model is given that tool
    // (tests/accuracy/CoverageStudy.cpp scores the real tool's, conventions §8).
    ProcessingSettings settings;
    settings.tool = idealisedToolModel();
    auto run = processLog(sim->log, settings);
    EXPECT_TRUE(run.ok()) << run.error();
    if (!run)
        return d;
    const std::vector<SurveyStation> survey = surveyStations(run->run.survey);
    const Eigen::Vector3d measured = endOffset(survey);
    Eigen::Vector3d truth;
    if (scenario == "bystrinskoye") {  // the true path, first survey point to last
        const PathTruthRow* a = truthAt(*sim, survey.front().measuredDepth);
        const PathTruthRow* b = truthAt(*sim, survey.back().measuredDepth);
        EXPECT_TRUE(a && b) << survey.front().measuredDepth << " " << survey.back().measuredDepth;
        if (!a || !b)
            return d;
        truth = {b->north - a->north, b->east - a->east, b->verticalDepth - a->verticalDepth};
    } else {  // the true attitudes at the survey's depths, by the same minimum curvature
        std::vector<SurveyStation> stations;
        for (const SurveyStation& m : survey) {
            const ProfileAttitude t = sc->profile.attitude(m.measuredDepth);
            stations.push_back({m.measuredDepth, t.inclination, t.azimuth});
        }
        truth = endOffset(stations);
    }
    d.error = (measured - truth).head<2>();
    for (const SurveyPoint& p : run->run.survey) {
        if (p.source != SurveySource::Station || !p.azimuthDefined)
            continue;
        for (const StationTruthRow& t : sim->truth.stations)
            if (std::abs(t.measuredDepth - p.station.measuredDepth) < 0.5 &&
                std::abs(units::wrapPi(p.station.azimuth - t.azimuth)) > 10.0 * p.azimuthSigma)
                d.gross = true;
    }
    if (std::getenv("APSIDA_1AX_DEBUG")) {
        for (std::size_t i = 0; i < survey.size(); ++i) {
            const SurveyPoint& p = run->run.survey[i];
            double tA = 0.0, tI = 0.0;
            for (const StationTruthRow& t : sim->truth.stations)
                if (std::abs(t.measuredDepth - p.station.measuredDepth) < 0.5) {
                    tA = t.azimuth;
                    tI = t.inclination;
                }
            std::printf("dbg seed %llu md %.0f I %.2f dA %.3f sA %.3f dI %.4f\n",
                        static_cast<unsigned long long>(seed), p.station.measuredDepth,
                        units::radToDeg(p.station.inclination), diffDeg(p.station.azimuth, tA),
                        units::radToDeg(p.azimuthSigma),
                        units::radToDeg(p.station.inclination - tI));
        }
    }
    auto model = oneAxisUncertainty(*run, settings.tool);
    EXPECT_TRUE(model.ok()) << model.error();
    auto independent = oneAxisUncertainty(*run, settings.tool, OneAxisSettings{false, false});
    if (!model || !independent)
        return d;
    d.predicted = model->covariance.back().topLeftCorner<2, 2>().trace();
    d.predictedIndependent = independent->covariance.back().topLeftCorner<2, 2>().trace();
    d.ok = true;
    return d;
}

class OneAxisMonteCarlo : public ::testing::TestWithParam<const char*> {};

TEST_P(OneAxisMonteCarlo, PredictedHorizontalVarianceMatches) {
    const std::string scenario = GetParam();
    const int n = runs();
    std::vector<Draw> draws(static_cast<std::size_t>(n));
    parallelFor(draws.size(), [&](std::size_t i) { draws[i] = draw(scenario, 9000 + i); });
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    double predicted = 0.0, independent = 0.0;
    std::vector<Draw> kept;
    for (std::size_t i = 0; i < draws.size(); ++i) {
        ASSERT_TRUE(draws[i].ok) << "draw " << i;
        if (!draws[i].gross)
            kept.push_back(draws[i]);
    }
    const std::size_t gross = draws.size() - kept.size();
    // Before the point survey took a weak quadrant from the neighbouring stations
    // (PointSurveySettings::quadrantFromNeighbours), 8 % of the `stations` draws had the 89°
    // station at 180° − A; now none in 500 (docs/ACCURACY.md). One in a hundred is allowed.
    EXPECT_LE(static_cast<double>(gross), 0.01 * static_cast<double>(n) + 1.0);
    for (const Draw& d : kept) {
        mean += d.error;
        predicted += d.predicted;
        independent += d.predictedIndependent;
    }
    const double count = static_cast<double>(kept.size());
    mean /= count;
    predicted /= count;
    independent /= count;
    Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
    for (const Draw& d : kept)
        cov += (d.error - mean) * (d.error - mean).transpose();
    cov /= count - 1.0;
    const double observed = cov.trace();
    const double ratio = predicted / observed;
    std::printf(
        "apsida-1ax %s, %d runs at %.0f Hz: mean error N %.3f E %.3f m; observed "
        "cov NN %.4f EE %.4f NE %.4f m2\n",
        scenario.c_str(), n, sampleRate(), mean.x(), mean.y(), cov(0, 0), cov(1, 1), cov(0, 1));
    std::printf("| %s | %d | %zu | %.4f | %.4f | %.3f | %.4f | %.3f |\n", scenario.c_str(), n,
                gross, observed, predicted, ratio, independent, independent / observed);
    const double tolerance = n >= 500 ? 0.15 : 0.40;
    EXPECT_NEAR(ratio, 1.0, tolerance) << "predicted " << predicted << " observed " << observed;
}

INSTANTIATE_TEST_SUITE_P(Scenario, OneAxisMonteCarlo, ::testing::Values("bystrinskoye", "stations"),
                         [](const ::testing::TestParamInfo<const char*>& p) {
                             return std::string(p.param);
                         });

}  // namespace
}  // namespace apsida::test
