#include "Warning.h"

#include <array>
#include <charconv>

namespace apsida::io {

namespace {

struct KindText {
    WarningKind kind;
    std::string_view code;     ///< stable: never rename one
    std::string_view english;  ///< "{i}" is value i
};

constexpr std::array<KindText, 31> kKinds{{
    {WarningKind::NoVersionSection, "no-version-section",
     "no ~VERSION (~V) section; read as LAS 2.0"},
    {WarningKind::NoVersItem, "no-vers-item", "no VERS item; read as LAS 2.0"},
    {WarningKind::UnknownVersion, "unknown-version", "VERS '{0}' is not 1.2, 2.0 or 3.0"},
    {WarningKind::NoWrapItem, "no-wrap-item", "no WRAP item; read as WRAP NO"},
    {WarningKind::UnknownWrap, "unknown-wrap", "WRAP '{0}' is neither YES nor NO; read as NO"},
    {WarningKind::UnknownDelimiter, "unknown-delimiter", "DLM '{0}' unknown; read as SPACE"},
    {WarningKind::SectionAfterData, "section-after-data", "a section after ~A, kept as text"},
    {WarningKind::SecondDataSection, "second-data-section", "a second ~A section, kept as text"},
    {WarningKind::SecondSection, "second-section",
     "a second ~{0} section, its lines added to the first"},
    {WarningKind::StrayHeaderLine, "stray-header-line",
     "header line without '.' or ':', ignored: '{0}'"},
    {WarningKind::RepeatedMnemonic, "repeated-mnemonic", "mnemonic '{0}' repeated; read as '{1}'"},
    {WarningKind::CommaDelimited, "comma-delimited", "the data are comma-delimited"},
    {WarningKind::RunOnSplit, "run-on-split", "run-on numbers '{0}' split at the minus sign"},
    {WarningKind::RunOnLost, "run-on-lost",
     "run-on numbers '{0}' cannot be split; read as two missing values"},
    {WarningKind::RunOnTotal, "run-on-total", "run-on numbers on {0} values in all"},
    {WarningKind::NullNotNumber, "null-not-number", "NULL '{0}' is not a number; ignored"},
    {WarningKind::NoNull, "no-null", "no NULL item: no value stands for missing data"},
    {WarningKind::NoData, "no-data", "the ~A section holds no data"},
    {WarningKind::StartMismatch, "start-mismatch",
     "STRT {0} differs from the first index value {1}"},
    {WarningKind::StopMismatch, "stop-mismatch", "STOP {0} differs from the last index value {1}"},
    {WarningKind::NumberOverflow, "number-overflow",
     "curve '{0}': '{1}' is beyond the range of a double; read as missing"},
    {WarningKind::NumberOverflowTotal, "number-overflow-total",
     "{0} numbers beyond the range of a double in all, read as missing"},
    {WarningKind::LastRowCut, "last-row-cut",
     "the last row has {0} of {1} values (the file ends inside it); dropped"},
    {WarningKind::TimeNotFirst, "time-not-first", "TIME is not the first curve (the index)"},
    {WarningKind::TemperatureUnusable, "temperature-unusable", "curve TEMP has no usable sample"},
    {WarningKind::TimeGap, "time-gap",
     "a gap in time of {0} s before this row (median step {1} s)"},
    {WarningKind::TimeGapsTotal, "time-gaps-total",
     "{0} gaps in time in all (the first {1} reported)"},
    {WarningKind::TimeRepeated, "time-repeated",
     "TIME {0} s repeats the previous row (line {1}); this row is dropped"},
    {WarningKind::TimeRepeatedTotal, "time-repeated-total",
     "{0} rows repeating the previous time dropped in all (the first {1} reported)"},
    {WarningKind::OverrideUnknownStation, "override-unknown-station",
     "an override for station {0}, which the log does not have ({1} stations); ignored"},
    {WarningKind::TruthUnreadable, "truth-unreadable",
     "the truth file beside the log is not read: {0}"},
}};

constexpr std::array<WarningKind, 31> kAll = [] {
    std::array<WarningKind, 31> out{};
    for (std::size_t i = 0; i < kKinds.size(); ++i)
        out[i] = kKinds[i].kind;
    return out;
}();

const KindText* find(WarningKind kind) {
    for (const KindText& k : kKinds)
        if (k.kind == kind)
            return &k;
    return nullptr;
}

}  // namespace

std::string_view warningCode(WarningKind kind) {
    const KindText* k = find(kind);
    return k ? k->code : std::string_view("unknown");
}

std::span<const WarningKind> allWarningKinds() {
    return kAll;
}

std::string warningEnglish(WarningKind kind, std::span<const std::string> values) {
    const KindText* k = find(kind);
    if (k == nullptr)
        return {};
    std::string out;
    const std::string_view p = k->english;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p[i] == '{' && i + 2 < p.size() && p[i + 2] == '}' && p[i + 1] >= '0' &&
            p[i + 1] <= '9') {
            const auto index = static_cast<std::size_t>(p[i + 1] - '0');
            if (index < values.size())
                out += values[index];
            i += 2;
            continue;
        }
        out += p[i];
    }
    return out;
}

Warning Warning::make(std::string file, std::size_t line, WarningKind kind,
                      std::vector<std::string> values, std::optional<double> time) {
    Warning w;
    w.file = std::move(file);
    w.line = line;
    w.kind = kind;
    w.values = std::move(values);
    w.text = warningEnglish(kind, w.values);
    w.time = time;
    return w;
}

std::string warningLine(const Warning& w, std::string_view text) {
    std::string out = w.file;
    if (w.line > 0)
        out += ':' + std::to_string(w.line);
    out += ": warning: ";
    out += text;
    return out;
}

std::string warningNumber(double value, int digits) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::general, digits);
    return std::string(buf, r.ptr);
}

}  // namespace apsida::io
