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
/// smoothZeroPhaseInPlace's, so bit for bit its values. A series of `n` values; `window` as
/// smoothZeroPhaseInPlace takes it (< 2: the values as they are, else made odd).
class MovingAverageStream {
  public:
    MovingAverageStream(std::size_t n, std::size_t window)
        : n_(n),
          half_((window | 1U) / 2),
          identity_(window < 2),
          inverse_(1.0L / static_cast<long double>(window | 1U)) {}

    /// Produces the outputs whose inputs are among the first `available`: `in(j)` returns input
    /// j (the caller keeps inputs from i − half − 1 on, i the next output, where it can find
    /// them), `out(i, value)` takes output i. Returns the number of outputs produced so far.
    template <class In, class Out>
    std::size_t advance(std::size_t available, In&& in, Out&& out) {
        available = available < n_ ? available : n_;
        if (identity_) {
            for (; done_ < available; ++done_)
                out(done_, in(done_));
            return done_;
        }
        if (!started_) {
            const std::size_t first = n_ < half_ + 1 ? n_ : half_ + 1;
            if (available < first)
                return done_;
            for (std::size_t j = 0; j < first; ++j)
                sum_ += static_cast<long double>(in(j));
            started_ = true;
        }
        // Locals, so that the sum stays in a register (an 80-bit store and load per sample
        // otherwise: as dear as the rest of the pass).
        const std::size_t n = n_, half = half_, window = 2 * half_ + 1;
        const long double inverse = inverse_;
        long double sum = sum_;
        std::size_t i = done_;
        for (; i < n; ++i) {
            if (i > 0) {
                if (i + half < n) {
                    if (i + half >= available)
                        break;
                    sum += static_cast<long double>(in(i + half));
                }
                if (i > half)
                    sum -= static_cast<long double>(in(i - half - 1));
            }
            const std::size_t lo = i >= half ? i - half : 0;
            const std::size_t hi = n < i + half + 1 ? n : i + half + 1;
            out(i,
                static_cast<double>(hi - lo == window ? sum * inverse
                                                      : sum / static_cast<long double>(hi - lo)));
        }
        sum_ = sum;
        done_ = i;
        return done_;
    }
    std::size_t produced() const { return done_; }
    /// How far behind its newest input an output lies (the window's half).
    std::size_t lag() const { return identity_ ? 0 : half_; }

  private:
    std::size_t n_, half_;
    bool identity_;
    long double inverse_;
    long double sum_ = 0.0L;
    bool started_ = false;
    std::size_t done_ = 0;
};

/// Replaces NaNs by linear interpolation between the nearest finite neighbours (the nearest
/// finite value at either end). Returns the number replaced; all NaN leaves them NaN.
std::size_t fillGaps(std::vector<double>& values);

/// Removes 2π jumps so that consecutive values differ by less than π.
void unwrapAngles(std::vector<double>& radians);

}  // namespace apsida::core
