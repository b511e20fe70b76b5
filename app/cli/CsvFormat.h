#pragma once
// Number formatting for the CLI's CSV output: fixed decimals, no locale, "-0.0000" written as
// "0.0000", and an empty field for "not defined here" (never zero).

#include <optional>
#include <string>

namespace apsida::cli {

std::string formatFixed(double value, int decimals = 4);
std::string formatFixed(const std::optional<double>& value, int decimals = 4);

}  // namespace apsida::cli
