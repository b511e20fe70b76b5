#include "LasReader.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <fast_float/fast_float.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

#include "FileBytes.h"
#include "InputError.h"
#include "NumberParsing.h"
#include "Text.h"
#include "TextEncoding.h"

namespace apsida::io {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool isBlank(char c) {
    return c == ' ' || c == '\t';
}
bool isDigit(char c) {
    return c >= '0' && c <= '9';
}

/// Tokens that stand for a missing value whatever the declared NULL.
bool isNullWord(std::string_view token) {
    if (token.empty())
        return false;
    if (std::all_of(token.begin(), token.end(), [](char c) { return c == '-'; }))
        return true;  // "-", "--": a dash for no value
    const std::string t = toLowerAscii(token);
    static const std::vector<std::string> kWords{
        "(null)", "null", "nan",  "-nan", "+nan",     "#n/a",      "n/a",     "na",      "err",
        "error",  "inf",  "-inf", "+inf", "infinity", "-infinity", "#value!", "#div/0!", "#num!"};
    if (std::find(kWords.begin(), kWords.end(), t) != kWords.end())
        return true;
    // Microsoft runtime spellings: 1.#INF, -1.#IND0000, 1.#QNAN, ...
    std::string_view s(t);
    if (!s.empty() && (s.front() == '-' || s.front() == '+'))
        s.remove_prefix(1);
    if (!s.starts_with("1.#"))
        return false;
    s.remove_prefix(3);
    for (std::string_view word : {"inf", "ind", "qnan", "snan"}) {
        if (s.starts_with(word)) {
            s.remove_prefix(word.size());
            return std::all_of(s.begin(), s.end(), isDigit);
        }
    }
    return false;
}

/// "123,45" (one comma between digits, no point): a number written with a decimal comma.
bool isDecimalCommaNumber(std::string_view token) {
    const auto comma = token.find(',');
    if (comma == std::string_view::npos || token.find(',', comma + 1) != std::string_view::npos ||
        token.find('.') != std::string_view::npos)
        return false;
    return comma > 0 && isDigit(token[comma - 1]) && comma + 1 < token.size() &&
           isDigit(token[comma + 1]);
}

/// "7.330-19508.961" -> {"7.330", "-19508.961"}: a minus sign right after a digit or a point
/// (not after an exponent's 'E') starts the next number. Nothing when token is not of that kind.
std::optional<std::vector<std::string>> splitRunOnMinus(std::string_view token) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    for (std::size_t i = 1; i < token.size(); ++i) {
        if (token[i] == '-' && (isDigit(token[i - 1]) || token[i - 1] == '.')) {
            parts.emplace_back(token.substr(start, i - start));
            start = i;
        }
    }
    if (parts.empty())
        return std::nullopt;
    parts.emplace_back(token.substr(start));
    for (const std::string& p : parts) {
        if (!parseDouble(p))
            return std::nullopt;
    }
    return parts;
}

/// "7.020101130.188": two numbers run together with no sign between them, cannot be split.
bool isRunOnPoints(std::string_view token) {
    if (std::count(token.begin(), token.end(), '.') < 2)
        return false;
    return std::all_of(token.begin(), token.end(),
                       [](char c) { return isDigit(c) || c == '.' || c == '-' || c == '+'; });
}

enum class Kind { None, Version, Well, Curve, Parameter, Other, Data, Extra };

class Parser {
  public:
    Parser(std::string path, const LasReadOptions& options)
        : path_(std::move(path)), options_(options) {}

