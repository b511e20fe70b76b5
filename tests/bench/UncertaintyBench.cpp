// The covariance of a 10 000-station survey (1 m stations: vertical to 500 m, build 3°/30 m to
// 80°, then hold) under the OWSG GYRO-NS-CT model (docs/PERFORMANCE.md; target < 0.5 s).

#include <benchmark/benchmark.h>

#include <vector>

#include "core/base/Units.h"
#include "core/trajectory/MinimumCurvature.h"
#include "core/uncertainty/PositionUncertainty.h"
#include "io/ErrorModelReader.h"

namespace {

std::vector<apsida::core::TrajectoryPoint> longSurvey() {
    using apsida::core::units::degToRad;
    std::vector<apsida::core::SurveyStation> s;
    for (int k = 0; k < 10000; ++k) {
        const double md = k;
        const double inc = md < 500.0 ? 0.0 : std::min(80.0, (md - 500.0) * 0.1);
        s.push_back({md, degToRad(inc), degToRad(md < 500.0 ? 0.0 : 40.0)});
    }
    return apsida::core::minimumCurvature(s).value();
}

void BM_UncertaintyGyroNsCt10k(benchmark::State& state) {
    const auto path = longSurvey();
    const auto model = apsida::io::loadErrorModel("GYRO-NS-CT");
    for (auto _ : state) {
        auto u = apsida::core::propagateErrorModel(model, path, 0.5);
        benchmark::DoNotOptimize(u);
    }
}
BENCHMARK(BM_UncertaintyGyroNsCt10k)->Unit(benchmark::kMillisecond);

}  // namespace
