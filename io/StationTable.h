#pragma once
// stations.csv of shared/spec/cli.md: one row per station in time order, rejected ones included,
// the required columns in their order and more after them.

#include <span>
#include <string>

#include "core/processing/PointSurvey.h"

namespace apsida::io {

/// The header and rows. whipstockOffset is the log's FOFS [rad] (whipstock face = housing-mark
/// toolface + FOFS, clockwise).
std::string stationsCsv(std::span<const core::StationReport> stations, double whipstockOffset);

}  // namespace apsida::io
