// The LAS readers of io/LasReader.h: parseLas (the whole text at once, through the header and
// data parsers of io/LasParser.h) and readLas (the file streamed in pieces: the header up to the
// ~A line, the first piece of data to detect the decimal mark, then the rest line by line; UTF-16,
// binary and LAS 3.0 files are read whole and parsed at once).

#include "LasReader.h"

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <system_error>
#include <thread>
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
using detail::parsePlainRow;
using detail::PlainRowFormat;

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

/// Splits buffer into lines numbered from number, each passed to f, up to the first line that
/// starts at or after offset `before` of buffer; the last, unterminated piece stays unless
/// atEnd. Returns the offset of the first byte not consumed.
template <class F>
std::size_t forEachLineBefore(std::string_view buffer, std::size_t& number, bool atEnd,
                              std::size_t before, F&& f) {
    std::size_t start = 0;
    const char* const data = buffer.data();
    const std::size_t size = buffer.size();
    std::size_t i = 0;
    while (i < size && start < before) {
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
    if (atEnd && start < size && start < before) {
        f(TextLine{buffer.substr(start), number++});
        start = size;
    }
    return start;
}

constexpr std::uint64_t kToTheEnd = std::numeric_limits<std::uint64_t>::max();
constexpr std::size_t kMaxParts = 8;

/// One part of the ~A section read by a thread of its own (readLasChunked): the plain rows of
/// the lines that start in [from, to), from its first line on, up to the first line that is not
/// a plain row (parsePlainRow) or not ended by LF or CRLF alone.
struct PlainPart {
    std::uint64_t from = 0;
    std::uint64_t to = kToTheEnd;
    std::size_t reserveRows = 16;  ///< room in each column (from the first rows' bytes per row)
    // What the thread found:
    bool usable = false;      ///< false: nothing to take (an error, or no line starts in the part)
    std::uint64_t start = 0;  ///< the offset of the part's first line
    std::uint64_t stop = 0;   ///< the offset of the first line not read
    std::size_t rows = 0;     ///< plain rows read from start, one per line
    std::uint64_t bytesRead = 0;
    std::vector<std::vector<double>> columns;  ///< one per curve
};

void readPlainPart(const std::string& path, const PlainRowFormat& format, std::size_t chunk,
                   PlainPart& part, const std::atomic<bool>& stop) noexcept {
    try {
        InputFile f(path);
        const std::uint64_t origin = part.from > 0 ? part.from - 1 : 0;
        f.seek(origin);
        std::string buffer;
        std::uint64_t bufferAt = origin;  // the file offset of buffer[0]
        bool atEnd = false;
        const auto more = [&] {
            const std::size_t got = f.readInto(buffer, chunk);
            part.bytesRead += got;
            atEnd = got < chunk;
        };
        // The first line: after the first LF at or after from - 1 (the file's start if from is 0).
        std::size_t pos = 0;
        if (part.from > 0) {
            for (;;) {
                more();
                const std::size_t lf = buffer.find('\n');
                if (lf != std::string::npos) {
                    const std::size_t cr = buffer.find('\r');
                    if (cr != std::string::npos && cr + 1 < lf)
                        return;  // a lone CR before it: lines this thread cannot tell
                    pos = lf + 1;
                    break;
                }
                if (atEnd || buffer.find('\r') != std::string::npos || stop)
                    return;
            }
        }
        part.start = bufferAt + pos;
        if (part.start >= part.to)
            return;
        part.columns.assign(format.curves, {});
        for (std::vector<double>& c : part.columns)
            c.reserve(part.reserveRows);
        std::vector<double> row(format.curves);
        for (;;) {
            if (bufferAt + pos >= part.to)
                break;
            const void* hit = std::memchr(buffer.data() + pos, '\n', buffer.size() - pos);
            if (hit == nullptr) {
                if (atEnd)
                    break;  // the last line, unterminated, is left to the parser
                if (stop)
                    return;
                buffer.erase(0, pos);
                bufferAt += pos;
                pos = 0;
                more();
                continue;
            }
            const std::size_t lf =
                static_cast<std::size_t>(static_cast<const char*>(hit) - buffer.data());
            std::string_view line(buffer.data() + pos, lf - pos);
            if (!line.empty() && line.back() == '\r')
                line.remove_suffix(1);
            if (line.find('\r') != std::string_view::npos ||
                !parsePlainRow(format, line, row.data()))
                break;
            for (std::size_t k = 0; k < format.curves; ++k)
                part.columns[k].push_back(row[k]);
            ++part.rows;
            pos = lf + 1;
        }
        part.stop = bufferAt + pos;
        part.usable = true;
    } catch (...) {
        part.usable = false;  // the thread's own error: the part is read in order instead
    }
}

/// The threads of the parts; joined (after a stop) however the read ends.
class PartReaders {
  public:
    PartReaders() = default;
    PartReaders(const PartReaders&) = delete;
    PartReaders& operator=(const PartReaders&) = delete;
    ~PartReaders() {
        stop_ = true;
        for (std::thread& t : threads_) {
            if (t.joinable())
                t.join();
        }
    }
    /// The k-th part's thread (k from 0, in order); none when the system has no thread to give
    /// (then the part stays unusable and is read in order).
    void start(const std::string& path, const PlainRowFormat& format, std::size_t chunk,
               PlainPart& part) {
        threads_.emplace_back();
        try {
            threads_.back() = std::thread([&path, format, chunk, &part, this] {
                readPlainPart(path, format, chunk, part, stop_);
            });
        } catch (const std::system_error&) {
            part.usable = false;
        }
    }
    void join(std::size_t k) {
        if (threads_[k].joinable())
            threads_[k].join();
    }

  private:
    std::atomic<bool> stop_{false};
    std::vector<std::thread> threads_;
};

}  // namespace

