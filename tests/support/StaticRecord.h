#pragma once
// A static record for the sensor-characterisation tests of io, views and the desktop app: the
// probe standing still at 50 m for `seconds` at 10 Hz, its gyro the noise of
// core/simulation/NoiseProcesses (white, flicker and a rate random walk of a mid-grade gyro, so the
// Allan curve has a −1/2 slope, a floor and a minimum inside the trusted τ), its accelerometers
// white around (0, 0, 1) g, written as a raw log by io::writeRawLog. Deterministic for a seed.

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <random>
#include <string>

#include "core/base/RawLog.h"
#include "core/base/Units.h"
#include "core/simulation/NoiseProcesses.h"
#include "io/RawLogWriter.h"

namespace apsida::test {

struct StaticRecordShape {
    double seconds = 4000.0;
    double samplePeriod = 0.1;  ///< [s]
    long gapAtSample = -1;      ///< TIME jumps by 5 s before this sample (< 0: none)
    std::uint64_t seed = 11;
};

/// The gyro's noise in °/h: ARW 0.005 °/√h, B 0.15 °/h (flicker 0.3…30 s), a rate random walk
inline core::StaticNoiseModel staticGyroModel(double samplePeriod) {
    core::StaticNoiseModel model;
    model.samplePeriod = samplePeriod;
    model.whiteNoise = 0.005 * 60.0;
    model.biasInstability = 0.15;
    model.flickerMinTime = 0.3;
    model.flickerMaxTime = 30.0;
    model.rateRandomWalk = 0.03;
    model.bias = 7.5;
    return model;
}

inline core::RawLog staticRecord(const StaticRecordShape& shape = {}) {
    const auto n = static_cast<std::size_t>(std::llround(shape.seconds / shape.samplePeriod));
    const auto gyro = core::generateStaticNoise(staticGyroModel(shape.samplePeriod), n, shape.seed);
    std::mt19937_64 rng(shape.seed + 1);
    std::normal_distribution<double> normal(0.0, 1.0);
    core::RawLog log;
    log.site.latitude = core::units::degToRad(55.75);
    log.site.longitude = core::units::degToRad(37.62);
    core::RawSamples& s = log.samples;
    s.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const bool afterGap = shape.gapAtSample >= 0 && static_cast<long>(i) >= shape.gapAtSample;
        s.time.push_back(static_cast<double>(i) * shape.samplePeriod + (afterGap ? 5.0 : 0.0));
        s.depth.push_back(50.0);
        s.gyroRate.push_back(gyro[i] * core::units::kDegreePerHour);
        s.accelX.push_back(1e-3 * normal(rng));
        s.accelY.push_back(1e-3 * normal(rng));
        s.accelZ.push_back(1.0 + 1e-3 * normal(rng));
        s.frameAngle.push_back(core::units::degToRad(90.0));
    }
    return log;
}

/// Writes the record into the temporary directory under `name`; returns its path.
inline std::string writeStaticRecord(const std::string& name, const StaticRecordShape& shape = {}) {
    const std::filesystem::path path = std::filesystem::temp_directory_path() / name;
    io::writeRawLog(path.string(), staticRecord(shape));
    return path.string();
}

}  // namespace apsida::test
