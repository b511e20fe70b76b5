#include "TextEncoding.h"

#include <iconv.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "Text.h"

namespace apsida::io {

namespace {

constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";
constexpr std::string_view kUtf16LeBom = "\xFF\xFE";
constexpr std::string_view kUtf16BeBom = "\xFE\xFF";

/// UTF-16 without a mark shows itself by NUL bytes in every other position (the text of a LAS
/// file is mostly ASCII): NULs at odd offsets mean little-endian, at even offsets big-endian.
std::optional<std::string> utf16FromNuls(std::string_view bytes) {
    const std::size_t n = std::min<std::size_t>(bytes.size(), 4096);
    std::size_t even = 0;
    std::size_t odd = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (bytes[i] == '\0')
            ++(i % 2 == 0 ? even : odd);
    }
    if (n < 2 || even + odd < n / 8)
        return std::nullopt;
    if (odd > 3 * even)
        return "UTF-16LE";
    if (even > 3 * odd)
        return "UTF-16BE";
    return std::nullopt;
}

/// The code points of valid UTF-8 text.
std::vector<char32_t> codePoints(std::string_view utf8) {
    std::vector<char32_t> out;
    out.reserve(utf8.size());
    for (std::size_t i = 0; i < utf8.size();) {
        const auto b = static_cast<unsigned char>(utf8[i]);
        const std::size_t len = b < 0x80 ? 1 : b < 0xE0 ? 2 : b < 0xF0 ? 3 : 4;
        char32_t cp = len == 1 ? b : len == 2 ? (b & 0x1Fu) : len == 3 ? (b & 0x0Fu) : (b & 0x07u);
        for (std::size_t k = 1; k < len && i + k < utf8.size(); ++k)
            cp = (cp << 6) | (static_cast<unsigned char>(utf8[i + k]) & 0x3Fu);
        out.push_back(cp);
        i += len;
    }
    return out;
}

bool isAsciiLetter(char32_t c) {
    return (c >= U'a' && c <= U'z') || (c >= U'A' && c <= U'Z');
}
bool isCyrillic(char32_t c) {
    return c >= 0x0400 && c <= 0x045F;
}
bool isCyrillicUpper(char32_t c) {
    return c >= 0x0400 && c <= 0x042F;
}
bool isLatinExtended(char32_t c) {
    return c >= 0x00C0 && c <= 0x024F && c != 0x00D7 && c != 0x00F7;
}
bool isCommonRussian(char32_t c) {
    constexpr std::u32string_view kCommon = U"оеаинтсрвлкмдпуОЕАИНТСРВЛКМДПУ";
    return kCommon.find(c) != std::u32string_view::npos;
}

/// How plausible the decoded text is as words of one script: Cyrillic words of consistent case
/// and Latin words with accented letters score; words mixing scripts, words of accented letters
/// alone, box-drawing characters and C1 controls cost.
double plausibility(const std::vector<char32_t>& text) {
    double score = 0.0;
    std::size_t i = 0;
    while (i < text.size()) {
        const char32_t c = text[i];
        const bool letter = isAsciiLetter(c) || isCyrillic(c) || isLatinExtended(c);
        if (!letter) {
            if (c >= 0x80 && c <= 0x9F)
                score -= 5.0;
            else if (c >= 0x2500 && c <= 0x259F)
                score -= 3.0;
            ++i;
            continue;
        }
        std::size_t nAscii = 0;
        std::size_t nCyr = 0;
        std::size_t nLat = 0;
        std::size_t nLower = 0;
        std::size_t nUpperAfterFirst = 0;
        std::size_t nCommon = 0;
        const std::size_t start = i;
        for (; i < text.size(); ++i) {
            const char32_t w = text[i];
            if (isAsciiLetter(w)) {
                ++nAscii;
            } else if (isCyrillic(w)) {
                ++nCyr;
                if (isCyrillicUpper(w)) {
                    if (i > start)
                        ++nUpperAfterFirst;
                } else {
                    ++nLower;
                }
                if (isCommonRussian(w))
                    ++nCommon;
            } else if (isLatinExtended(w)) {
                ++nLat;
            } else {
                break;
            }
        }
        const auto d = [](std::size_t v) { return static_cast<double>(v); };
        if (nCyr > 0 && (nAscii > 0 || nLat > 0)) {
            score -= 2.0 * d(nCyr + nLat);
        } else if (nCyr > 0) {
            score += d(nCyr);
            if (nCyr >= 2) {
                const bool consistent = nUpperAfterFirst == 0 || nLower == 0;
                score += consistent ? d(nCyr) : -d(nCyr);
                score += 0.25 * d(nLower) + 0.25 * d(nCommon);
            }
        } else if (nLat > 0) {
            score += nAscii > 0 ? d(nLat) : -d(nLat);
        }
    }
    return score;
}

}  // namespace

