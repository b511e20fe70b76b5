// Reading LAS: the parser on text in memory (MB/s of a file that is nearly all ~A), the streamed
// reader from a file (page cache warm), and readRawLog on a 6-hour log at 100 Hz (2.16 M rows of
// the eight curves), the target being well under 3 s. Peak memory: apsida_rss_probe.

#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <string>

#include "SyntheticRawLog.h"
#include "io/LasReader.h"
#include "io/RawLogReader.h"
#include "io/RawLogWriter.h"

namespace {

using namespace apsida;

constexpr std::size_t kSixHoursAt100Hz = 6 * 3600 * 100;

const std::string& text200k() {
    static const std::string text = io::formatRawLog(bench::syntheticRawLog(200'000));
    return text;
}

/// A file of rows rows, written once per process into the temporary directory.
const std::string& fileOf(std::size_t rows) {
    static std::map<std::size_t, std::string> paths;
    auto it = paths.find(rows);
    if (it == paths.end()) {
        const std::string path = (std::filesystem::temp_directory_path() /
                                  ("apsida-bench-" + std::to_string(rows) + ".las"))
                                     .string();
        io::writeRawLog(path, bench::syntheticRawLog(rows));
        it = paths.emplace(rows, path).first;
    }
    return it->second;
}

void BM_ParseLasInMemory(benchmark::State& state) {
    const std::string& text = text200k();
    for (auto _ : state) {
        io::LasFile f = io::parseLas(text, "bench.las");
        benchmark::DoNotOptimize(f.curves.data());
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                            static_cast<std::int64_t>(text.size()));
}
BENCHMARK(BM_ParseLasInMemory)->Unit(benchmark::kMillisecond);

void BM_ReadLasFileStreamed(benchmark::State& state) {
    const std::string& path = fileOf(200'000);
    const auto bytes = static_cast<std::int64_t>(std::filesystem::file_size(path));
    for (auto _ : state) {
        io::LasFile f = io::readLas(path);
        benchmark::DoNotOptimize(f.curves.data());
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * bytes);
}
BENCHMARK(BM_ReadLasFileStreamed)->Unit(benchmark::kMillisecond);

void BM_ReadRawLogSixHours(benchmark::State& state) {
    const std::string& path = fileOf(kSixHoursAt100Hz);
    const auto bytes = static_cast<std::int64_t>(std::filesystem::file_size(path));
    for (auto _ : state) {
        io::RawLogFile f = io::readRawLog(path);
        benchmark::DoNotOptimize(f.log.samples.time.data());
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * bytes);
    state.counters["rows"] = static_cast<double>(kSixHoursAt100Hz);
}
BENCHMARK(BM_ReadRawLogSixHours)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
