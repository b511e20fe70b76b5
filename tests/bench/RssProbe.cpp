// apsida_rss_probe: reads a raw log and prints its rows, the seconds taken and the peak resident
// memory of the process (getrusage ru_maxrss), so that the whole pipeline's memory can be checked
// against the target (peak < 2x the samples as doubles), then segments it and solves
// the whole run (stations and continuous spans), timing each stage.
//
//   apsida_rss_probe FILE [--latitude DEG]   read, segment and process FILE
//   apsida_rss_probe --make FILE ROWS        write a synthetic raw log of ROWS rows at 100 Hz
//   apsida_rss_probe --simulate FILE STATIONS
//                                            write a simulated point survey at 100 Hz (random
//                                            well, 5 x 50 s positions: 54 stations ≈ 6 hours)
//   apsida_rss_probe --simulate-continuous FILE HOURS
//                                            write a simulated run with continuous spans at
//                                            100 Hz (in- and out-runs 10 ↔ 680 m on the paper's
//                                            well, a station every 134 m), at least HOURS long
//   apsida_rss_probe --simulate-long FILE SPEED
//                                            write the paper's well (bystrinskoye) at 100 Hz as
//                                            one continuous in-run at SPEED m/s between its two
//                                            stations (0.2: about 1.1 h, 28 MB; scripts/bench.sh)
//
// The processing is timed twice: processRun (the run alone) and processLog (the run, the
// trajectory, the in-run / out-run comparison and the QC, as the CLI runs it); end_to_end_seconds
// is read + processLog (which segments again inside).

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "ContinuousLog.h"
#include "SyntheticRawLog.h"
#include "core/processing/Processing.h"
#include "core/processing/RunSurvey.h"
#include "core/segmentation/Segmenter.h"
#include "core/simulation/SimulationScenarios.h"
#include "io/InputError.h"
#include "io/RawLogReader.h"
#include "io/RawLogWriter.h"

namespace {

double peakRssMiB() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

}  // namespace

int main(int argc, char** argv) {
    using namespace apsida;
    try {
        if (argc == 4 && std::string(argv[1]) == "--make") {
            const auto rows = static_cast<std::size_t>(std::strtoull(argv[3], nullptr, 10));
            io::writeRawLog(argv[2], bench::syntheticRawLog(rows));
            std::printf("wrote %zu rows to %s\n", rows, argv[2]);
            return 0;
        }
        if (argc == 4 && std::string(argv[1]) == "--simulate") {
            core::RandomWellSettings cfg;
            cfg.base.sampleRate = 100.0;
            cfg.base.seed = 6;
            cfg.stations = std::atoi(argv[3]);
            cfg.spacing = 50.0;
            const auto scenario = core::randomWell(cfg);
            const auto sim = scenario
                                 ? scenario->simulate()
                                 : core::Result<core::Simulation>(core::Error{scenario.error()});
            if (!sim) {
                std::fprintf(stderr, "%s\n", sim.error().c_str());
                return 1;
            }
            io::writeRawLog(argv[2], sim->log);
            std::printf("wrote %zu rows to %s\n", sim->log.samples.size(), argv[2]);
            return 0;
        }
        if (argc == 4 && std::string(argv[1]) == "--simulate-continuous") {
            const core::Simulation sim = bench::continuousRoundTrips(std::strtod(argv[3], nullptr));
            io::writeRawLog(argv[2], sim.log);
            std::printf("wrote %zu rows (%.2f h) to %s\n", sim.log.samples.size(),
                        (sim.log.samples.time.back() - sim.log.samples.time.front()) / 3600.0,
                        argv[2]);
            return 0;
        }
        if (argc == 4 && std::string(argv[1]) == "--simulate-long") {
            const core::Simulation sim = bench::longContinuousRun(std::strtod(argv[3], nullptr));
            io::writeRawLog(argv[2], sim.log);
            std::printf("wrote %zu rows (%.2f h) to %s\n", sim.log.samples.size(),
                        (sim.log.samples.time.back() - sim.log.samples.time.front()) / 3600.0,
                        argv[2]);
            return 0;
        }
        if (argc != 2 && !(argc == 4 && std::string(argv[2]) == "--latitude")) {
            std::fprintf(stderr, "usage: %s FILE [--latitude DEG] | --make FILE ROWS\n", argv[0]);
            return 2;
        }
        io::RawLogReadOptions options;
        if (argc == 4)
            options.requireLatitude = false;  // the latitude is the processing's, not the read's
        const auto start = std::chrono::steady_clock::now();
        const io::RawLogFile f = io::readRawLog(argv[1], options);
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const std::size_t rows = f.log.samples.size();
        const std::size_t curves =
            7 + (f.log.samples.temperature.empty() ? 0 : 1) + f.header.extraCurves.size();
        const double samplesMiB =
            static_cast<double>(rows * curves * sizeof(double)) / (1024.0 * 1024.0);
        std::printf(
            "rows %zu\ncurves %zu\nread_seconds %.3f\npeak_rss_mib_after_read %.1f\n"
            "samples_mib %.1f\n",
            rows, curves, seconds, peakRssMiB(), samplesMiB);
        auto lap = std::chrono::steady_clock::now();
        const auto seg = core::segmentRawLog(f.log.samples);
        const double segmentSeconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - lap).count();
        lap = std::chrono::steady_clock::now();
        const auto run = core::processRun(f.log, {});
        const double processSeconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - lap).count();
        std::printf(
            "segment_seconds %.3f\nstations %zu\nread_and_segment_seconds %.3f\n"
            "process_run_seconds %.3f (segmentation again, stations, continuous spans)\n"
            "peak_rss_mib %.1f\npeak_over_samples %.2f\n",
            segmentSeconds, seg ? seg->stations.size() : 0, seconds + segmentSeconds,
            processSeconds, peakRssMiB(), peakRssMiB() / samplesMiB);
        lap = std::chrono::steady_clock::now();
        const auto processed = core::processLog(f.log, {});
        const double logSeconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - lap).count();
        std::size_t spans = 0, solved = 0;
        if (processed) {
            spans = processed->run.continuous.size();
            for (const auto& c : processed->run.continuous)
                solved += c.solved ? 1 : 0;
        }
        std::printf(
            "process_log_seconds %.3f (run, trajectory of %zu points, comparison, QC)\n"
            "continuous_spans %zu solved %zu\nend_to_end_seconds %.3f (read + processLog)\n"
            "peak_rss_mib_end %.1f\n",
            logSeconds, processed ? processed->trajectory.size() : 0, spans, solved,
            seconds + logSeconds, peakRssMiB());
        return processed ? 0 : 1;
    } catch (const io::InputError& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 1;
    }
}
