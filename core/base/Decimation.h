#pragma once
// Min/max decimation of a sampled curve for display: a 6-hour 100 Hz log has 2.16 M samples and a
// chart is a thousand pixels wide. Per time bucket the smallest and the largest sample are kept, in
// time order, so every spike and every step still shows at any zoom.

#include <cstddef>
#include <span>
#include <vector>

namespace apsida::core {

struct DecimatedSeries {
    std::vector<double> time;   ///< [s], non-decreasing
    std::vector<double> value;  ///< same unit as the input
};

/// Splits [time.front(), time.back()] into `buckets` equal time buckets and keeps, per bucket, the
/// samples holding its minimum and its maximum (one point when they coincide, none when the bucket
/// has no finite sample). NaN values are skipped; time must be non-decreasing. At most
/// 2 × buckets points; the input is returned unchanged when it is already that short.
DecimatedSeries decimateMinMax(std::span<const double> time, std::span<const double> values,
                               std::size_t buckets);

}  // namespace apsida::core
