#include "CsvFormat.h"

#include <cmath>
#include <cstdio>

namespace apsida::cli {

std::string formatFixed(double value, int decimals) {
    if (!std::isfinite(value))
        return {};
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
    std::string s(buf);
    if (s.front() == '-' && s.find_first_not_of("-0.") == std::string::npos)
        s.erase(0, 1);
    return s;
}

std::string formatFixed(const std::optional<double>& value, int decimals) {
    return value ? formatFixed(*value, decimals) : std::string{};
}

}  // namespace apsida::cli
