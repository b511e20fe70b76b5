#include "NumberParsing.h"

#include <fast_float/fast_float.h>

#include <cmath>

#include "Text.h"

namespace apsida::io {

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