    /// The whole file at once (parseLas; files that cannot be streamed).
    LasFile parse(std::string_view bytes) {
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

    /// Streaming, first step: header holds the file up to the end of its ~A line, ASCII-
    /// compatible. False when the file must be read whole after all (LAS 3.0 data sets).
    bool streamHeader(std::string_view header) {
        decodeHeader(header);
        for (const TextLine& line : lines_)
            sectionLine(line);
        if (isLas3() || kind_ != Kind::Data)
            return false;
        interpretHeader();
        nextLine_ = lines_.empty() ? 1 : lines_.back().number + 1;
        streaming_ = true;
        return true;
    }

    /// Streaming, the first data lines: they decide the decimal mark, then are read.
    void streamFirstLines(const std::vector<TextLine>& lines) {
        detectDecimalMark(lines);
        beginData();
        for (const TextLine& line : lines)
            sectionLine(line);
    }
    void streamLine(const TextLine& line) { sectionLine(line); }
    /// Room for about rows rows in every curve, so that growing never copies.
    void reserveRows(std::size_t rows) {
        for (LasCurve& c : file_.curves)
            c.values.reserve(rows);
    }
    [[nodiscard]] std::size_t rowsSoFar() const { return file_.rowCount(); }
    [[nodiscard]] std::size_t firstDataLine() const { return nextLine_; }
    LasFile finishStream() {
        finishData();
        return std::move(file_);
    }

  private:
    void decodeHeader(std::string_view bytes) {
        file_.path = path_;
        if (bytes.empty())
            throw InputError(path_, "the file is empty");
        DecodedText decoded;
        try {
            decoded = decodeToUtf8(bytes, options_.encoding);
        } catch (const std::invalid_argument& e) {
            throw InputError(path_, std::string("cannot decode the text: ") + e.what());
        }
        text_ = std::move(decoded.utf8);
        file_.encoding = decoded.encoding;
        lines_ = splitLines(text_);
    }

    [[noreturn]] void fail(std::size_t line, const std::string& what) const {
        throw InputError(path_, line, what);
    }
    void warn(std::size_t line, std::string message) {
        file_.warnings.push_back({line, std::move(message)});
    }

    bool isLas3() const { return file_.version.starts_with("3"); }

    Kind kindOf(std::string_view title) const {
        if (title.empty())
            return Kind::Extra;
        if (isLas3()) {
            // LAS 3.0 names its sections; the log data set is ~Log_Definition / ~Log_Data.
            std::string name = toLowerAscii(title.substr(0, title.find_first_of(" \t|[")));
            if (name.starts_with("v"))
                return Kind::Version;
            if (name.starts_with("w"))
                return Kind::Well;
            if (name == "parameter" || name == "log_parameter" || name == "p")
                return Kind::Parameter;
            if (name == "curve" || name == "log_definition" || name == "c")
                return Kind::Curve;
            if (name == "ascii" || name == "log_data" || name == "a")
                return Kind::Data;
            if (name == "other" || name == "o")
                return Kind::Other;
            return Kind::Extra;
        }
        switch (toLowerAscii(title.front())) {
            case 'v':
                return Kind::Version;
            case 'w':
                return Kind::Well;
            case 'c':
                return Kind::Curve;
            case 'p':
                return Kind::Parameter;
            case 'o':
                return Kind::Other;
            case 'a':
                return Kind::Data;
            default:
                return Kind::Extra;
        }
    }

    LasSection* sectionOf(Kind kind) {
        switch (kind) {
            case Kind::Version:
                return &file_.versionSection;
            case Kind::Well:
                return &file_.wellSection;
            case Kind::Curve:
                return &file_.curveSection;
            case Kind::Parameter:
                return &file_.parameterSection;
            case Kind::Other:
                return &file_.otherSection;
            case Kind::Data:
                return &file_.dataSection;
            default:
                return nullptr;
        }
    }

    /// One line of the file, in order: section lines, header items, text, data. In streaming mode
    /// a data line is parsed at once, otherwise it is kept until the header is interpreted.
    void sectionLine(const TextLine& line) {
        const std::string_view t = trim(line.text);
        if (t.starts_with("~")) {
            sawSection_ = true;
            if (kind_ == Kind::Data)
                dataDone_ = true;
            const std::string_view title = trim(t.substr(1));
            kind_ = kindOf(title);
            if (dataDone_ && kind_ != Kind::Extra) {
                if (!isLas3())
                    warn(line.number, "a section after ~A, kept as text");
                kind_ = Kind::Extra;
            }
            section_ = sectionOf(kind_);
            if (section_ != nullptr && section_->present()) {
                if (kind_ == Kind::Data) {
                    warn(line.number, "a second ~A section, kept as text");
                    kind_ = Kind::Extra;
                    section_ = nullptr;
                } else {
                    warn(line.number, "a second ~" + std::string(title.substr(0, 1)) +
                                          " section, its lines added to the first");
                }
            } else if (section_ != nullptr) {
                section_->title = std::string(title);
                section_->line = line.number;
            }
            if (kind_ == Kind::Extra) {
                file_.extraSections.push_back({std::string(title), line.number, {}, {}});
                section_ = &file_.extraSections.back();
            }
            return;
        }
        switch (kind_) {
            case Kind::None:
                if (t.empty() || t.starts_with("#"))
                    return;
                fail(line.number,
                     "not a LAS file: text before the first '~' section (a LAS file begins "
                     "with ~VERSION)");
            case Kind::Version:
            case Kind::Well:
            case Kind::Curve:
            case Kind::Parameter:
                if (t.empty() || t.starts_with("#"))
                    return;
                addItem(kind_, *section_, line);
                break;
            case Kind::Other:
            case Kind::Extra:
                if (!section_->text.empty())
                    section_->text += '\n';
                section_->text += std::string(line.text);
                break;
            case Kind::Data:
                if (streaming_)
                    dataLine(line.text, line.number);
                else
                    dataLines_.push_back(line);
                break;
        }
    }

    void checkSawSection() const {
        if (!sawSection_) {
            fail(lines_.empty() ? 0 : 1,
                 "not a LAS file: no '~' section (a LAS file begins with ~VERSION)");
        }
    }

    /// "MNEM.UNIT VALUE : DESCRIPTION", split at the first '.', the first blank after it and the
    /// last ':' (LAS 2.0, section 3.1). Nothing for a line with neither '.' nor ':'.
    std::optional<LasHeaderItem> splitItem(std::string_view text, std::size_t lineNo) const {
        std::string_view s = trim(text);
        const auto lastColon = s.rfind(':');
        const std::string_view head = s.substr(0, lastColon);
        // Mending of lasio: ".ILM .OHMM" is the mnemonic ILM with a stray leading point.
        if (s.size() > 1 && s[0] == '.' && !isBlank(s[1]) &&
            head.find('.', 1) != std::string_view::npos)
            s.remove_prefix(1);
        auto dot = s.find('.');
        const auto firstColon = s.find(':');
        if (dot == std::string_view::npos || firstColon < dot) {
            if (firstColon == std::string_view::npos)
                return std::nullopt;
            // Mending of lasio: "HOLE NUMBER :hole" has no '.', so no unit and no value.
            LasHeaderItem item;
            item.line = lineNo;
            item.originalMnemonic = std::string(trim(s.substr(0, firstColon)));
            item.description = std::string(trim(s.substr(firstColon + 1)));
            return item;
        }
        // Mending of lasio: "Cond..MS/M" is the mnemonic "Cond." with the unit MS/M.
        const auto dd = s.find("..");
        if (dd != std::string_view::npos && dd >= dot && s.find(':') > dd &&
            s.substr(0, dd).find("  ") == std::string_view::npos &&
            s.substr(0, dd).find('\t') == std::string_view::npos)
            dot = dd + 1;
        LasHeaderItem item;
        item.line = lineNo;
        item.originalMnemonic = std::string(trim(s.substr(0, dot)));
        std::string_view rest = s.substr(dot + 1);
        const auto unitEnd = std::min(rest.find_first_of(" \t"), rest.size());
        std::string_view unit = rest.substr(0, unitEnd);
        rest = rest.substr(unitEnd);
        const auto colon = rest.rfind(':');
        if (colon != std::string_view::npos) {
            item.value = std::string(trim(rest.substr(0, colon)));
            item.description = std::string(trim(rest.substr(colon + 1)));
        } else if (const auto unitColon = unit.rfind(':'); unitColon != std::string_view::npos) {
            // "DEPT.M:DEPTH": no blank, so the last colon lies inside what looked like the unit
            item.description = std::string(trim(unit.substr(unitColon + 1)));
            item.value = std::string(trim(rest));
            unit = unit.substr(0, unitColon);
        } else {
            item.value = std::string(trim(rest));
        }
        if (unit.size() >= 2 && ((unit.front() == '[' && unit.back() == ']') ||
                                 (unit.front() == '(' && unit.back() == ')')))
            unit = unit.substr(1, unit.size() - 2);
        item.unit = std::string(unit);
        return item;
    }

    void addItem(Kind kind, LasSection& section, const TextLine& line) {
        auto item = splitItem(line.text, line.number);
        if (!item) {
            if (kind == Kind::Curve)
                fail(line.number,
                     "curve line without '.' or ':': '" + std::string(trim(line.text)) + "'");
            warn(line.number,
                 "header line without '.' or ':', ignored: '" + std::string(trim(line.text)) + "'");
            return;
        }
        if (item->originalMnemonic.empty())
            item->originalMnemonic = "UNKNOWN";
        std::map<std::string, int>& seen = seen_[&section];
        const int n = ++seen[toLowerAscii(item->originalMnemonic)];
        item->mnemonic =
            n == 1 ? item->originalMnemonic : item->originalMnemonic + ":" + std::to_string(n);
        if (n == 2)
            warn(line.number, "mnemonic '" + item->originalMnemonic + "' repeated; read as '" +
                                  item->mnemonic + "'");
        if (kind == Kind::Version && file_.version.empty() &&
            toLowerAscii(item->originalMnemonic) == "vers")
            file_.version = item->value;  // decides how later section names are read
        section.items.push_back(std::move(*item));
    }

    void interpretHeader() {
        const LasSection& v = file_.versionSection;
        if (!v.present())
            warn(0, "no ~V section; read as LAS 2.0");
        if (const LasHeaderItem* vers = v.find("VERS")) {
            const auto number = parseDouble(vers->value);
            if (!number || (*number != 1.2 && *number != 2.0 && *number != 2.1 && *number != 3.0))
                warn(vers->line, "VERS '" + vers->value + "' is not 1.2, 2.0 or 3.0");
        } else if (v.present()) {
            warn(v.line, "no VERS item; read as LAS 2.0");
        }
        if (const LasHeaderItem* wrap = v.find("WRAP")) {
            const std::string w = toLowerAscii(wrap->value);
            if (w == "yes")
                file_.wrapped = true;
            else if (w != "no")
                warn(wrap->line, "WRAP '" + wrap->value + "' is neither YES nor NO; read as NO");
        } else if (v.present()) {
            warn(v.line, "no WRAP item; read as WRAP NO");
        }
        if (isLas3()) {
            if (const LasHeaderItem* dlm = v.find("DLM")) {
                const std::string d = toLowerAscii(dlm->value);
                if (d == "comma")
                    delimiter_ = ',';
                else if (d == "tab")
                    delimiter_ = '\t';
                else if (d != "space" && !d.empty())
                    warn(dlm->line, "DLM '" + dlm->value + "' unknown; read as SPACE");
            }
        }
        if (!file_.curveSection.present())
            fail(0, "missing ~C (curve information) section");
        if (file_.curveSection.items.empty())
            fail(file_.curveSection.line, "the ~C section lists no curves");
        if (!file_.dataSection.present())
            fail(0, "missing ~A (data) section");
        for (const LasHeaderItem& item : file_.curveSection.items) {
            LasCurve curve;
            curve.info = item;
            file_.curves.push_back(std::move(curve));
            isText_.push_back(isLas3() &&
                              toLowerAscii(item.description).find("{s}") != std::string::npos);
        }
    }

    void detectDecimalMark(const std::vector<TextLine>& dataLines) {
        using DM = LasReadOptions::DecimalMark;
        if (options_.decimalMark == DM::Comma) {
            commaDecimal_ = true;
        } else if (options_.decimalMark == DM::Detect && delimiter_ != ',') {
            // Blank-delimited data with "123,45" and no comma used otherwise: decimal commas.
            bool decimalComma = false;
            bool otherComma = false;
            for (const TextLine& line : dataLines) {
                if (line.text.find(',') == std::string_view::npos)
                    continue;  // the common line: nothing to tokenise
                forEachBlankToken(line.text, [&](std::string_view token) {
                    if (token.find(',') == std::string_view::npos)
                        return;
                    (isDecimalCommaNumber(token) ? decimalComma : otherComma) = true;
                });
                if (otherComma)
                    break;
            }
            commaDecimal_ = decimalComma && !otherComma;
            if (otherComma && delimiter_ == ' ') {
                delimiter_ = ',';
                warn(file_.dataSection.line, "the data are comma-delimited");
            }
        }
        if (commaDecimal_)
            file_.decimalMark = ',';
    }

    template <class F>
    static void forEachBlankToken(std::string_view text, F&& f) {
        std::size_t i = 0;
        while (i < text.size()) {
            while (i < text.size() && isBlank(text[i]))
                ++i;
            const std::size_t start = i;
            while (i < text.size() && !isBlank(text[i]))
                ++i;
            if (i > start)
                f(text.substr(start, i - start));
        }
    }

    std::vector<std::string> tokens(std::string_view text) const {
        std::vector<std::string> out;
        if (delimiter_ == ' ') {
            forEachBlankToken(text, [&](std::string_view t) { out.emplace_back(t); });
            return out;
        }
        // ',' (blanks around the commas allowed) or '\t'; a trailing delimiter ends the row.
        std::string_view rest = trim(text);
        while (!rest.empty()) {
            const auto d = rest.find(delimiter_);
            out.emplace_back(trim(rest.substr(0, d)));
            if (d == std::string_view::npos)
                break;
            rest = rest.substr(d + 1);
            if (delimiter_ == ',' && trim(rest).empty())
                break;
        }
        return out;
    }

    /// A token that neither parses nor stands for a missing value: split run-on numbers.
    bool mendRunOn(std::vector<std::string>& row, std::size_t lineNo) {
        if (!options_.splitRunOnNumbers)
            return false;
        bool changed = false;
        std::vector<std::string> out;
        for (const std::string& token : row) {
            if (isNullWord(token) || parseDouble(token) ||
                (commaDecimal_ && isDecimalCommaNumber(token))) {
                out.push_back(token);
            } else if (auto parts = splitRunOnMinus(token)) {
                out.insert(out.end(), parts->begin(), parts->end());
                changed = true;
                ++runOnSplit_;
                if (runOnSplit_ == 1)
                    warn(lineNo, "run-on numbers '" + token + "' split at the minus sign");
            } else if (isRunOnPoints(token)) {
                out.insert(out.end(), {"NaN", "NaN"});
                changed = true;
                ++runOnLost_;
                if (runOnLost_ == 1)
                    warn(lineNo, "run-on numbers '" + token +
                                     "' cannot be split; read as two "
                                     "missing values");
            } else {
                out.push_back(token);
            }
        }
        if (changed)
            row = std::move(out);
        return changed;
    }

    double value(const std::string& token, std::size_t curve, std::size_t lineNo) const {
        if (isNullWord(token))
            return kNaN;
        std::optional<double> v = parseDouble(token);
        if (!v && commaDecimal_ && isDecimalCommaNumber(token)) {
            std::string t = token;
            std::replace(t.begin(), t.end(), ',', '.');
            v = parseDouble(t);
        }
        if (!v) {
            fail(lineNo, "curve '" + file_.curves[curve].info.mnemonic + "': '" + token +
                             "' is not a number");
        }
        if (std::isinf(*v))
            return kNaN;  // INF is one of the NULL variants
        if (hasNull_ && *v == nullValue_)
            return kNaN;  // compared as numbers: -999.2500 is -999.25
        return *v;
    }

    void addRow(std::vector<std::string>& row, std::size_t lineNo) {
        file_.rowLines.add(file_.curves[0].values.size(), lineNo);
        for (std::size_t k = 0; k < row.size(); ++k) {
            LasCurve& curve = file_.curves[k];
            if (isText_[k]) {
                curve.text.push_back(row[k]);
                curve.values.push_back(isNullWord(row[k]) ? kNaN
                                                          : parseDouble(row[k]).value_or(kNaN));
            } else {
                curve.values.push_back(value(row[k], k, lineNo));
            }
        }
    }

    /// After the header: the NULL value and what the fast path of dataLine may assume.
    void beginData() {
        if (const LasHeaderItem* null = file_.wellSection.find("NULL")) {
            file_.nullValue = file_.wellNumber("NULL").value_or(kNaN);
            hasNull_ = !std::isnan(file_.nullValue);
            nullValue_ = file_.nullValue;
            if (!hasNull_ && !trim(null->value).empty())
                warn(null->line, "NULL '" + null->value + "' is not a number; ignored");
        } else {
            warn(file_.wellSection.line, "no NULL item: no value stands for missing data");
        }
        fastRows_ = !file_.wrapped && delimiter_ == ' ' &&
                    std::find(isText_.begin(), isText_.end(), true) == isText_.end();
        numberFormat_ =
            fast_float::parse_options(fast_float::chars_format::general, commaDecimal_ ? ',' : '.');
        rowValues_.resize(file_.curves.size());
    }

    /// The common row: exactly one plain number per curve, blank-delimited. Nothing is stored
    /// unless the whole row reads so; anything else (NULL words, run-on numbers, a '+' sign, a
    /// wrong count) is left to the general path and its messages.
    bool fastRow(std::string_view text, std::size_t lineNo) {
        const char* p = text.data();
        const char* const end = p + text.size();
        const std::size_t n = rowValues_.size();
        for (std::size_t k = 0; k < n; ++k) {
            while (p < end && isBlank(*p))
                ++p;
            if (p == end)
                return false;
            double v = 0.0;
            const auto r = fast_float::from_chars_advanced(p, end, v, numberFormat_);
            if (r.ec != std::errc() || (r.ptr != end && !isBlank(*r.ptr)) || !std::isfinite(v))
                return false;
            rowValues_[k] = v;
            p = r.ptr;
        }
        while (p < end && isBlank(*p))
            ++p;
        if (p != end)
            return false;
        file_.rowLines.add(file_.curves[0].values.size(), lineNo);
        for (std::size_t k = 0; k < n; ++k) {
            const double v = rowValues_[k];
            file_.curves[k].values.push_back(hasNull_ && v == nullValue_ ? kNaN : v);
        }
        return true;
    }

    void dataLine(std::string_view text, std::size_t lineNo) {
        if (fastRows_ && fastRow(text, lineNo))
            return;
        const std::string_view t = trim(text);
        if (t.empty() || t.starts_with("#"))
            return;
        const std::size_t n = file_.curves.size();
        std::vector<std::string> row = tokens(text);
        if (!file_.wrapped) {
            if (row.size() != n && !(mendRunOn(row, lineNo) && row.size() == n)) {
                fail(lineNo, "expected " + std::to_string(n) + " values (one per curve), found " +
                                 std::to_string(row.size()));
            }
            addRow(row, lineNo);
            return;
        }
        mendRunOn(row, lineNo);
        if (record_.empty())
            recordLine_ = lineNo;
        record_.insert(record_.end(), row.begin(), row.end());
        if (record_.size() > n) {
            fail(lineNo, "wrapped record from line " + std::to_string(recordLine_) + ": expected " +
                             std::to_string(n) + " values, found " +
                             std::to_string(record_.size()));
        }
        if (record_.size() == n) {
            addRow(record_, recordLine_);
            record_.clear();
        }
    }

    void finishData() {
        if (!record_.empty()) {
            fail(recordLine_, "wrapped record incomplete at the end of the data: expected " +
                                  std::to_string(file_.curves.size()) + " values, found " +
                                  std::to_string(record_.size()));
        }
        if (runOnSplit_ > 1 || runOnLost_ > 1) {
            warn(0, "run-on numbers on " + std::to_string(runOnSplit_ + runOnLost_) +
                        " values in all");
        }
        if (file_.rowCount() == 0)
            warn(file_.dataSection.line, "the ~A section holds no data");
        checkIndexRange();
    }

    void checkIndexRange() {
        if (file_.rowCount() == 0)
            return;
        const std::vector<double>& index = file_.curves.front().values;
        const double step = std::fabs(file_.wellNumber("STEP").value_or(0.0));
        const auto check = [&](const char* mnemonic, double actual, const char* which) {
            const LasHeaderItem* item = file_.wellSection.find(mnemonic);
            const auto declared = file_.wellNumber(mnemonic);
            if (item == nullptr || !declared || std::isnan(actual))
                return;
            const double tolerance = std::max(1e-9 * std::max(1.0, std::fabs(*declared)),
                                              std::isfinite(step) ? 1e-3 * step : 0.0);
            if (std::fabs(actual - *declared) > tolerance) {
                std::ostringstream msg;
                msg << mnemonic << " " << item->value << " differs from the " << which
                    << " index value " << actual;
                warn(item->line, msg.str());
            }
        };
        check("STRT", index.front(), "first");
        check("STOP", index.back(), "last");
    }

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
    fast_float::parse_options numberFormat_;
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
};

}  // namespace

