#pragma once
// What a reader noticed in a file and read on despite (shared/spec/raw-log.md "Bad files", cli.md
// "Warnings"): the file, the line, a stable kind, the values the wording takes, the stable English
// text, and the sample's time where one applies. The CLI prints them
// ("FILE:LINE: warning: what"), result.json lists them, the passport's QC section and the desktop's
// messages word them in the user's language (text/Wording.h) from the kind and its values.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace apsida::io {

/// Every kind of warning; each comment gives its values, in order.
enum class WarningKind : std::uint8_t {
    // The LAS reader: the header.
    NoVersionSection,   ///< {}: no ~V section, read as LAS 2.0
    NoVersItem,         ///< {}
    UnknownVersion,     ///< {VERS as written}
    NoWrapItem,         ///< {}
    UnknownWrap,        ///< {WRAP as written}
    UnknownDelimiter,   ///< {DLM as written}
    SectionAfterData,   ///< {}: kept as text
    SecondDataSection,  ///< {}: kept as text
    SecondSection,      ///< {the section's letter}: its lines added to the first
    StrayHeaderLine,    ///< {the line}: without '.' or ':', ignored
    RepeatedMnemonic,   ///< {the mnemonic, read as}
    // The LAS reader: the data.
    CommaDelimited,       ///< {}
    RunOnSplit,           ///< {the token}: split at the minus sign
    RunOnLost,            ///< {the token}: cannot be split, read as two missing values
    RunOnTotal,           ///< {count}: run-on numbers in all
    NullNotNumber,        ///< {NULL as written}: ignored
    NoNull,               ///< {}: no value stands for missing data
    NoData,               ///< {}: the ~A section holds no data
    StartMismatch,        ///< {STRT as written, the first index value}
    StopMismatch,         ///< {STOP as written, the last index value}
    NumberOverflow,       ///< {the curve, the token}: beyond the range of a double, read as missing
    NumberOverflowTotal,  ///< {count}: numbers beyond the range of a double in all
    LastRowCut,           ///< {values found, values expected}: the file ends inside it; dropped
    // The raw-log profile.
    TimeNotFirst,         ///< {}: TIME is not the first curve
    TemperatureUnusable,  ///< {}: curve TEMP has no usable sample
    TimeGap,              ///< {the step s, the median step s}: before this row
    TimeGapsTotal,        ///< {count, reported}
    TimeRepeated,         ///< {the time s, the line of the row kept}: the row is dropped
    TimeRepeatedTotal,    ///< {count, reported}
    // A run.
    OverrideUnknownStation,  ///< {the station (1-based), the stations the log has}
    TruthUnreadable,         ///< {the truth file's error}: the file beside the log is ignored
};

/// The stable code of a kind ("time-repeated"): result.json, scripts, the CLI's lines.
std::string_view warningCode(WarningKind kind);
/// Every kind, in order (tests: every kind has a code and a wording).
std::span<const WarningKind> allWarningKinds();
/// The kind's English with its values: the text of result.json and of the CLI in English.
std::string warningEnglish(WarningKind kind, std::span<const std::string> values);

struct Warning {
    std::string file;      ///< the file it is about, as it was given
    std::size_t line = 0;  ///< 1-based; 0 where no line applies
    WarningKind kind = WarningKind::NoVersionSection;
    std::vector<std::string> values;  ///< the kind's values as text (numbers without a locale)
    std::string text;                 ///< warningEnglish(kind, values)
    std::optional<double> time;       ///< the sample's time [s] where one applies

    /// A warning with its English filled in.
    static Warning make(std::string file, std::size_t line, WarningKind kind,
                        std::vector<std::string> values = {},
                        std::optional<double> time = std::nullopt);
};

/// "FILE:LINE: warning: text" ("FILE: warning: text" for line 0): the CLI's line (cli.md).
std::string warningLine(const Warning& warning, std::string_view text);

/// A number as warnings write it: `digits` significant digits (as an ostream writes it), no locale.
std::string warningNumber(double value, int digits = 6);

}  // namespace apsida::io
