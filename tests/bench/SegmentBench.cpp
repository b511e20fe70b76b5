// Segmentation and the whole run's processing of a simulated 6-hour point survey at 100 Hz
// (69 random five-position stations, 2.16 M samples), in memory: the part of the issue's "read
// and segmented in under 3 s" that comes after the read (docs/PERFORMANCE.md).

#include <benchmark/benchmark.h>

#include "core/processing/RunSurvey.h"
#include "core/segmentation/Segmenter.h"
#include "core/simulation/SimulationScenarios.h"

namespace {

const apsida::core::Simulation& sixHours() {
    static const apsida::core::Simulation sim = [] {
        apsida::core::RandomWellSettings cfg;
        cfg.base.sampleRate = 100.0;
        cfg.base.seed = 6;
        cfg.stations = 69;
        cfg.spacing = 50.0;
        return apsida::core::randomWell(cfg).value().simulate().value();
    }();
    return sim;
}

void BM_SegmentSixHours(benchmark::State& state) {
    const auto& sim = sixHours();
    for (auto _ : state) {
        auto seg = apsida::core::segmentRawLog(sim.log.samples);
        benchmark::DoNotOptimize(seg);
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(sim.log.samples.size()));
}
BENCHMARK(BM_SegmentSixHours)->Unit(benchmark::kMillisecond);

void BM_ProcessRunSixHours(benchmark::State& state) {
    const auto& sim = sixHours();
    for (auto _ : state) {
        auto run = apsida::core::processRun(sim.log, {});
        benchmark::DoNotOptimize(run);
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(sim.log.samples.size()));
}
BENCHMARK(BM_ProcessRunSixHours)->Unit(benchmark::kMillisecond);

}  // namespace