LasFile parseLas(std::string_view bytes, const std::string& path, const LasReadOptions& options) {
    return Parser(path, options).parse(bytes);
}

namespace {

constexpr std::size_t kDefaultChunk = std::size_t{1} << 20;

struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
};
using FilePtr = std::unique_ptr<std::FILE, FileCloser>;

/// Appends up to n bytes of f to buffer; the number read.
std::size_t readMore(std::FILE* f, std::string& buffer, std::size_t n, const std::string& path) {
    const std::size_t old = buffer.size();
    buffer.resize(old + n);
    const std::size_t got = std::fread(buffer.data() + old, 1, n, f);
    buffer.resize(old + got);
    if (got < n && std::ferror(f))
        throw InputError(path, "cannot read the file");
    return got;
}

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
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw InputError(path, "is a directory, not a file");
    FilePtr f(std::fopen(path.c_str(), "rb"));
    if (!f)
        throw InputError(path, "cannot open the file");
    const auto fileSize = std::filesystem::file_size(path, ec);

    // The header, up to the end of the ~A line, and the first chunk of data after it.
    std::string buffer;
    std::optional<std::size_t> dataStart;
    bool atEnd = false;
    while (!dataStart && !atEnd) {
        atEnd = readMore(f.get(), buffer, chunk, path) < chunk;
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
    Parser parser(path, options);
    if (!asciiCompatible || !parser.streamHeader(std::string_view(buffer).substr(0, *dataStart))) {
        while (!atEnd)
            atEnd = readMore(f.get(), buffer, chunk, path) < chunk;
        return parseLas(buffer, path, options);
    }

    // The data, streamed: the first chunk's lines decide the decimal mark and the row estimate.
    buffer.erase(0, *dataStart);
    std::size_t consumed = *dataStart;
    const std::size_t detect = std::max<std::size_t>(detectBytes, 1);
    while (buffer.size() < detect && !atEnd) {
        const std::size_t want = std::min(chunk, detect - buffer.size());
        atEnd = readMore(f.get(), buffer, want, path) < want;
    }
    std::size_t number = parser.firstDataLine();
    std::vector<TextLine> first;
    std::size_t used =
        forEachLine(buffer, number, atEnd, [&](const TextLine& line) { first.push_back(line); });
    parser.streamFirstLines(first);
    consumed += used;
    if (!atEnd && used > 0 && !ec && fileSize > consumed) {
        const double rowsPerByte =
            static_cast<double>(parser.rowsSoFar()) / static_cast<double>(used);
        parser.reserveRows(parser.rowsSoFar() +
                           static_cast<std::size_t>(rowsPerByte * 1.02 *
                                                    static_cast<double>(fileSize - consumed)) +
                           16);
    }
    while (!atEnd) {
        buffer.erase(0, used);
        atEnd = readMore(f.get(), buffer, chunk, path) < chunk;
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
