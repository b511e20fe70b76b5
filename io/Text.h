#pragma once
// Plain-text helpers shared by the readers: blanks, lines and ASCII case. Header text is UTF-8 by
// the time it gets here; case folding is ASCII only, as mnemonics and units are.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace apsida::io {

/// text without leading and trailing blanks (space, tab, CR, LF).
std::string_view trim(std::string_view text);

struct TextLine {
    std::string_view text;   ///< without its line end
    std::size_t number = 0;  ///< 1-based
};

/// Lines ended by LF, CRLF or a lone CR (old Mac files), numbered from 1; views into text.
std::vector<TextLine> splitLines(std::string_view text);

char toLowerAscii(char c);
std::string toLowerAscii(std::string_view text);
std::string toUpperAscii(std::string_view text);
bool equalsIgnoreCaseAscii(std::string_view a, std::string_view b);

}  // namespace apsida::io
