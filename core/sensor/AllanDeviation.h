#pragma once
// Sensor characterisation of a static record (IEEE Std 952-1997, annex C): the overlapping Allan
// deviation at octave-spaced τ, the angle random walk and the bias instability read off it, and a
// dwell-time advisor for the frame positions of a station.
//
// Units: τ in seconds; the deviation in the unit of the series (the CLI passes °/h for the gyro).
// The white-noise coefficient N is σ(τ)·√τ in the −1/2 region [unit·√s]; for a gyro in °/h the
// angle random walk in °/√h is N/60 (σ[°/h]·√(τ[h])).
//
// Missing samples (NaN): up to AllanOptions::maxMissingFraction of them (default 2 %) are filled by
// linear interpolation between their neighbours (held at the ends) and counted; more is refused.

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "core/base/Result.h"

namespace apsida::core {

struct AllanOptions {
    int pointsPerOctave = 4;                ///< τ grid: m = round(2^(k/pointsPerOctave)), unique
    double maxClusterFraction = 1.0 / 9.0;  ///< largest m as a fraction of the samples
    double maxMissingFraction = 0.02;       ///< NaN samples interpolated up to this share
    double stepTolerance =
        0.1;  ///< a time step off the median step by more than this share: refused
};

struct AllanPoint {
    double tau = 0.0;         ///< averaging time m·τ0 [s]
    double deviation = 0.0;   ///< overlapping Allan deviation [unit of the series]
    std::size_t cluster = 0;  ///< m, samples per average
    std::size_t terms = 0;    ///< N − 2m + 1 overlapping differences
};

struct AllanCurve {
    std::vector<AllanPoint> points;  ///< increasing τ
    double samplePeriod = 0.0;       ///< τ0 [s]
    std::size_t samples = 0;
    std::size_t interpolated = 0;  ///< NaN samples filled by interpolation
};

/// The first sample whose time step differs from the median step by more than tolerance·mean, or
/// none when the stamps are uniform (time must be increasing; at least two samples).
std::optional<std::size_t> firstNonUniformStep(std::span<const double> time, double tolerance);

/// The overlapping Allan deviation of values sampled every samplePeriod seconds: O(N) per τ via
/// cumulative sums. Needs at least 18 samples.
Result<AllanCurve> allanDeviation(std::span<const double> values, double samplePeriod,
                                  const AllanOptions& options = {});

/// The same with the period from the time stamps (the mean step, refused when a step is off the
/// median by more than stepTolerance).
Result<AllanCurve> allanDeviation(std::span<const double> time, std::span<const double> values,
                                  const AllanOptions& options = {});

/// The deviation at tau, interpolated log-log between the curve's points (clamped at its ends).
double deviationAt(const AllanCurve& curve, double tau);

/// IEEE Std 952: the flicker floor of the Allan deviation is √(2 ln 2 / π) B ≈ 0.664 B.
inline constexpr double kFlickerFloorFactor = 0.66435284;

struct NoiseCoefficients {
    /// N = σ(τ)·√τ [unit·√s], fitted on the points whose local log-log slope is −1/2 ± 0.1
    /// (below the minimum), weighted by their number of averages.
    double whiteNoise = 0.0;
    std::size_t whitePoints = 0;  ///< points used; 0: no −1/2 region, N read at the first point
    double whiteTauFirst = 0.0;   ///< τ of the first point used (the first point's when none) [s]
    double whiteTauLast = 0.0;    ///< τ of the last point used (likewise) [s]
    double minimumDeviation = 0.0;  ///< min σ(τ) over the trusted points [unit]
    double tauAtMinimum = 0.0;      ///< [s]
    /// The minimum is the last point searched: the curve still falls, B is only an upper bound.
    bool minimumAtEnd = false;
    double biasInstability = 0.0;  ///< B = min σ / 0.664 [unit]
};

/// The minimum is sought among the points with at least minAverages non-overlapping averages
/// (samples/m ≥ minAverages): beyond, the estimate scatters by ≳ 10 % and its dips would bias B
/// low (24 h at 10 Hz: τ ≤ 1730 s).
inline constexpr double kMinAveragesForMinimum = 50.0;

NoiseCoefficients readNoiseCoefficients(const AllanCurve& curve,
                                        double minAverages = kMinAveragesForMinimum);

/// The dwell per frame position that minimises the noise of a position mean: the τ of the Allan
/// minimum, clamped to [minDwell, maxDwell]. A position mean over τ then has σ ≈ σ_A(τ) (the
/// Allan deviation is the scatter of successive τ-means over √2), so positionSigma = σ_A(dwell).
struct DwellAdvice {
    double dwell = 0.0;          ///< [s]
    double positionSigma = 0.0;  ///< σ of one position mean [unit]
    double stationTime = 0.0;    ///< positions × dwell [s], turns excluded
    bool clamped = false;        ///< the minimum lay outside [minDwell, maxDwell]
};

DwellAdvice adviseDwell(const AllanCurve& curve, double minDwell = 10.0, double maxDwell = 600.0,
                        int positions = 5, double minAverages = kMinAveragesForMinimum);

}  // namespace apsida::core
