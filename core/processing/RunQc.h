#pragma once
// QC values of a run beyond the stations' own (those are in StationReport: Earth-rate check,
// residuals, gravity): the temperature along each pass and the consistency of the cable depth.

#include <vector>

#include "core/base/Message.h"
#include "core/base/RawLog.h"
#include "core/segmentation/Segmentation.h"

namespace apsida::core {

struct RunQcSettings {
    /// Temperature going against the pass (cooling while running in, beyond this) is flagged [°C].
    double temperatureReversal = 0.5;
    /// A depth step larger than this plus the step the speed explains is a spike [m].
    double depthSpike = 1.0;
    /// A pass reversing its direction by more than this is flagged [m].
    double depthReversal = 0.2;
};

struct RunQc {
    std::size_t depthSpikes = 0;
    std::size_t nullSamples = 0;  ///< samples with any required curve NULL
    Messages flags;               ///< DepthJump, DepthReversal, TemperatureReversal, DepthSpikes
};

/// Checks each moving span of the segmentation and the log as a whole.
RunQc checkRun(const RawSamples& samples, const Segmentation& segmentation,
               const RunQcSettings& settings = {});

}  // namespace apsida::core
