// The ~A section of a LAS file (io/LasParser.h): the decimal mark detected from the data, rows
// split into tokens (blanks, or the 3.0 delimiter), NULL words and run-on numbers mended, wrapped
// records joined, each value parsed (a fast path for the common plain row), and the checks at the
// end (an incomplete record, STRT/STOP against the index).

#include <algorithm>
#include <cmath>
#include <system_error>

#include "LasParser.h"
#include "NumberParsing.h"

namespace apsida::io::detail {

namespace {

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

}  // namespace

template <class F>
void LasParser::forEachBlankToken(std::string_view text, F&& f) {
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

void LasParser::detectDecimalMark(const std::vector<TextLine>& dataLines) {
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
            warn(file_.dataSection.line, WarningKind::CommaDelimited);
        }
    }
    if (commaDecimal_)
        file_.decimalMark = ',';
}

std::vector<std::string> LasParser::tokens(std::string_view text) const {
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
bool LasParser::mendRunOn(std::vector<std::string>& row, std::size_t lineNo) {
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
                warn(lineNo, WarningKind::RunOnSplit, {token});
        } else if (isRunOnPoints(token)) {
            out.insert(out.end(), {"NaN", "NaN"});
            changed = true;
            ++runOnLost_;
            if (runOnLost_ == 1)
                warn(lineNo, WarningKind::RunOnLost, {token});
        } else {
            out.push_back(token);
        }
    }
    if (changed)
        row = std::move(out);
    return changed;
}

void LasParser::noteOverflow(std::size_t curve, std::string_view token, std::size_t lineNo) {
    if (++overflows_ <= kOverflowsReported)
        warn(lineNo, WarningKind::NumberOverflow,
             {file_.curves[curve].info.mnemonic, std::string(token)});
}

void LasParser::failShortRow() const {
    fail(shortRowLine_, "expected " + std::to_string(file_.curves.size()) +
                            " values (one per curve), found " + std::to_string(shortRowFound_));
}

double LasParser::value(const std::string& token, std::size_t curve, std::size_t lineNo) {
    if (isNullWord(token))
        return kNaN;
    std::optional<double> v = parseDouble(token);
    if (!v && commaDecimal_ && isDecimalCommaNumber(token)) {
        std::string t = token;
        std::replace(t.begin(), t.end(), ',', '.');
        v = parseDouble(t);
    }
    if (!v) {
        fail(lineNo,
             "curve '" + file_.curves[curve].info.mnemonic + "': '" + token + "' is not a number");
    }
    if (std::isinf(*v)) {
        // The words INF, INFINITY are NULL variants (isNullWord above): this is a well-formed
        // number beyond the range of a double, such as 1e400. Read as missing, with a warning.
        noteOverflow(curve, token, lineNo);
        return kNaN;
    }
    if (hasNull_ && *v == nullValue_)
        return kNaN;  // compared as numbers: -999.2500 is -999.25
    return *v;
}

void LasParser::addRow(std::vector<std::string>& row, std::size_t lineNo) {
    file_.rowLines.add(file_.curves[0].values.size(), lineNo);
    for (std::size_t k = 0; k < row.size(); ++k) {
        LasCurve& curve = file_.curves[k];
        if (isText_[k]) {
            curve.text.push_back(row[k]);
            curve.values.push_back(isNullWord(row[k]) ? kNaN : parseDouble(row[k]).value_or(kNaN));
        } else {
            curve.values.push_back(value(row[k], k, lineNo));
        }
    }
}

/// After the header: the NULL value and what the fast path of dataLine may assume.
void LasParser::beginData() {
    if (const LasHeaderItem* null = file_.wellSection.find("NULL")) {
        file_.nullValue = file_.wellNumber("NULL").value_or(kNaN);
        hasNull_ = !std::isnan(file_.nullValue);
        nullValue_ = file_.nullValue;
        if (!hasNull_ && !trim(null->value).empty())
            warn(null->line, WarningKind::NullNotNumber, {null->value});
    } else {
        warn(file_.wellSection.line, WarningKind::NoNull);
    }
    fastRows_ = !file_.wrapped && delimiter_ == ' ' &&
                std::find(isText_.begin(), isText_.end(), true) == isText_.end();
    plain_.curves = file_.curves.size();
    plain_.number =
        fast_float::parse_options(fast_float::chars_format::general, commaDecimal_ ? ',' : '.');
    plain_.hasNull = hasNull_;
    plain_.nullValue = nullValue_;
    rowValues_.resize(file_.curves.size());
}

bool parsePlainRow(const PlainRowFormat& format, std::string_view text, double* out) {
    const char* p = text.data();
    const char* const end = p + text.size();
    for (std::size_t k = 0; k < format.curves; ++k) {
        while (p < end && isBlank(*p))
            ++p;
        if (p == end)
            return false;
        double v = 0.0;
        if (const char* next = parsePlainDecimal(p, end, format.number.decimal_point, v)) {
            p = next;
        } else {
            const auto r = fast_float::from_chars_advanced(p, end, v, format.number);
            if (r.ec != std::errc() || (r.ptr != end && !isBlank(*r.ptr)) || !std::isfinite(v))
                return false;
            p = r.ptr;
        }
        out[k] = format.hasNull && v == format.nullValue ? kNaN : v;
    }
    while (p < end && isBlank(*p))
        ++p;
    return p == end;
}