LasFile readLas(const std::string& path, const LasReadOptions& options) {
    return readLasChunked(path, options, kDefaultChunk);
}

LasFile readLasChunked(const std::string& path, const LasReadOptions& options,
                       std::size_t chunkBytes, std::size_t detectBytes, std::size_t partBytes,
                       std::size_t maxParts) {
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
    std::string buffer;  // room for the header's piece and the first data's (no copy as it grows)
    buffer.reserve(std::min<std::size_t>(chunk + std::max<std::size_t>(detectBytes, 1) + 4096,
                                         std::size_t{8} << 20));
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
    std::uint64_t bufferAt = *dataStart;  // the file offset of buffer[0]
    const std::size_t detect = std::max<std::size_t>(detectBytes, 1);
    while (buffer.size() < detect && !atEnd) {
        const std::size_t want = std::min(chunk, detect - buffer.size());
        atEnd = readPiece(buffer, want) < want;
    }
    std::size_t number = parser.firstDataLine();
    std::vector<TextLine> first;
    std::size_t used = forEachLineBefore(buffer, number, atEnd, buffer.size(),
                                         [&](const TextLine& line) { first.push_back(line); });
    // The columns reserved from the first lines' bytes per line before any row is read: a
    // column that grows copies itself and faults its pages in again (a fifth of the read's page
    // faults on a 1-hour log).
    double rowsPerByte = 0.0;
    if (!atEnd && used > 0 && fileSize && *fileSize > bufferAt + used) {
        rowsPerByte = static_cast<double>(first.size()) / static_cast<double>(used);
        parser.reserveRows(static_cast<std::size_t>(rowsPerByte * 1.02 *
                                                    static_cast<double>(*fileSize - bufferAt)) +
                           16);
    }
    parser.streamFirstLines(first);
    buffer.erase(0, used);
    bufferAt += used;

    // Every line that starts before `limit` (a file offset; all to the end by default).
    const auto streamBefore = [&](std::uint64_t limit) {
        for (;;) {
            const std::size_t before = limit > bufferAt
                                           ? static_cast<std::size_t>(std::min<std::uint64_t>(
                                                 limit - bufferAt, buffer.size() + 1))
                                           : 0;
            const std::size_t n =
                forEachLineBefore(buffer, number, atEnd, before,
                                  [&](const TextLine& line) { parser.streamLine(line); });
            buffer.erase(0, n);
            bufferAt += n;
            if (atEnd || bufferAt >= limit)
                return;
            atEnd = readPiece(buffer, chunk) < chunk;
        }
    };

    // The rest in parts, each part's plain rows read by a thread of its own while this one reads
    // the first part; then each part taken in order if the parser can take its rows as they
    // are, the rest of the part (from its first row that is not plain) read here.
    const std::uint64_t rest = fileSize && *fileSize > bufferAt ? *fileSize - bufferAt : 0;
    std::size_t parts =
        maxParts != 0 ? maxParts
                      : std::clamp<std::size_t>(std::thread::hardware_concurrency(), 1, kMaxParts);
    parts = std::min<std::size_t>(parts, rest / std::max<std::size_t>(partBytes, 1));
    const std::optional<PlainRowFormat> plain = parser.plainRows();
    if (atEnd || parts < 2 || !plain) {
        streamBefore(kToTheEnd);
        return parser.finishStream();
    }
    std::vector<PlainPart> part(parts);
    for (std::size_t j = 1; j < parts; ++j) {
        part[j].from = bufferAt + rest * j / parts;
        part[j].to = j + 1 < parts ? bufferAt + rest * (j + 1) / parts : kToTheEnd;
        const std::uint64_t bytes =
            (j + 1 < parts ? bufferAt + rest * (j + 1) / parts : bufferAt + rest) - part[j].from;
        part[j].reserveRows =
            static_cast<std::size_t>(rowsPerByte * 1.02 * static_cast<double>(bytes)) + 16;
    }
    PartReaders readers;
    for (std::size_t j = 1; j < parts; ++j)
        readers.start(path, *plain, chunk, part[j]);
    streamBefore(part[1].from);
    for (std::size_t j = 1; j < parts; ++j) {
        readers.join(j - 1);
        read += part[j].bytesRead;
        if (part[j].usable && part[j].start == bufferAt && parser.plainRows()) {
            parser.appendPlainRows(std::move(part[j].columns), number);
            number += part[j].rows;
            buffer.clear();
            bufferAt = part[j].stop;
            atEnd = false;
            f.seek(bufferAt);
        }
        part[j].columns = {};
        streamBefore(part[j].to);
    }
    return parser.finishStream();
}

}  // namespace apsida::io