bool isValidUtf8(std::string_view bytes) {
    std::size_t i = 0;
    const std::size_t n = bytes.size();
    while (i < n) {
        // ASCII, the bulk of every log, eight bytes at a time
        while (i + 8 <= n) {
            std::uint64_t word = 0;
            std::memcpy(&word, bytes.data() + i, 8);
            if ((word & 0x8080808080808080ULL) != 0)
                break;
            i += 8;
        }
        if (i >= n)
            break;
        const auto b = static_cast<unsigned char>(bytes[i]);
        if (b < 0x80) {
            ++i;
            continue;
        }
        std::size_t len = 0;
        std::uint32_t cp = 0;
        if (b >= 0xC2 && b <= 0xDF) {
            len = 2;
            cp = b & 0x1Fu;
        } else if (b >= 0xE0 && b <= 0xEF) {
            len = 3;
            cp = b & 0x0Fu;
        } else if (b >= 0xF0 && b <= 0xF4) {
            len = 4;
            cp = b & 0x07u;
        } else {
            return false;
        }
        if (i + len > n)
            return false;
        for (std::size_t k = 1; k < len; ++k) {
            const auto c = static_cast<unsigned char>(bytes[i + k]);
            if ((c & 0xC0u) != 0x80u)
                return false;
            cp = (cp << 6) | (c & 0x3Fu);
        }
        if ((len == 3 && cp < 0x800) || (len == 4 && (cp < 0x10000 || cp > 0x10FFFF)) ||
            (cp >= 0xD800 && cp <= 0xDFFF))
            return false;
        i += len;
    }
    return true;
}

std::optional<std::string> convertToUtf8(std::string_view bytes, const std::string& encoding) {
    iconv_t cd = iconv_open("UTF-8", encoding.c_str());
    if (cd == reinterpret_cast<iconv_t>(-1))
        return std::nullopt;
    std::string out(bytes.size() * 2 + 16, '\0');
    // iconv's glibc signature takes a non-const input pointer but does not write through it.
    char* in = const_cast<char*>(bytes.data());
    std::size_t inLeft = bytes.size();
    std::size_t produced = 0;
    bool ok = true;
    while (inLeft > 0) {
        char* outPtr = out.data() + produced;
        std::size_t outLeft = out.size() - produced;
        const std::size_t rc = iconv(cd, &in, &inLeft, &outPtr, &outLeft);
        produced = out.size() - outLeft;
        if (rc != static_cast<std::size_t>(-1))
            continue;
        if (errno == E2BIG) {
            out.resize(out.size() * 2);
        } else {
            ok = false;  // EILSEQ or EINVAL: not valid in that encoding
            break;
        }
    }
    iconv_close(cd);
    if (!ok)
        return std::nullopt;
    out.resize(produced);
    return out;
}

std::string detectEncoding(std::string_view bytes) {
    if (bytes.starts_with(kUtf8Bom))
        return "UTF-8";
    if (bytes.starts_with(kUtf16LeBom))
        return "UTF-16LE";
    if (bytes.starts_with(kUtf16BeBom))
        return "UTF-16BE";
    if (auto utf16 = utf16FromNuls(bytes))
        return *utf16;
    if (isValidUtf8(bytes))
        return "UTF-8";
    // Ties go to the first: Western text is the most common, then Windows Cyrillic.
    constexpr std::array<const char*, 4> kCandidates{"CP1252", "CP1251", "KOI8-R", "CP866"};
    std::string best = "ISO-8859-1";  // decodes any byte: the fallback when nothing else does
    double bestScore = -1e300;
    for (const char* candidate : kCandidates) {
        const auto text = convertToUtf8(bytes, candidate);
        if (!text)
            continue;
        const double score = plausibility(codePoints(*text));
        if (score > bestScore) {
            bestScore = score;
            best = candidate;
        }
    }
    return best;
}

DecodedText decodeToUtf8(std::string_view bytes, const std::string& encoding) {
    DecodedText result;
    std::string name = encoding.empty() ? detectEncoding(bytes) : toUpperAscii(encoding);
    if (name == "UTF-16") {  // byte order from the mark or the NULs; big-endian by default
        if (bytes.starts_with(kUtf16LeBom))
            name = "UTF-16LE";
        else if (bytes.starts_with(kUtf16BeBom))
            name = "UTF-16BE";
        else
            name = utf16FromNuls(bytes).value_or("UTF-16BE");
    }
    if ((name == "UTF-8" || name == "UTF8") && bytes.starts_with(kUtf8Bom)) {
        bytes.remove_prefix(kUtf8Bom.size());
        result.hadBom = true;
    } else if ((name == "UTF-16LE" && bytes.starts_with(kUtf16LeBom)) ||
               (name == "UTF-16BE" && bytes.starts_with(kUtf16BeBom))) {
        bytes.remove_prefix(2);
        result.hadBom = true;
    }
    result.encoding = name;
    if (name == "UTF-8" || name == "UTF8") {
        if (!isValidUtf8(bytes))
            throw std::invalid_argument("the text is not valid UTF-8");
        result.utf8.assign(bytes);
    } else {
        auto converted = convertToUtf8(bytes, name);
        if (!converted)
            throw std::invalid_argument("the text cannot be decoded as " + name);
        result.utf8 = std::move(*converted);
    }
    if (std::string_view(result.utf8).starts_with(kUtf8Bom)) {
        result.utf8.erase(0, kUtf8Bom.size());
        result.hadBom = true;
    }
    return result;
}

}  // namespace apsida::io
