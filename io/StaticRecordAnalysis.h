#pragma once
// Sensor characterisation of a static record (the probe standing still) as `apsida-cli allan` and
// the desktop's Tools ▸ Allan deviation run it, one code path for both: read the raw log, take one
// curve in its characterisation unit (GYRO rad/s → °/h, ACCX/ACCY/ACCZ g0 → mg), refuse a record
// with gaps in time (FILE:LINE of the first step off the record's step), and compute the
// overlapping Allan deviation, the noise coefficients and the dwell advice
// (core/sensor/AllanDeviation.h).
//
// Bad input throws io::InputError: the reader's, "FILE:LINE: TIME steps by …" for a gap, and
// "FILE: CURVE: …" when core refuses the series (too short, too many missing samples).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "RawLogFile.h"
#include "core/sensor/AllanDeviation.h"

namespace apsida::io {

enum class StaticCurve { Gyro, AccX, AccY, AccZ };

/// "GYRO", "ACCX", "ACCY", "ACCZ".
std::string_view toString(StaticCurve curve);
/// The curve by its mnemonic, any case; none for another name.
std::optional<StaticCurve> staticCurveFromString(std::string_view name);

struct StaticRecordOptions {
    StaticCurve curve = StaticCurve::Gyro;
    double minDwell = 10.0;   ///< shortest dwell to advise [s]
    double maxDwell = 600.0;  ///< longest dwell to advise [s]
    int positions = 5;        ///< frame positions of a station, for the station time
    core::AllanOptions allan;
};

struct StaticRecordAnalysis {
    std::string path;  ///< the log, as given
    StaticCurve curve = StaticCurve::Gyro;
    double minDwell = 10.0;   ///< [s], as asked
    double maxDwell = 600.0;  ///< [s], as asked
    /// The curve in its characterisation unit (°/h for the gyro, mg for an accelerometer); NaN
    /// where a sample is missing (core interpolates a few of them).
    std::vector<double> values;
    core::AllanCurve allan;  ///< deviations in the same unit
    core::NoiseCoefficients coefficients;
    core::DwellAdvice advice;

    [[nodiscard]] bool gyro() const { return curve == StaticCurve::Gyro; }
    /// The unit's token of the CLI's column names: "degph" or "mg".
    [[nodiscard]] std::string_view unitToken() const { return gyro() ? "degph" : "mg"; }
    /// The angle random walk [°/√h] (gyro) or velocity random walk [mg·√h]: N[unit·√s] / 60.
    [[nodiscard]] double randomWalk() const;
};

/// Reads the raw log at path and characterises one of its curves.
StaticRecordAnalysis analyseStaticRecord(const std::string& path,
                                         const StaticRecordOptions& options = {});

/// The same on a log already read (its path and sample lines are those of the messages).
StaticRecordAnalysis analyseStaticRecord(const RawLogFile& file,
                                         const StaticRecordOptions& options = {});

}  // namespace apsida::io
