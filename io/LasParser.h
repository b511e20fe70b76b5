#pragma once
// The LAS parser shared by io/LasHeaderParser.cpp (the sections and header items, up to the ~A
// line), io/LasDataParser.cpp (the rows of the ~A section) and io/LasReader.cpp (the whole-file
// and the streamed read). Internal to apsida_io; the rules it follows are those of io/LasReader.h.

#include <cstddef>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <fast_float/fast_float.h>

#include "InputError.h"
#include "LasFile.h"
#include "LasReader.h"
#include "Text.h"

namespace apsida::io::detail {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// Numbers beyond the range of a double warned of each with its line; beyond, only their count.
inline constexpr std::size_t kOverflowsReported = 100;

inline bool isBlank(char c) {
    return c == ' ' || c == '\t';
}

/// madvise(MADV_HUGEPAGE) on the whole 2 MiB pages inside [data, data + bytes) where the system
/// has it (Linux); nothing otherwise. Only a hint: the values and what is resident are unchanged
/// (a huge page is faulted in whole, but only the pages of the reserved capacity are advised).
void adviseHugePages(void* data, std::size_t bytes);

enum class Kind { None, Version, Well, Curve, Parameter, Other, Data, Extra };

/// What reading a plain row needs (LasParser::plainRows): away from the parser, so that the
/// streamed read's worker threads (io/LasReader.cpp) read their parts of the ~A section with it.
struct PlainRowFormat {
    std::size_t curves = 0;
    fast_float::parse_options number;
    bool hasNull = false;
    double nullValue = 0.0;
};

/// A plain row: exactly one number per curve, blank-delimited, no NULL word, '+' sign or run-on
/// number, every value finite. Its values go to out[0 .. curves), the declared NULL as NaN; false
/// (out then undefined) for any other row, which the parser's general path reads with its
/// messages.
bool parsePlainRow(const PlainRowFormat& format, std::string_view text, double* out);

class LasParser {
  public:
    LasParser(std::string path, const LasReadOptions& options)
        : path_(std::move(path)), options_(options) {}

    /// The whole file at once (parseLas; files that cannot be streamed).
    LasFile parse(std::string_view bytes);

    /// Streaming, first step: header holds the file up to the end of its ~A line, ASCII-
    /// compatible. False when the file must be read whole after all (LAS 3.0 data sets).
    bool streamHeader(std::string_view header);
    /// Streaming, the first data lines: they decide the decimal mark, then are read.
    void streamFirstLines(const std::vector<TextLine>& lines);
    void streamLine(const TextLine& line) { sectionLine(line); }
    /// Room for about rows rows in every curve, so that growing never copies.
    /// The columns' memory is offered to the kernel as transparent huge pages (adviseHugePages):
    /// the page faults of filling them were half the parse's time on this project's machine.
    void reserveRows(std::size_t rows) {
        for (LasCurve& c : file_.curves) {
            c.values.reserve(rows);
            adviseHugePages(c.values.data(), c.values.capacity() * sizeof(double));
        }
    }
    [[nodiscard]] std::size_t rowsSoFar() const { return file_.rowCount(); }
    /// The plain-row format while the next data line may be read by parsePlainRow with the
    /// same effect as by the parser (streaming, inside the ~A section, no short row or wrapped
    /// record pending); nothing otherwise.
    [[nodiscard]] std::optional<PlainRowFormat> plainRows() const;
    /// Appends the rows read elsewhere by parsePlainRow (columns[k]: curve k's values, all of
    /// one length) as if read here, the first from firstLine and the rest on the lines after it.
    /// Each column is let go once copied (the peak memory of a long log's read).
    void appendPlainRows(std::vector<std::vector<double>>&& columns, std::size_t firstLine);
    [[nodiscard]] std::size_t firstDataLine() const { return nextLine_; }
    LasFile finishStream() {
        finishData();
        return std::move(file_);
    }

  private:
    [[noreturn]] void fail(std::size_t line, const std::string& what) const {
        throw InputError(path_, line, what);
    }
    void warn(std::size_t line, WarningKind kind, std::vector<std::string> values = {}) {
        file_.warnings.push_back(Warning::make(path_, line, kind, std::move(values)));
    }
    /// A number beyond the range of a double, read as missing (each with its line, up to a cap).
    void noteOverflow(std::size_t curve, std::string_view token, std::size_t lineNo);
    /// A row with too few values: refused unless it is the file's last (finishData drops it).
    [[noreturn]] void failShortRow() const;
    bool isLas3() const { return file_.version.starts_with("3"); }

    // The header (LasHeaderParser.cpp).
    void decodeHeader(std::string_view bytes);
    Kind kindOf(std::string_view title) const;
    LasSection* sectionOf(Kind kind);
    /// One line of the file, in order: section lines, header items, text, data. In streaming mode
    /// a data line is parsed at once, otherwise it is kept until the header is interpreted.
    void sectionLine(const TextLine& line);
    void checkSawSection() const;
    std::optional<LasHeaderItem> splitItem(std::string_view text, std::size_t lineNo) const;
    void addItem(Kind kind, LasSection& section, const TextLine& line);
    void interpretHeader();

    // The data (LasDataParser.cpp).
    void detectDecimalMark(const std::vector<TextLine>& dataLines);
    template <class F>
    static void forEachBlankToken(std::string_view text, F&& f);
    std::vector<std::string> tokens(std::string_view text) const;
    bool mendRunOn(std::vector<std::string>& row, std::size_t lineNo);
    double value(const std::string& token, std::size_t curve, std::size_t lineNo);
    void addRow(std::vector<std::string>& row, std::size_t lineNo);
    void beginData();
    bool fastRow(std::string_view text, std::size_t lineNo);
    void dataLine(std::string_view text, std::size_t lineNo);
    void finishData();
    void checkIndexRange();

    std::string path_;
    const LasReadOptions& options_;
    LasFile file_;
    std::string text_;
    std::vector<TextLine> lines_;
    std::vector<TextLine> dataLines_;
    Kind kind_ = Kind::None;
    LasSection* section_ = nullptr;
    bool dataDone_ = false;
    bool sawSection_ = false;
    bool streaming_ = false;
    std::size_t nextLine_ = 1;
    bool fastRows_ = false;
    PlainRowFormat plain_;
    std::vector<double> rowValues_;
    std::vector<std::string> record_;
    std::size_t recordLine_ = 0;
    std::map<const LasSection*, std::map<std::string, int>> seen_;
    std::vector<bool> isText_;
    char delimiter_ = ' ';
    bool commaDecimal_ = false;
    bool hasNull_ = false;
    double nullValue_ = 0.0;
    std::size_t runOnSplit_ = 0;
    std::size_t runOnLost_ = 0;
    std::size_t overflows_ = 0;
    /// A row with too few values waiting to be the last one (then dropped with a warning) or
    /// to be followed by another (then refused).
    bool shortRow_ = false;
    std::size_t shortRowLine_ = 0;
    std::size_t shortRowFound_ = 0;
};

}  // namespace apsida::io::detail
