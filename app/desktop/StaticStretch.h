#pragma once
// Whether a record is static, as the Allan deviation needs it (the probe standing still, the frame
// not turned): how far the depth moved and how many times the frame turned, and the longest
// stretch of it that is static (depth within ±depthBand of its start, the frame within
// ±frameBand of its start), which the Allan tool offers instead. Pure: samples in, numbers out.

#include <cstddef>

#include "core/base/RawLog.h"

namespace apsida::app {

struct StaticCheck {
    bool isStatic = true;
    double depthMove = 0.0;          ///< largest minus smallest depth [m]
    std::size_t frameTurns = 0;      ///< times the frame left a steady angle by more than the band
    std::size_t begin = 0, end = 0;  ///< the longest static stretch, samples [begin, end)
    [[nodiscard]] double seconds(const core::RawSamples& s) const {
        return end > begin ? s.time[end - 1] - s.time[begin] : 0.0;
    }
};

/// depthBand [m], frameBand [rad].
StaticCheck checkStatic(const core::RawSamples& samples, double depthBand = 0.1,
                        double frameBand = 0.035);

}  // namespace apsida::app