std::optional<PlainRowFormat> LasParser::plainRows() const {
    if (!streaming_ || !fastRows_ || shortRow_ || !record_.empty() || kind_ != Kind::Data ||
        dataDone_)
        return std::nullopt;
    return plain_;
}

void LasParser::appendPlainRows(std::vector<std::vector<double>>&& columns, std::size_t firstLine) {
    if (columns.empty() || columns.front().empty())
        return;
    file_.rowLines.add(file_.curves[0].values.size(), firstLine);
    for (std::size_t k = 0; k < columns.size(); ++k) {
        std::vector<double>& into = file_.curves[k].values;
        into.insert(into.end(), columns[k].begin(), columns[k].end());
        std::vector<double>().swap(columns[k]);  // its memory, not only its values
    }
}

/// The common row (parsePlainRow). Nothing is stored unless the whole row reads so; anything
/// else (NULL words, run-on numbers, a '+' sign, a wrong count) is left to the general path and
/// its messages.
bool LasParser::fastRow(std::string_view text, std::size_t lineNo) {
    if (!parsePlainRow(plain_, text, rowValues_.data()))
        return false;
    file_.rowLines.add(file_.curves[0].values.size(), lineNo);
    for (std::size_t k = 0; k < rowValues_.size(); ++k)
        file_.curves[k].values.push_back(rowValues_[k]);
    return true;
}

void LasParser::dataLine(std::string_view text, std::size_t lineNo) {
    if (fastRows_ && !shortRow_ && fastRow(text, lineNo))
        return;
    const std::string_view t = trim(text);
    if (t.empty() || t.starts_with("#"))
        return;
    if (shortRow_)
        failShortRow();  // a row follows the short one: it is not the last, cut by the file's end
    const std::size_t n = file_.curves.size();
    std::vector<std::string> row = tokens(text);
    if (!file_.wrapped) {
        if (row.size() != n && !(mendRunOn(row, lineNo) && row.size() == n)) {
            if (row.size() > n) {
                fail(lineNo, "expected " + std::to_string(n) + " values (one per curve), found " +
                                 std::to_string(row.size()));
            }
            // Too few: the last row of a recorder that stopped inside it, if no row follows.
            shortRow_ = true;
            shortRowLine_ = lineNo;
            shortRowFound_ = row.size();
            return;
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
                         std::to_string(n) + " values, found " + std::to_string(record_.size()));
    }
    if (record_.size() == n) {
        addRow(record_, recordLine_);
        record_.clear();
    }
}

void LasParser::finishData() {
    // The last row (or wrapped record) cut short because the file ends inside it: dropped.
    if (shortRow_) {
        warn(shortRowLine_, WarningKind::LastRowCut,
             {std::to_string(shortRowFound_), std::to_string(file_.curves.size())});
        shortRow_ = false;
    }
    if (!record_.empty()) {
        warn(recordLine_, WarningKind::LastRowCut,
             {std::to_string(record_.size()), std::to_string(file_.curves.size())});
        record_.clear();
    }
    if (runOnSplit_ > 1 || runOnLost_ > 1)
        warn(0, WarningKind::RunOnTotal, {std::to_string(runOnSplit_ + runOnLost_)});
    if (overflows_ > kOverflowsReported)
        warn(0, WarningKind::NumberOverflowTotal, {std::to_string(overflows_)});
    if (file_.rowCount() == 0)
        warn(file_.dataSection.line, WarningKind::NoData);
    checkIndexRange();
}

void LasParser::checkIndexRange() {
    if (file_.rowCount() == 0)
        return;
    const std::vector<double>& index = file_.curves.front().values;
    const double step = std::fabs(file_.wellNumber("STEP").value_or(0.0));
    const auto check = [&](const char* mnemonic, double actual, WarningKind kind) {
        const LasHeaderItem* item = file_.wellSection.find(mnemonic);
        const auto declared = file_.wellNumber(mnemonic);
        if (item == nullptr || !declared || std::isnan(actual))
            return;
        const double tolerance = std::max(1e-9 * std::max(1.0, std::fabs(*declared)),
                                          std::isfinite(step) ? 1e-3 * step : 0.0);
        if (std::fabs(actual - *declared) > tolerance)
            warn(item->line, kind, {item->value, warningNumber(actual)});
    };
    check("STRT", index.front(), WarningKind::StartMismatch);
    check("STOP", index.back(), WarningKind::StopMismatch);
}

/// Streaming, the first data lines: they decide the decimal mark, then are read.
void LasParser::streamFirstLines(const std::vector<TextLine>& lines) {
    detectDecimalMark(lines);
    beginData();
    for (const TextLine& line : lines)
        sectionLine(line);
}

}  // namespace apsida::io::detail
