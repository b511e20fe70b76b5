#include "StaticRecordAnalysis.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "CsvFormat.h"
#include "InputError.h"
#include "RawLogReader.h"
#include "Text.h"
#include "core/base/Units.h"

namespace apsida::io {

namespace {

const std::vector<double>& sourceOf(const core::RawSamples& s, StaticCurve curve) {
    switch (curve) {
        case StaticCurve::AccX:
            return s.accelX;
        case StaticCurve::AccY:
            return s.accelY;
        case StaticCurve::AccZ:
            return s.accelZ;
        case StaticCurve::Gyro:
            break;
    }
    return s.gyroRate;
}

}  // namespace

std::string_view toString(StaticCurve curve) {
    switch (curve) {
        case StaticCurve::AccX:
            return "ACCX";
        case StaticCurve::AccY:
            return "ACCY";
        case StaticCurve::AccZ:
            return "ACCZ";
        case StaticCurve::Gyro:
            break;
    }
    return "GYRO";
}

std::optional<StaticCurve> staticCurveFromString(std::string_view name) {
    for (StaticCurve c :
         {StaticCurve::Gyro, StaticCurve::AccX, StaticCurve::AccY, StaticCurve::AccZ}) {
        if (equalsIgnoreCaseAscii(name, toString(c)))
            return c;
    }
    return std::nullopt;
}

double StaticRecordAnalysis::randomWalk() const {
    // σ[unit]·√τ[s] → σ·√τ[h]: divide by √3600 = 60.
    return coefficients.whiteNoise / std::sqrt(core::units::kHour);
}

StaticRecordAnalysis analyseStaticRecord(const std::string& path,
                                         const StaticRecordOptions& options) {
    return analyseStaticRecord(readRawLog(path), options);
}

StaticRecordAnalysis analyseStaticRecord(const RawLogFile& file,
                                         const StaticRecordOptions& options) {
    StaticRecordAnalysis a;
    a.path = file.path;
    a.curve = options.curve;
    a.minDwell = options.minDwell;
    a.maxDwell = options.maxDwell;
    const core::RawSamples& s = file.log.samples;
    const std::vector<double>& source = sourceOf(s, options.curve);

    // °/h for the gyro (logged in rad/s), mg for the accelerometers (g0).
    const double scale = a.gyro() ? 1.0 / core::units::kDegreePerHour : 1000.0;
    a.values.resize(source.size());
    std::transform(source.begin(), source.end(), a.values.begin(),
                   [scale](double v) { return v * scale; });

    if (const auto bad = core::firstNonUniformStep(s.time, options.allan.stepTolerance)) {
        throw InputError(file.path, file.lineOf(*bad),
                         "TIME steps by " + formatFixed(s.time[*bad] - s.time[*bad - 1], 4) +
                             " s, off the record's step: the Allan deviation needs a record "
                             "without gaps");
    }
    auto curve = core::allanDeviation(s.time, a.values, options.allan);
    if (!curve)
        throw InputError(file.path, std::string(toString(options.curve)) + ": " + curve.error());
    a.allan = std::move(curve).value();
    a.coefficients = core::readNoiseCoefficients(a.allan);
    a.advice = core::adviseDwell(a.allan, options.minDwell, options.maxDwell, options.positions);
    return a;
}

}  // namespace apsida::io
