#pragma once
// Locale-independent number parsing for every reader (fast_float: no locale, no allocation).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace apsida::io {

/// The whole of text (surrounding blanks allowed) as a finite or infinite double, or nothing.
/// Accepts a decimal point only (comma decimal marks are a reader's option, not a default) and
/// never returns NaN: "nan" is refused like any other text.
std::optional<double> parseDouble(std::string_view text);

namespace detail {

inline constexpr double kPow10[] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                    1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};

/// The plain decimal of a LAS data row (the fast row of io/LasDataParser.cpp): "[-]d…d[<mark>d…d]"
/// up to a blank or the end, at most 15 digits, read as m / 10^k. Both are exact doubles
/// (m < 10^15 < 2^53, k ≤ 15), so the one IEEE division is the correctly rounded value: bit for
/// bit the double fast_float returns (which takes the same path, Clinger's, for such a number).
/// Returns the end of the number, or nullptr for any other shape (an exponent, a '+', no digit
/// before or after the mark, more digits), which fast_float then reads as before. About three
/// times faster than the general parser on a raw log's rows (docs/PERFORMANCE.md, issue 17).
inline const char* parsePlainDecimal(const char* p, const char* end, char mark, double& out) {
    const bool negative = p != end && *p == '-';
    if (negative)
        ++p;
    const char* const first = p;
    std::uint64_t m = 0;
    while (p != end) {
        const unsigned d = static_cast<unsigned>(static_cast<unsigned char>(*p)) - 48U;
        if (d > 9U)
            break;
        m = m * 10U + d;
        ++p;
    }
    const auto whole = static_cast<std::size_t>(p - first);
    if (whole == 0)
        return nullptr;
    std::size_t fraction = 0;
    if (p != end && *p == mark) {
        const char* const point = ++p;
        while (p != end) {
            const unsigned d = static_cast<unsigned>(static_cast<unsigned char>(*p)) - 48U;
            if (d > 9U)
                break;
            m = m * 10U + d;
            ++p;
        }
        fraction = static_cast<std::size_t>(p - point);
        if (fraction == 0)
            return nullptr;
    }
    if (whole + fraction > 15 || (p != end && *p != ' ' && *p != '\t'))
        return nullptr;
    const double v = static_cast<double>(m) / kPow10[fraction];
    out = negative ? -v : v;
    return p;
}

}  // namespace detail

}  // namespace apsida::io
