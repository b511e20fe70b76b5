#pragma once
// A synthetic raw log for the read benchmarks and the RSS probe: rows at rate Hz of the eight
// curves of the profile, a probe lowered at 1 m/s with noisy sensors (a fixed LCG, so every run
// writes the same file). Not a physical simulation: only the shape and the size of the text
// matter here.

#include <cmath>
#include <cstdint>
#include <string>

#include "core/base/RawLog.h"
#include "core/base/Units.h"
#include "io/RawLogWriter.h"

namespace apsida::bench {

inline core::RawLog syntheticRawLog(std::size_t rows, double rateHz = 100.0) {
    core::RawLog log;
    core::RawSamples& s = log.samples;
    s.reserve(rows);
    s.temperature.reserve(rows);
    std::uint64_t state = 12345;
    const auto noise = [&state] {  // uniform in [-1, 1)
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;
        return static_cast<double>(state >> 11) * 0x1.0p-52 - 1.0;
    };
    namespace u = core::units;
    for (std::size_t i = 0; i < rows; ++i) {
        const double t = static_cast<double>(i) / rateHz;
        s.time.push_back(t);
        s.depth.push_back(50.0 + 0.1 * t + 0.002 * noise());
        s.gyroRate.push_back((-8.0 + 2.0 * noise()) * u::kDegreePerHour);
        s.accelX.push_back(-0.02 + 2e-4 * noise());
        s.accelY.push_back(0.004 + 2e-4 * noise());
        s.accelZ.push_back(1.0016 + 2e-4 * noise());
        s.frameAngle.push_back(u::wrapTwoPi(0.01 * t + 0.001 * noise()));
        s.temperature.push_back(25.0 + 0.0001 * t);
    }
    log.site.latitude = 60.0 * u::kDegree;
    log.site.longitude = 30.0 * u::kDegree;
    return log;
}

}  // namespace apsida::bench
