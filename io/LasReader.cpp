// The LAS readers of io/LasReader.h: parseLas (the whole text at once, through the header and
// data parsers of io/LasParser.h) and readLas (the file streamed in pieces: the header up to the
// ~A line, the first piece of data to detect the decimal mark, then the rest line by line; UTF-16,
// binary and LAS 3.0 files are read whole and parsed at once).

#include "LasReader.h"

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <optional>
#include <vector>

#include "FileBytes.h"
#include "InputError.h"
#include "LasParser.h"
#include "Text.h"
#include "TextEncoding.h"

namespace apsida::io {

namespace detail {

void adviseHugePages(void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    constexpr std::uintptr_t kHuge = std::uintptr_t{1} << 21;
    const auto from = reinterpret_cast<std::uintptr_t>(data);
    const std::uintptr_t begin = (from + kHuge - 1) & ~(kHuge - 1);
    const std::uintptr_t end = (from + bytes) & ~(kHuge - 1);
    if (data != nullptr && end > begin)
        ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
    (void)data;
    (void)bytes;
#endif
}

/// The whole file at once (parseLas; files that cannot be streamed).
LasFile LasParser::parse(std::string_view bytes) {
    decodeHeader(bytes);
    for (const TextLine& line : lines_)
        sectionLine(line);
    checkSawSection();
    interpretHeader();
    detectDecimalMark(dataLines_);
    beginData();
    for (const TextLine& line : dataLines_)
        dataLine(line.text, line.number);
    finishData();
    return std::move(file_);
}

}  // namespace detail

using detail::LasParser;

LasFile parseLas(std::string_view bytes, const std::string& path, const LasReadOptions& options) {
    return LasParser(path, options).parse(bytes);
}

namespace {

constexpr std::size_t kDefaultChunk = std::size_t{1} << 20;

/// The offset just past the line end of the first line that opens a LAS 2.0 ~A section, if any.
std::optional<std::size_t> endOfDataSectionLine(std::string_view bytes) {
    std::size_t start = 0;
    while (start < bytes.size()) {
        std::size_t end = bytes.find_first_of("\r\n", start);
        if (end == std::string_view::npos)
            return std::nullopt;  // the line may go on in the next chunk
        const std::string_view t = trim(bytes.substr(start, end - start));
        if (bytes[end] == '\r') {
            if (end + 1 == bytes.size())
                return std::nullopt;  // CR or CRLF: cannot tell yet
            if (bytes[end + 1] == '\n')
                ++end;
        }
        if (t.size() >= 2 && t[0] == '~' && (t[1] == 'A' || t[1] == 'a'))
            return end + 1;
        start = end + 1;
    }
    return std::nullopt;
}

/// Splits buffer[pos...] into lines numbered from *number; the last, unterminated piece stays
/// unless atEnd. Returns the offset of the first byte not consumed.
template <class F>
std::size_t forEachLine(std::string_view buffer, std::size_t& number, bool atEnd, F&& f) {
    std::size_t start = 0;
    const char* const data = buffer.data();
    const std::size_t size = buffer.size();
    std::size_t i = 0;
    while (i < size) {
        const void* hit = std::memchr(data + i, '\n', size - i);
        std::size_t nl =
            hit == nullptr ? size : static_cast<std::size_t>(static_cast<const char*>(hit) - data);
        // a lone CR (old Mac files) ends a line too
        const void* cr = std::memchr(data + i, '\r', nl - i);
        if (cr != nullptr) {
            const std::size_t c = static_cast<std::size_t>(static_cast<const char*>(cr) - data);
            if (c + 1 == size && !atEnd)
                break;  // CR or CRLF: cannot tell yet
            f(TextLine{buffer.substr(start, c - start), number++});
            i = (c + 1 < size && data[c + 1] == '\n') ? c + 2 : c + 1;
            start = i;
            continue;
        }
        if (nl == size)
            break;
        f(TextLine{buffer.substr(start, nl - start), number++});
        i = nl + 1;
        start = i;
    }
    if (atEnd && start < size) {
        f(TextLine{buffer.substr(start), number++});
        start = size;
    }
    return start;
}

}  // namespace

LasFile readLas(const std::string& path, const LasReadOptions& options) {
    return readLasChunked(path, options, kDefaultChunk);
}

LasFile readLasChunked(const std::string& path, const LasReadOptions& options,
                       std::size_t chunkBytes, std::size_t detectBytes) {
    const std::size_t chunk = std::max<std::size_t>(chunkBytes, 1);
    InputFile f(path);  // a directory, a file that cannot be opened: as every reader says it
    const std::optional<std::uintmax_t> fileSize = f.size();
    // After every piece: the share read, and a stop when the caller asks for one.
    std::uintmax_t read = 0;
    const auto readPiece = [&](std::string& into, std::size_t n) {
        const std::size_t got = f.readInto(into, n);
        read += got;
        if (options.progress) {
            const double done =
                fileSize && *fileSize > 0
                    ? std::min(1.0, static_cast<double>(read) / static_cast<double>(*fileSize))
                    : 0.0;
            if (!options.progress(done))
                throw ReadCancelled();
        }
        return got;
    };

    // The header, up to the end of the ~A line, and the first chunk of data after it.
    std::string buffer;
    std::optional<std::size_t> dataStart;
    bool atEnd = false;
    while (!dataStart && !atEnd) {
        atEnd = readPiece(buffer, chunk) < chunk;
        if (buffer.find('\0') != std::string::npos)
            break;  // UTF-16 or binary: the whole-file path decides
        dataStart = endOfDataSectionLine(buffer);
    }
    const bool asciiCompatible = [&] {
        if (!dataStart || buffer.find('\0') != std::string::npos)
            return false;
        if (!options.encoding.empty() && !equalsIgnoreCaseAscii(options.encoding, "UTF-8") &&
            !equalsIgnoreCaseAscii(options.encoding, "UTF8"))
            return false;
        return detectEncoding(std::string_view(buffer).substr(0, *dataStart)) == "UTF-8";
    }();
    LasParser parser(path, options);
    if (!asciiCompatible || !parser.streamHeader(std::string_view(buffer).substr(0, *dataStart))) {
        while (!atEnd)
            atEnd = readPiece(buffer, chunk) < chunk;
        return parseLas(buffer, path, options);
    }

    // The data, streamed: the first chunk's lines decide the decimal mark and the row estimate.
    buffer.erase(0, *dataStart);
    std::size_t consumed = *dataStart;
    const std::size_t detect = std::max<std::size_t>(detectBytes, 1);
    while (buffer.size() < detect && !atEnd) {
        const std::size_t want = std::min(chunk, detect - buffer.size());
        atEnd = readPiece(buffer, want) < want;
    }
    std::size_t number = parser.firstDataLine();
    std::vector<TextLine> first;
    std::size_t used =
        forEachLine(buffer, number, atEnd, [&](const TextLine& line) { first.push_back(line); });
    parser.streamFirstLines(first);
    consumed += used;
    if (!atEnd && used > 0 && fileSize && *fileSize > consumed) {
        const double rowsPerByte =
            static_cast<double>(parser.rowsSoFar()) / static_cast<double>(used);
        parser.reserveRows(parser.rowsSoFar() +
                           static_cast<std::size_t>(rowsPerByte * 1.02 *
                                                    static_cast<double>(*fileSize - consumed)) +
                           16);
    }
    while (!atEnd) {
        buffer.erase(0, used);
        atEnd = readPiece(buffer, chunk) < chunk;
        used = forEachLine(buffer, number, atEnd,
                           [&](const TextLine& line) { parser.streamLine(line); });
    }
    if (used < buffer.size()) {
        buffer.erase(0, used);
        forEachLine(buffer, number, true, [&](const TextLine& line) { parser.streamLine(line); });
    }
    return parser.finishStream();
}

}  // namespace apsida::io
