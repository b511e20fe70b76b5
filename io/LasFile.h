#pragma once
// A LAS file as read (CWLS Log ASCII Standard 2.0; 1.2 alike; 3.0 as far as the header and the
// first data set): the header sections as items, the curves with their data, the free text, and
// what the reader noticed but did not refuse. All text is UTF-8. See io/LasReader.h.

#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "Warning.h"

namespace apsida::io {

/// One header line "MNEM.UNIT VALUE : DESCRIPTION".
struct LasHeaderItem {
    std::string mnemonic;  ///< unique within its section: a repeat of "GR" becomes "GR:2", ...
    std::string originalMnemonic;  ///< as written (empty mnemonics read "UNKNOWN")
    std::string unit;              ///< enclosing brackets removed: "[M]" reads "M"
    std::string value;
    std::string description;
    std::size_t line = 0;  ///< 1-based line in the file
};

struct LasSection {
    std::string title;     ///< the section line after the '~', e.g. "WELL INFORMATION BLOCK"
    std::size_t line = 0;  ///< line of the '~' line; 0 when the file has no such section
    std::vector<LasHeaderItem> items;  ///< ~V ~W ~C ~P: the header lines
    std::string text;  ///< ~O and sections the reader does not interpret: the lines, '\n'-joined

    [[nodiscard]] bool present() const { return line > 0; }
    /// The item by mnemonic (case-insensitive), if any.
    [[nodiscard]] const LasHeaderItem* find(std::string_view mnemonic) const;

    /// ASCII case-insensitive equality (mnemonics).
    static bool equalsIgnoreCase(std::string_view a, std::string_view b);
};

struct LasCurve {
    LasHeaderItem info;             ///< its ~C line (value holds the API code, if any)
    std::vector<double> values;     ///< one per data row; NaN where missing (NULL and its variants)
    std::vector<std::string> text;  ///< LAS 3.0 string channels ({S}) only: the cells as written
};

/// The source line of each data row, kept cheaply: consecutive rows on consecutive lines make one
/// run, so a file without blank or comment lines in its data costs one entry.
class LasRowLines {
  public:
    /// Records row (0, 1, 2, ... in order) as read from line.
    void add(std::size_t row, std::size_t line) {
        if (!runs_.empty() && line - runs_.back().line == row - runs_.back().row)
            return;
        runs_.push_back({row, line});
    }
    /// The 1-based line of row; 0 when no row was recorded.
    [[nodiscard]] std::size_t lineOf(std::size_t row) const;
    [[nodiscard]] std::size_t runCount() const { return runs_.size(); }

  private:
    struct Run {
        std::size_t row = 0;
        std::size_t line = 0;
    };
    std::vector<Run> runs_;
};

struct LasFile {
    std::string path;
    std::string
        encoding;         ///< iconv name of the source encoding, e.g. "UTF-8", "UTF-16LE", "CP1251"
    std::string version;  ///< VERS as written, e.g. "2.0"
    bool wrapped = false;    ///< WRAP. YES
    char decimalMark = '.';  ///< ',' when the data use comma decimal marks
    double nullValue = std::numeric_limits<double>::quiet_NaN();  ///< NaN: no NULL declared

    LasSection versionSection;              ///< ~V
    LasSection wellSection;                 ///< ~W
    LasSection curveSection;                ///< ~C (its items are also each curve's info)
    LasSection parameterSection;            ///< ~P
    LasSection otherSection;                ///< ~O (text)
    LasSection dataSection;                 ///< ~A (title and line only)
    std::vector<LasSection> extraSections;  ///< any other section, kept as text

    std::vector<LasCurve> curves;   ///< in file order; the first is the index
    LasRowLines rowLines;           ///< the line of each data row (of its first line when wrapped)
    std::vector<Warning> warnings;  ///< what was mended or read on despite (io/Warning.h)

    [[nodiscard]] std::size_t rowCount() const {
        return curves.empty() ? 0 : curves[0].values.size();
    }
    /// The curve by mnemonic (case-insensitive; "GR:2" for the second GR), if any.
    [[nodiscard]] const LasCurve* curve(std::string_view mnemonic) const;
    /// A ~W value as a number (STRT, STOP, STEP, NULL, LATI, ...), if present and numeric.
    [[nodiscard]] std::optional<double> wellNumber(std::string_view mnemonic) const {
        return numberOf(wellSection.find(mnemonic));
    }
    [[nodiscard]] std::optional<double> parameterNumber(std::string_view mnemonic) const {
        return numberOf(parameterSection.find(mnemonic));
    }

  private:
    [[nodiscard]] std::optional<double> numberOf(const LasHeaderItem* item) const;
};

}  // namespace apsida::io
