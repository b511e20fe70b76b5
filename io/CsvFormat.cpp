#include "CsvFormat.h"

#include <charconv>
#include <cmath>

#include "core/base/Units.h"

namespace apsida::io {

std::string formatFixed(double value, int decimals) {
    if (!std::isfinite(value))
        return {};
    char buf[400];  // fixed notation of the largest double with a few decimals fits
    const auto [end, ec] =
        std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed, decimals);
    if (ec != std::errc())
        return {};
    std::string s(buf, end);
    if (s.front() == '-' && s.find_first_not_of("-0.") == std::string::npos)
        s.erase(0, 1);
    return s;
}

std::string formatFixed(const std::optional<double>& value, int decimals) {
    return value ? formatFixed(*value, decimals) : std::string{};
}

std::string formatDegrees(double radians, int decimals) {
    return formatFixed(core::units::radToDeg(radians), decimals);
}

std::string formatDegrees(const std::optional<double>& radians, int decimals) {
    return radians ? formatDegrees(*radians, decimals) : std::string{};
}

std::string csvField(std::string_view text, char separator) {
    if (text.find_first_of(std::string{separator, '"', '\n', '\r'}) == std::string_view::npos)
        return std::string(text);
    std::string out = "\"";
    for (const char c : text) {
        if (c == '"')
            out += '"';
        out += c;
    }
    out += '"';
    return out;
}

}  // namespace apsida::io
