#pragma once
// Locale-independent number parsing for every reader (fast_float: no locale, no allocation).

#include <optional>
#include <string_view>

namespace apsida::io {

/// The whole of text (surrounding blanks allowed) as a finite or infinite double, or nothing.
/// Accepts a decimal point only (comma decimal marks are a reader's option, not a default) and
/// never returns NaN: "nan" is refused like any other text.
std::optional<double> parseDouble(std::string_view text);

}  // namespace apsida::io
