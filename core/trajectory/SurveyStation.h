#pragma once
// A survey point as the trajectory takes it (MD, inclination, true azimuth) and where it came from.

namespace apsida::core {

struct SurveyStation {
    double measuredDepth = 0.0;  ///< [m]
    double inclination = 0.0;    ///< θ [rad]
    double azimuth = 0.0;        ///< true azimuth [rad]
};

/// Where a survey point came from: a multi-position station or a continuous span.
enum class SurveySource { Station, Continuous };

}  // namespace apsida::core
