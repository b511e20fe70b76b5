#pragma once
// Zero-phase smoothing of sampled signals for the continuous survey (conventions §6: filter the
// angles per sample, never the turning components), and small helpers on sample series.

#include <cstddef>
#include <span>
#include <vector>

namespace apsida::core {

/// Centred moving average over `window` samples (made odd), applied twice: a triangular kernel
/// of 2·window − 1 samples, zero phase. At the ends the window shrinks to the samples there.
std::vector<double> smoothZeroPhase(std::span<const double> values, std::size_t window);
/// The same, in place (no second copy of the series); `scratch` (a ring of window / 2 + 1) may be
/// kept from one call to the next.
void smoothZeroPhaseInPlace(std::vector<double>& values, std::size_t window);
void smoothZeroPhaseInPlace(std::vector<double>& values, std::size_t window,
                            std::vector<double>& scratch);

/// Replaces NaNs by linear interpolation between the nearest finite neighbours (the nearest
/// finite value at either end). Returns the number replaced; all NaN leaves them NaN.
std::size_t fillGaps(std::vector<double>& values);

/// Removes 2π jumps so that consecutive values differ by less than π.
void unwrapAngles(std::vector<double>& radians);

}  // namespace apsida::core
