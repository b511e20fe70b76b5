#include "core/processing/RunQc.h"

#include <cmath>

namespace apsida::core {

RunQc checkRun(const RawSamples& s, const Segmentation& seg, const RunQcSettings& cfg) {
    RunQc qc;
    const std::size_t n = s.size();
    for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(s.depth[i]) || !std::isfinite(s.gyroRate[i]) ||
            !std::isfinite(s.accelX[i]) || !std::isfinite(s.accelY[i]) ||
            !std::isfinite(s.accelZ[i]) || !std::isfinite(s.frameAngle[i]))
            ++qc.nullSamples;
    }
    for (const SampleSpan& span : seg.moving) {
        if (span.end <= span.begin + 1)
            continue;
        const double direction = span.endDepth >= span.startDepth ? 1.0 : -1.0;
        const double duration = span.endTime - span.startTime;
        const double speed =
            duration > 0.0 ? std::abs(span.endDepth - span.startDepth) / duration : 0.0;
        double extreme = span.startDepth;  // deepest (in-run) or shallowest (out-run) so far
        double worstReversal = 0.0, atDepth = 0.0;
        double worstJump = 0.0, jumpAt = 0.0;
        std::size_t prev = span.begin;  // the last finite sample that was not a spike
        for (std::size_t i = span.begin + 1; i < span.end; ++i) {
            const double d = s.depth[i];
            if (!std::isfinite(d))
                continue;
            const double limit = cfg.depthSpike + 2.0 * speed * (s.time[i] - s.time[prev]);
            // A spike: one sample off from both neighbours, to the same side.
            if (i + 1 < span.end && std::isfinite(s.depth[i + 1])) {
                const double a = d - s.depth[prev], b = d - s.depth[i + 1];
                if (std::abs(a) > limit && std::abs(b) > limit && a * b > 0.0) {
                    ++qc.depthSpikes;
                    continue;
                }
            }
            if (std::abs(d - s.depth[prev]) > limit && std::abs(d - s.depth[prev]) > worstJump) {
                worstJump = std::abs(d - s.depth[prev]);
                jumpAt = d;
            }
            prev = i;
            extreme = direction > 0 ? std::max(extreme, d) : std::min(extreme, d);
            const double back = direction * (extreme - d);
            if (back > worstReversal) {
                worstReversal = back;
                atDepth = d;
            }
        }
        if (worstJump > 0.0)
            qc.flags.push_back({MessageKind::DepthJump, {worstJump, jumpAt, span.startDepth}});
        if (worstReversal > cfg.depthReversal)
            qc.flags.push_back(
                {MessageKind::DepthReversal, {span.startDepth, worstReversal, atDepth}});
        if (!s.temperature.empty() && std::abs(span.endDepth - span.startDepth) > 10.0) {
            // Smoothed over 10 s: the probe warms going in and cools coming out.
            const std::size_t window = std::max<std::size_t>(
                1, static_cast<std::size_t>(10.0 / std::max(1e-9, duration) *
                                            static_cast<double>(span.end - span.begin)));
            double sum = 0.0;
            std::size_t count = 0;
            bool started = false;
            double best = 0.0, worst = 0.0;
            for (std::size_t i = span.begin; i < span.end; ++i) {
                if (!std::isfinite(s.temperature[i]))
                    continue;
                sum += s.temperature[i];
                if (++count < window)
                    continue;
                const double mean = sum / static_cast<double>(count);
                sum = 0.0;
                count = 0;
                if (!started) {
                    started = true;
                    best = mean;
                }
                best = direction > 0 ? std::max(best, mean) : std::min(best, mean);
                worst = std::max(worst, direction * (best - mean));
            }
            if (worst > cfg.temperatureReversal)
                qc.flags.push_back(
                    {MessageKind::TemperatureReversal, {span.startDepth, span.endDepth, worst}});
        }
    }
    if (qc.depthSpikes > 0)
        qc.flags.push_back({MessageKind::DepthSpikes, {static_cast<double>(qc.depthSpikes)}});
    return qc;
}

}  // namespace apsida::core
