#pragma once
// `apsida-cli allan LOG.las [--curve GYRO|ACCX|ACCY|ACCZ] [--min-dwell S] [--max-dwell S]`
// (shared/spec/cli.md): the overlapping Allan deviation of a static record
// (core/sensor/AllanDeviation.h) and what is read off it. Standard output, for GYRO:
//
//   tau_s,adev_degph                      one row per τ (octave-spaced, 4 per octave), 4 and 6
//   0.1000,0.948700                       decimals
//   ...
//   angle_random_walk_degpsqrth,<N>       σ[°/h]·√(τ[h]) on the −1/2 slope [°/√h]
//   bias_instability_degph,<B>            min σ / 0.664 [°/h]
//   dwell_s,<τ>                           the advised dwell per position: τ of the minimum,
//                                         clamped to [--min-dwell, --max-dwell] (10…600 s)
//   position_sigma_degph,<σ>              σ of one position mean over that dwell, σ_A(τ)
//
// For an accelerometer curve the unit is mg: adev_mg, velocity_random_walk_mgsqrth (σ[mg]·√τ[h]),
// bias_instability_mg, dwell_s, position_sigma_mg. Notes (interpolated samples, no −1/2 region, a
// minimum at the end of the curve) go to standard error. Bad input (an unreadable log, gaps in
// time, more than 2 % missing samples) is an io::InputError "FILE:LINE: what". The computation is
// io::analyseStaticRecord, the same the desktop's Tools ▸ Allan deviation runs.

#include <iosfwd>
#include <optional>
#include <string>

#include "core/sensor/ToolModel.h"

namespace apsida::cli {

struct AllanCommandOptions {
    std::string logPath;
    std::string curve = "GYRO";  ///< GYRO, ACCX, ACCY or ACCZ (any case)
    double minDwell = 10.0;      ///< [s]
    double maxDwell = 600.0;     ///< [s]
    /// `--save-tool FILE.json` (GYRO only): the tool model `base` with the gyro's angle random walk
    /// and bias instability of this record, as conventions §8 converts it (the Gauss–Markov
    /// σ = B / 0.62 at τ = τ_A / 1.9, τ_A the τ of the minimum), written for `plan --tool`,
    /// `process --tool` and `uncertainty --tool`.
    std::string saveToolPath;
    /// `--name NAME`: the saved tool model's name; empty: the record's file name without its
    /// extension (a measured tool is named after its record, never after the data sheet it
    /// started from).
    std::string saveToolName;
    core::ToolModel base;  ///< `--tool FILE.json`, or the data sheet
};

/// The tool model `base` with the gyro's ARW N [°/√h], and the Gauss–Markov bias instability of
/// an Allan bias instability B [°/h] read at τ_A [s] (conventions §8).
core::ToolModel toolFromAllan(core::ToolModel base, double arwDegPerSqrtHour,
                              double biasInstabilityDegph, double tauAtMinimum);

/// Prints the curve and the coefficients to out, notes to log; returns the process exit code.
int runAllan(const AllanCommandOptions& options, std::ostream& out, std::ostream& log);

}  // namespace apsida::cli
