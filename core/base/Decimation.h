#pragma once
// Min/max decimation of a sampled curve for display: a 6-hour 100 Hz log has 2.16 M samples and a
// chart is a thousand pixels wide. Per time bucket the smallest and the largest sample are kept, in
// time order, so every spike and every step still shows at any zoom.

#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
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

/// The first index of the smallest and of the largest non-NaN value of any range of one curve, in
/// O(block + log n): each block's extremes (kBlock samples) and a pyramid of pairs of blocks over
/// them, built once (about n / 2 bytes). The values are not copied: they must outlive the index
/// and stay unchanged.
class MinMaxIndex {
  public:
    static constexpr std::size_t kBlock = 32;
    static constexpr std::size_t npos = static_cast<std::size_t>(-1);

    MinMaxIndex() = default;
    explicit MinMaxIndex(std::span<const double> values);

    /// In [begin, end): the first index holding the minimum and the first holding the maximum (as
    /// a scan in order with strict comparisons finds them); npos for both when all are NaN.
    [[nodiscard]] std::pair<std::size_t, std::size_t> extremes(std::size_t begin,
                                                               std::size_t end) const;
    [[nodiscard]] std::span<const double> values() const { return values_; }

  private:
    std::span<const double> values_;
    // Level 0: one entry per block; level k + 1: one per pair of level k's (the last may stand
    // alone). Indices into values_, UINT32_MAX where the node holds only NaN. Empty (a plain scan)
    // for a curve of 2^32 samples or more.
    std::vector<std::vector<std::uint32_t>> lo_, hi_;
};

/// The same points as decimateMinMax(time[begin, end), values[begin, end), buckets), bit for bit,
/// from the index of the values (each bucket's samples found by bisection of the time, their
/// extremes from the index): a view re-decimates a 6-hour log for every frame of a pan.
DecimatedSeries decimateMinMax(std::span<const double> time, const MinMaxIndex& index,
                               std::size_t begin, std::size_t end, std::size_t buckets);

/// The samples of each bucket of that decimation, as runs: bucket run k is [starts[k],
/// starts[k + 1]), the last one ending at `end` (a bucket without samples has no run). Empty
/// when the range is kept whole (at most 2 × buckets samples) or there are no buckets. Curves
/// on one time axis share them.
std::vector<std::size_t> bucketStarts(std::span<const double> time, std::size_t begin,
                                      std::size_t end, std::size_t buckets);
/// The decimation of the runs that bucketStarts gave (non-empty), from a curve's index.
DecimatedSeries decimateRuns(std::span<const double> time, const MinMaxIndex& index,
                             std::span<const std::size_t> starts, std::size_t end);

}  // namespace apsida::core
