// The header of a LAS file (io/LasParser.h): the text decoded to UTF-8, split into lines and
// sections (~V ~W ~C ~P ~O ~A, others kept as text; LAS 3.0 by name), the header items split into
// mnemonic, unit, value and description, and the header interpreted (version, wrap, delimiter, the
// curves). Data lines are handed on to LasDataParser.cpp.

#include <algorithm>
#include <stdexcept>

#include "LasParser.h"
#include "NumberParsing.h"
#include "TextEncoding.h"

namespace apsida::io::detail {

void LasParser::decodeHeader(std::string_view bytes) {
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

Kind LasParser::kindOf(std::string_view title) const {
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

LasSection* LasParser::sectionOf(Kind kind) {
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
void LasParser::sectionLine(const TextLine& line) {
    const std::string_view t = trim(line.text);
    if (t.starts_with("~")) {
        sawSection_ = true;
        if (kind_ == Kind::Data)
            dataDone_ = true;
        const std::string_view title = trim(t.substr(1));
        kind_ = kindOf(title);
        if (dataDone_ && kind_ != Kind::Extra) {
            if (!isLas3())
                warn(line.number, WarningKind::SectionAfterData);
            kind_ = Kind::Extra;
        }
        section_ = sectionOf(kind_);
        if (section_ != nullptr && section_->present()) {
            if (kind_ == Kind::Data) {
                warn(line.number, WarningKind::SecondDataSection);
                kind_ = Kind::Extra;
                section_ = nullptr;
            } else {
                warn(line.number, WarningKind::SecondSection, {std::string(title.substr(0, 1))});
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

void LasParser::checkSawSection() const {
    if (!sawSection_) {
        fail(lines_.empty() ? 0 : 1,
             "not a LAS file: no '~' section (a LAS file begins with ~VERSION)");
    }
}

/// "MNEM.UNIT VALUE : DESCRIPTION", split at the first '.', the first blank after it and the
/// last ':' (LAS 2.0, section 3.1). Nothing for a line with neither '.' nor ':'.
std::optional<LasHeaderItem> LasParser::splitItem(std::string_view text, std::size_t lineNo) const {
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

void LasParser::addItem(Kind kind, LasSection& section, const TextLine& line) {
    auto item = splitItem(line.text, line.number);
    if (!item) {
        if (kind == Kind::Curve)
            fail(line.number,
                 "curve line without '.' or ':': '" + std::string(trim(line.text)) + "'");
        warn(line.number, WarningKind::StrayHeaderLine, {std::string(trim(line.text))});
        return;
    }
    if (item->originalMnemonic.empty())
        item->originalMnemonic = "UNKNOWN";
    std::map<std::string, int>& seen = seen_[&section];
    const int n = ++seen[toLowerAscii(item->originalMnemonic)];
    item->mnemonic =
        n == 1 ? item->originalMnemonic : item->originalMnemonic + ":" + std::to_string(n);
    if (n == 2)
        warn(line.number, WarningKind::RepeatedMnemonic, {item->originalMnemonic, item->mnemonic});
    if (kind == Kind::Version && file_.version.empty() &&
        toLowerAscii(item->originalMnemonic) == "vers")
        file_.version = item->value;  // decides how later section names are read
    section.items.push_back(std::move(*item));
}

void LasParser::interpretHeader() {
    const LasSection& v = file_.versionSection;
    if (!v.present())
        warn(0, WarningKind::NoVersionSection);
    if (const LasHeaderItem* vers = v.find("VERS")) {
        const auto number = parseDouble(vers->value);
        if (!number || (*number != 1.2 && *number != 2.0 && *number != 2.1 && *number != 3.0))
            warn(vers->line, WarningKind::UnknownVersion, {vers->value});
    } else if (v.present()) {
        warn(v.line, WarningKind::NoVersItem);
    }
    if (const LasHeaderItem* wrap = v.find("WRAP")) {
        const std::string w = toLowerAscii(wrap->value);
        if (w == "yes")
            file_.wrapped = true;
        else if (w != "no")
            warn(wrap->line, WarningKind::UnknownWrap, {wrap->value});
    } else if (v.present()) {
        warn(v.line, WarningKind::NoWrapItem);
    }
    if (isLas3()) {
        if (const LasHeaderItem* dlm = v.find("DLM")) {
            const std::string d = toLowerAscii(dlm->value);
            if (d == "comma")
                delimiter_ = ',';
            else if (d == "tab")
                delimiter_ = '\t';
            else if (d != "space" && !d.empty())
                warn(dlm->line, WarningKind::UnknownDelimiter, {dlm->value});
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

/// Streaming, first step: header holds the file up to the end of its ~A line, ASCII-
/// compatible. False when the file must be read whole after all (LAS 3.0 data sets).
bool LasParser::streamHeader(std::string_view header) {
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

}  // namespace apsida::io::detail
