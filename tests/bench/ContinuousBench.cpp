// The continuous survey's solver and the whole processing of a log with continuous spans
// (docs/PERFORMANCE.md, the issue's "≥ 5 million samples/s on one core" and "the 6-hour 100 Hz
// log end to end in under 5 s").
//
// * BM_SolveContinuous: solveContinuous over the held span of the paper's well run at 0.1 m/s
//   (10 → 680 m in 6700 s at 100 Hz: 0.67 M samples), closed on the station at 680 m, the fixes
//   from the truth. Items = samples of the span.
// * BM_SolveContinuousOneThread: the same on the calling thread alone (secondThread off), so that
//   its CPU time is the whole work: samples per second per core.
// * BM_ProcessLogSixHoursContinuous: processLog (segmentation, stations, continuous spans,
//   trajectory, comparison, QC) of a 6-hour 100 Hz log of in-runs and out-runs on the same well,
//   in memory. Items = samples of the log.

#include <benchmark/benchmark.h>

#include <optional>

#include "ContinuousLog.h"
#include "core/base/EarthModel.h"
#include "core/continuous/ContinuousSurvey.h"
#include "core/processing/Processing.h"
#include "core/segmentation/Segmenter.h"

namespace {

using namespace apsida;

struct LongSpan {
    core::Simulation sim;
    core::SampleSpan span;
    core::StationFix start, end;
};

core::StationFix fixAt(const core::Simulation& sim, std::size_t i) {
    const core::StationTruthRow& st = sim.truth.stations.at(i);
    core::StationFix fix;
    fix.time = 0.5 * (st.startTime + st.endTime);
    fix.azimuth = st.azimuth;
    fix.azimuthSigma = 0.1 * core::units::kDegree;
    fix.driftSigma = core::units::degphToRadps(0.01);
    fix.noiseDensity = sim.truth.errors.gyroRandomWalk;
    return fix;
}

const LongSpan& longSpan() {
    static const LongSpan s = [] {
        LongSpan out{bench::longContinuousRun(0.1), {}, {}, {}};
        const auto seg = core::segmentRawLog(out.sim.log.samples).value();
        for (const core::SampleSpan& m : seg.moving)
            if (core::isHeldSpan(out.sim.log.samples, m, {}))
                out.span = m;
        out.start = fixAt(out.sim, 0);
        out.end = fixAt(out.sim, 1);
        return out;
    }();
    return s;
}

void BM_SolveContinuous(benchmark::State& state) {
    const LongSpan& s = longSpan();
    const core::EarthModel earth(s.sim.log.site.latitude,
                                 s.sim.log.site.groundElevation.value_or(0.0));
    for (auto _ : state) {
        auto r = core::solveContinuous(s.sim.log.samples, s.span, s.start, s.end, earth,
                                       s.sim.log.probe.gyro, core::ContinuousSettings{});
        if (!r)
            state.SkipWithError(r.error().c_str());
        benchmark::DoNotOptimize(r);
    }
    state.SetItemsProcessed(state.iterations() *
                            static_cast<std::int64_t>(s.span.end - s.span.begin));
    state.counters["samples"] = static_cast<double>(s.span.end - s.span.begin);
}
BENCHMARK(BM_SolveContinuous)->Unit(benchmark::kMillisecond);

void BM_SolveContinuousOneThread(benchmark::State& state) {
    const LongSpan& s = longSpan();
    const core::EarthModel earth(s.sim.log.site.latitude,
                                 s.sim.log.site.groundElevation.value_or(0.0));
    core::ContinuousSettings cfg;
    cfg.secondThread = false;
    for (auto _ : state) {
        auto r = core::solveContinuous(s.sim.log.samples, s.span, s.start, s.end, earth,
                                       s.sim.log.probe.gyro, cfg);
        if (!r)
            state.SkipWithError(r.error().c_str());
        benchmark::DoNotOptimize(r);
    }
    state.SetItemsProcessed(state.iterations() *
                            static_cast<std::int64_t>(s.span.end - s.span.begin));
}
BENCHMARK(BM_SolveContinuousOneThread)->Unit(benchmark::kMillisecond);

void BM_IsHeldSpan(benchmark::State& state) {
    const LongSpan& s = longSpan();
    for (auto _ : state)
        benchmark::DoNotOptimize(core::isHeldSpan(s.sim.log.samples, s.span, {}));
    state.SetItemsProcessed(state.iterations() *
                            static_cast<std::int64_t>(s.span.end - s.span.begin));
}
BENCHMARK(BM_IsHeldSpan)->Unit(benchmark::kMillisecond);

const core::Simulation& sixHoursContinuous() {
    static const core::Simulation sim = bench::continuousRoundTrips(6.0);
    return sim;
}

void BM_ProcessLogSixHoursContinuous(benchmark::State& state) {
    const core::Simulation& sim = sixHoursContinuous();
    std::size_t solved = 0;
    for (auto _ : state) {
        auto p = core::processLog(sim.log, {});
        if (!p) {
            state.SkipWithError(p.error().c_str());
            break;
        }
        solved = 0;
        for (const auto& c : p->run.continuous)
            solved += c.solved ? 1 : 0;
        benchmark::DoNotOptimize(p);
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(sim.log.samples.size()));
    state.counters["samples"] = static_cast<double>(sim.log.samples.size());
    state.counters["spans_solved"] = static_cast<double>(solved);
}
BENCHMARK(BM_ProcessLogSixHoursContinuous)->Unit(benchmark::kMillisecond);

}  // namespace
