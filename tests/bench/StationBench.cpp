// Cost of one station: the rate model alone, and the whole solution with every formula's σ.

#include <benchmark/benchmark.h>

#include <random>

#include "SyntheticStation.h"
#include "core/base/Units.h"
#include "core/station/RateSolver.h"
#include "core/station/StationSolver.h"

namespace {

using namespace apsida;

std::vector<core::PositionMean> station() {
    test::StationTruth t;
    t.azimuth = core::units::degToRad(40.0);
    t.inclination = core::units::degToRad(30.0);
    t.toolface = 0.7;
    t.latitude = core::units::degToRad(60.0);
    std::mt19937_64 rng(1);
    test::StationNoise noise{core::units::degphToRadps(0.03), 2e-5, 0.0};
    return test::makeStation(t, test::idealIncrements(), test::equalTimes(5, 40.0), noise, rng);
}

void BM_RateLeastSquares(benchmark::State& state) {
    const auto pos = station();
    std::vector<core::RateObservation> obs;
    for (const auto& p : pos) {
        obs.push_back({p.frameAngle - pos.front().frameAngle, p.time, p.rate, p.rateVariance});
    }
    for (auto _ : state) {
        benchmark::DoNotOptimize(core::solveRates(obs, core::RateEstimator::LeastSquares));
    }
}
BENCHMARK(BM_RateLeastSquares);

void BM_SolveStation(benchmark::State& state) {
    const auto pos = station();
    const core::EarthModel earth(core::units::degToRad(60.0));
    const core::StationSettings settings;
    for (auto _ : state) {
        benchmark::DoNotOptimize(core::solveStation(pos, earth, settings));
    }
}
BENCHMARK(BM_SolveStation);

}  // namespace
