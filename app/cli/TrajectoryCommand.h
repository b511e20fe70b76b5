#pragma once
// `apsida-cli trajectory SURVEY.csv [--out FILE.csv] [--tie-on MD,TVD,N,E]` (shared/spec/cli.md),
// and the parsing of a --tie-on value shared with `process`.

#include <iosfwd>
#include <optional>
#include <string>

#include "core/base/RawLog.h"

namespace apsida::cli {

/// Parses "MD,TVD,N,E[,INC,AZ]" (metres, degrees); throws io::InputError naming the option.
core::TieOn parseTieOn(const std::string& text);

/// Prints the table (or writes it atomically to outPath); returns the exit code.
int runTrajectory(const std::string& surveyPath, const std::string& outPath,
                  const std::optional<core::TieOn>& tieOn, std::ostream& out, std::ostream& err);

}  // namespace apsida::cli
