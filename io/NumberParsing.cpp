#include "NumberParsing.h"

#include <fast_float/fast_float.h>

#include <cmath>

namespace apsida::io {

std::string_view trim(std::string_view text) {
    constexpr std::string_view kBlanks = " \t\r\n";
    const auto first = text.find_first_not_of(kBlanks);
    if (first == std::string_view::npos)
        return {};
    const auto last = text.find_last_not_of(kBlanks);
    return text.substr(first, last - first + 1);
}

std::optional<double> parseDouble(std::string_view text) {
    text = trim(text);
    if (text.empty())
        return std::nullopt;
    if (text.front() == '+') {  // fast_float refuses a leading '+'; one sign only
        text.remove_prefix(1);
        if (text.empty() || text.front() == '-' || text.front() == '+')
            return std::nullopt;
    }
    double value = 0.0;
    const auto [ptr, ec] = fast_float::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || ptr != text.data() + text.size())
        return std::nullopt;
    if (std::isnan(value))
        return std::nullopt;  // "nan" is text here; readers map their NULLs
    return value;
}

}  // namespace apsida::io
