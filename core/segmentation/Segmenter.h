#pragma once
// Finds stations and spans in a raw log from the data alone (shared/spec/raw-log.md "What counts
// as a station"). A stateful pass over the samples, kept apart from the station mathematics.

#include "core/base/RawLog.h"
#include "core/base/Result.h"
#include "core/segmentation/Segmentation.h"

namespace apsida::core {

/// Segments the samples. O(n) time; memory beyond the result: one byte per sample.
/// Fails only when the settings are unusable.
Result<Segmentation> segmentRawLog(const RawSamples& samples,
                                   const SegmentationSettings& settings = {});

}  // namespace apsida::core
