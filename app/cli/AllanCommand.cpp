#include "AllanCommand.h"

#include <cstdio>
#include <filesystem>
#include <ostream>
#include <string>

#include "core/base/Units.h"
#include "io/CsvFormat.h"
#include "io/InputError.h"
#include "io/StaticRecordAnalysis.h"
#include "io/ToolModelFile.h"

namespace apsida::cli {

using io::formatFixed;

core::ToolModel toolFromAllan(core::ToolModel base, double arwDegPerSqrtHour,
                              double biasInstabilityDegph, double tauAtMinimum) {
    base.gyro.angleRandomWalk = arwDegPerSqrtHour * core::units::kDegree / 60.0;
    base.gyro.instabilitySigma = core::units::degphToRadps(biasInstabilityDegph / 0.62);
    base.gyro.instabilityTime = tauAtMinimum / 1.9;
    return base;
}

int runAllan(const AllanCommandOptions& options, std::ostream& out, std::ostream& log) {
    const auto curveName = io::staticCurveFromString(options.curve);
    if (!curveName)
        throw io::InputError("--curve", "'" + options.curve + "' is not GYRO, ACCX, ACCY or ACCZ");
    if (!options.saveToolPath.empty() && *curveName != io::StaticCurve::Gyro)
        throw io::InputError("--save-tool", "a tool model is saved from the GYRO curve only");
    io::StaticRecordOptions recordOptions;
    recordOptions.curve = *curveName;
    recordOptions.minDwell = options.minDwell;
    recordOptions.maxDwell = options.maxDwell;
    const io::StaticRecordAnalysis a = io::analyseStaticRecord(options.logPath, recordOptions);
    const std::string name(io::toString(a.curve));
    const core::AllanCurve& curve = a.allan;
    const core::NoiseCoefficients& c = a.coefficients;
    const core::DwellAdvice& advice = a.advice;
    if (curve.interpolated > 0) {
        log << "allan: " << curve.interpolated << " missing " << name
            << " samples interpolated linearly\n";
    }

    const std::string unit(a.unitToken());
    out << "tau_s,adev_" << unit << '\n';
    for (const core::AllanPoint& p : curve.points)
        out << formatFixed(p.tau, 4) << ',' << formatFixed(p.deviation, 6) << '\n';
    out << (a.gyro() ? "angle_random_walk_degpsqrth," : "velocity_random_walk_mgsqrth,")
        << formatFixed(a.randomWalk(), 6) << '\n';
    out << "bias_instability_" << unit << ',' << formatFixed(c.biasInstability, 6) << '\n';
    out << "dwell_s," << formatFixed(advice.dwell, 1) << '\n';
    out << "position_sigma_" << unit << ',' << formatFixed(advice.positionSigma, 6) << '\n';

    if (c.whitePoints == 0)
        log << "allan: no -1/2 slope region; the random walk is read at the first point\n";
    if (c.minimumAtEnd)
        log << "allan: the deviation still falls at the longest trusted tau ("
            << formatFixed(c.tauAtMinimum, 1)
            << " s): the bias instability is an upper bound; record "
            << "longer\n";
    if (advice.clamped)
        log << "allan: the minimum lies at " << formatFixed(c.tauAtMinimum, 1)
            << " s; the dwell is held to " << formatFixed(options.minDwell, 0) << "..."
            << formatFixed(options.maxDwell, 0) << " s\n";
    if (!options.saveToolPath.empty()) {
        core::ToolModel tool =
            toolFromAllan(options.base, a.randomWalk(), c.biasInstability, c.tauAtMinimum);
        tool.name = options.saveToolName.empty()
                        ? std::filesystem::path(options.logPath).stem().string()
                        : options.saveToolName;
        io::writeToolModel(options.saveToolPath, tool);
        log << "allan: tool model " << tool.name << " written to " << options.saveToolPath
            << ": ARW " << formatFixed(a.randomWalk(), 6) << " deg/sqrt(h), Gauss-Markov sigma "
            << formatFixed(c.biasInstability / 0.62, 6) << " deg/h (B / 0.62) at tau "
            << formatFixed(c.tauAtMinimum / 1.9, 1) << " s (tau_A / 1.9)\n";
    }
    log << "allan: " << curve.samples << " samples at " << formatFixed(1.0 / curve.samplePeriod, 3)
        << " Hz; a 5-position station at the advised dwell takes "
        << formatFixed(advice.stationTime, 0) << " s plus the turns\n";
    return 0;
}

}  // namespace apsida::cli
