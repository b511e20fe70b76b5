#pragma once
// The messages panel's list for a run (views::MessagesModel shows it): every warning of the reader
// (its line, and the time of the sample on that line or the next), the run's QC, each station's
// and each continuous span's flags with their times. The one place that knows the shape of the
// warnings: a structured warning (a kind code, the sample's time) changes only this file.

#include <cstddef>
#include <optional>
#include <vector>

#include "io/RawLogFile.h"
#include "run/Run.h"
#include "views/MessagesModel.h"

namespace apsida::app {

std::vector<views::RunMessage> runMessages(const run::Run& run);

/// The first sample read from `line` or after it (samples are in line order), none when the line
/// lies after the last sample or is 0.
std::optional<std::size_t> sampleAtLine(const io::RawLogFile& log, std::size_t line);

}  // namespace apsida::app
