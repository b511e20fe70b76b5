#pragma once
// Number and field formatting for CSV output: fixed decimals, independent of the C locale,
// "-0.0000" written as "0.0000", an empty field for "not defined here" (never zero), and fields
// quoted per RFC 4180 where they hold a separator, a quote or a line break. Angles, radians inside,
// become degree text through formatDegrees only.

#include <optional>
#include <string>
#include <string_view>

namespace apsida::io {

std::string formatFixed(double value, int decimals = 4);
std::string formatFixed(const std::optional<double>& value, int decimals = 4);

/// An angle [rad] as degrees with formatFixed's rules (fixed decimals, no locale, "-0.0000" as
/// "0.0000", empty when not finite or not given). No wrapping: wrap first where the text must lie
/// in 0…360.
std::string formatDegrees(double radians, int decimals = 4);
std::string formatDegrees(const std::optional<double>& radians, int decimals = 4);

/// The text as one CSV field: as is, or in double quotes with inner quotes doubled.
std::string csvField(std::string_view text, char separator = ',');

}  // namespace apsida::io
