#pragma once
// Decoding the bytes of a text file to UTF-8: byte-order marks, UTF-16 found by its NUL bytes,
// valid UTF-8 taken as such, else a single-byte code page guessed from the letters it would give
// (Western cp1252 / ISO-8859-1, Cyrillic cp1251, cp866, KOI8-R). Conversion is glibc's iconv.

#include <optional>
#include <string>
#include <string_view>

namespace apsida::io {

struct DecodedText {
    std::string utf8;      ///< the text in UTF-8, without a byte-order mark
    std::string encoding;  ///< the iconv name of the source encoding, e.g. "UTF-8", "CP1251"
    bool hadBom = false;
};

/// True when bytes are well-formed UTF-8 (no overlongs, no surrogates, nothing past U+10FFFF).
bool isValidUtf8(std::string_view bytes);

/// The encoding bytes most probably use, as an iconv name (see the file comment for the rules).
std::string detectEncoding(std::string_view bytes);

/// bytes converted from the named encoding (any iconv name) to UTF-8; nothing when iconv does
/// not know the name or the bytes are not valid in it.
std::optional<std::string> convertToUtf8(std::string_view bytes, const std::string& encoding);

/// Decodes bytes: with an empty encoding it is detected, otherwise the named one is used. A
/// byte-order mark is removed either way. Throws std::invalid_argument naming the encoding when
/// the bytes cannot be converted.
DecodedText decodeToUtf8(std::string_view bytes, const std::string& encoding = {});

}  // namespace apsida::io
