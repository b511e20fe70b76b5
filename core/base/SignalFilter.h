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

/// One pass of smoothZeroPhase's moving average computed as its input arrives, for a pipeline
/// that never holds a whole series (issue 17: the solver's series of a span's length cost more in
/// first-touch page faults than in arithmetic): the same long double sums in the same order as
/// smoothZeroPhaseInPlace's, so bit for bit its values. `K` series of `n` values each, advanced
/// together (their sums are independent chains, which the processor overlaps); `window` as
/// smoothZeroPhaseInPlace takes it (< 2: the values as they are, else made odd).
template <std::size_t K>
class MovingAverageStreams {
  public:
    MovingAverageStreams(std::size_t n, std::size_t window)
        : n_(n),
          half_((window | 1U) / 2),
          identity_(window < 2),
          inverse_(1.0L / static_cast<long double>(window | 1U)) {}

    /// Produces the outputs whose inputs are among the first `available`: `in(c, j)` returns input
    /// j of series c (the caller keeps inputs from i − half − 1 on, i the next output, where it
    /// can find them), `out(c, i, value)` takes output i of series c. Returns the number of
    /// outputs produced so far (of each series).
    template <class In, class Out>
    std::size_t advance(std::size_t available, In&& in, Out&& out) {
        available = available < n_ ? available : n_;
        if (identity_) {
            for (; done_ < available; ++done_)
                for (std::size_t c = 0; c < K; ++c)
                    out(c, done_, in(c, done_));
            return done_;
        }
        if (!started_) {
            const std::size_t first = n_ < half_ + 1 ? n_ : half_ + 1;
            if (available < first)
                return done_;
            for (std::size_t c = 0; c < K; ++c)
                for (std::size_t j = 0; j < first; ++j)
                    sum_[c] += static_cast<long double>(in(c, j));
            started_ = true;
        }
        // Locals, so that the sums stay in registers (an 80-bit store and load per sample
        // otherwise: as dear as the rest of the pass).
        const std::size_t n = n_, half = half_, window = 2 * half_ + 1;
        const long double inverse = inverse_;
        long double sum[K];
        for (std::size_t c = 0; c < K; ++c)
            sum[c] = sum_[c];
        std::size_t i = done_;
        for (; i < n; ++i) {
            if (i > 0) {
                if (i + half < n) {
                    if (i + half >= available)
                        break;
                    for (std::size_t c = 0; c < K; ++c)
                        sum[c] += static_cast<long double>(in(c, i + half));
                }
                if (i > half)
                    for (std::size_t c = 0; c < K; ++c)
                        sum[c] -= static_cast<long double>(in(c, i - half - 1));
            }
            const std::size_t lo = i >= half ? i - half : 0;
            const std::size_t hi = n < i + half + 1 ? n : i + half + 1;
            for (std::size_t c = 0; c < K; ++c)
                out(c, i,
                    static_cast<double>(hi - lo == window
                                            ? sum[c] * inverse
                                            : sum[c] / static_cast<long double>(hi - lo)));
        }
        for (std::size_t c = 0; c < K; ++c)
            sum_[c] = sum[c];
        done_ = i;
        return done_;
    }
    std::size_t produced() const { return done_; }

  private:
    std::size_t n_, half_;
    bool identity_;
    long double inverse_;
    long double sum_[K] = {};
    bool started_ = false;
    std::size_t done_ = 0;
};

/// One series: `in(j)`, `out(i, value)`.
class MovingAverageStream {
  public:
    MovingAverageStream(std::size_t n, std::size_t window) : streams_(n, window) {}
    template <class In, class Out>
    std::size_t advance(std::size_t available, In&& in, Out&& out) {
        return streams_.advance(
            available, [&](std::size_t, std::size_t j) { return in(j); },
            [&](std::size_t, std::size_t i, double v) { out(i, v); });
    }
    std::size_t produced() const { return streams_.produced(); }

  private:
    MovingAverageStreams<1> streams_;
};

/// Replaces NaNs by linear interpolation between the nearest finite neighbours (the nearest
/// finite value at either end). Returns the number replaced; all NaN leaves them NaN.
std::size_t fillGaps(std::vector<double>& values);

/// Removes 2π jumps so that consecutive values differ by less than π.
void unwrapAngles(std::vector<double>& radians);

}  // namespace apsida::core
