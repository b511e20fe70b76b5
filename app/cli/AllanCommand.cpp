#include "AllanCommand.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <vector>

#include "core/AllanDeviation.h"
#include "core/Units.h"
#include "io/InputError.h"
#include "io/RawLogReader.h"

namespace apsida::cli {

namespace {

std::string upper(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
    return s;
}

std::string fixed(double v, int decimals) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

}  // namespace

int runAllan(const AllanCommandOptions& options, std::ostream& out, std::ostream& log) {
    const std::string curveName = upper(options.curve);
    const io::RawLogFile file = io::readRawLog(options.logPath);
    const core::RawSamples& s = file.log.samples;
    const bool gyro = curveName == "GYRO";
    const std::vector<double>* source = nullptr;
    if (gyro)
        source = &s.gyroRate;
    else if (curveName == "ACCX")
        source = &s.accelX;
    else if (curveName == "ACCY")
        source = &s.accelY;
    else if (curveName == "ACCZ")
        source = &s.accelZ;
    else
        throw io::InputError("--curve", "'" + options.curve + "' is not GYRO, ACCX, ACCY or ACCZ");

    // °/h for the gyro (logged in rad/s), mg for the accelerometers (g0).
    const double scale = gyro ? 1.0 / core::units::kDegreePerHour : 1000.0;
    std::vector<double> values(source->size());
    std::transform(source->begin(), source->end(), values.begin(),
                   [scale](double v) { return v * scale; });

    core::AllanOptions allanOptions;
    if (const auto bad = core::firstNonUniformStep(s.time, allanOptions.stepTolerance)) {
        throw io::InputError(file.path, file.lineOf(*bad),
                             "TIME steps by " + fixed(s.time[*bad] - s.time[*bad - 1], 4) +
                                 " s, off the record's step: the Allan deviation needs a record "
                                 "without gaps");
    }
    const auto curve = core::allanDeviation(s.time, values, allanOptions);
    if (!curve)
        throw io::InputError(file.path, curveName + ": " + curve.error());
    if (curve->interpolated > 0) {
        log << "allan: " << curve->interpolated << " missing " << curveName
            << " samples interpolated linearly\n";
    }
    const core::NoiseCoefficients c = core::readNoiseCoefficients(*curve);
    const core::DwellAdvice advice =
        core::adviseDwell(*curve, options.minDwell, options.maxDwell, 5);

    const std::string unit = gyro ? "degph" : "mg";
    out << "tau_s,adev_" << unit << '\n';
    for (const core::AllanPoint& p : curve->points)
        out << fixed(p.tau, 4) << ',' << fixed(p.deviation, 6) << '\n';
    // σ[unit]·√τ[s] → σ·√τ[h]: divide by √3600 = 60.
    const double randomWalk = c.whiteNoise / std::sqrt(core::units::kHour);
    out << (gyro ? "angle_random_walk_degpsqrth," : "velocity_random_walk_mgsqrth,")
        << fixed(randomWalk, 6) << '\n';
    out << "bias_instability_" << unit << ',' << fixed(c.biasInstability, 6) << '\n';
    out << "dwell_s," << fixed(advice.dwell, 1) << '\n';
    out << "position_sigma_" << unit << ',' << fixed(advice.positionSigma, 6) << '\n';

    if (c.whitePoints == 0)
        log << "allan: no -1/2 slope region; the random walk is read at the first point\n";
    if (c.minimumAtEnd)
        log << "allan: the deviation still falls at the longest trusted tau ("
            << fixed(c.tauAtMinimum, 1) << " s): the bias instability is an upper bound; record "
            << "longer\n";
    if (advice.clamped)
        log << "allan: the minimum lies at " << fixed(c.tauAtMinimum, 1)
            << " s; the dwell is held to " << fixed(options.minDwell, 0) << "..."
            << fixed(options.maxDwell, 0) << " s\n";
    log << "allan: " << curve->samples << " samples at " << fixed(1.0 / curve->samplePeriod, 3)
        << " Hz; a 5-position station at the advised dwell takes " << fixed(advice.stationTime, 0)
        << " s plus the turns\n";
    return 0;
}

}  // namespace apsida::cli
