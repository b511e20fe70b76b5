#pragma once
// A raw probe log as read from its LAS file (shared/spec/raw-log.md): core::RawLog in SI units,
// plus what reports and the writer need — the descriptive strings, the ~P items, the ~O text, the
// curves beyond the profile's, the warnings and the source line of every sample.

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "LasFile.h"
#include "core/base/RawLog.h"

namespace apsida::io {

/// The descriptive strings: ~W COMP WELL FLD LOC SRVC DATE UWI and ~P TOOL SNUM.
struct RawLogStrings {
    std::string company;         ///< COMP
    std::string well;            ///< WELL
    std::string field;           ///< FLD
    std::string location;        ///< LOC
    std::string serviceCompany;  ///< SRVC
    std::string date;            ///< DATE, as written
    std::string uwi;             ///< UWI
    std::string tool;            ///< ~P TOOL: tool model
    std::string serialNumber;    ///< ~P SNUM
};

/// A curve beyond the profile's, kept as read: its unit as written, values not converted.
struct RawLogExtraCurve {
    std::string mnemonic;
    std::string unit;
    std::string description;
    std::vector<double> values;  ///< one per sample; NaN where missing
    std::size_t line = 0;        ///< its ~C line; 0 when not read from a file
};

/// What a raw log carries beside core::RawLog; the writer writes it back.
struct RawLogHeader {
    RawLogStrings strings;
    /// ~P items the profile does not interpret (kept and shown, never an error).
    std::vector<LasHeaderItem> otherParameters;
    std::string otherText;                      ///< ~O free text
    std::vector<RawLogExtraCurve> extraCurves;  ///< each as long as the samples
};

/// A step in time larger than RawLogReadOptions::gapFactor times the median step.
struct RawLogTimeGap {
    std::size_t sample = 0;  ///< the first sample after the gap
    std::size_t line = 0;    ///< its line
    double seconds = 0.0;    ///< the step [s]
};

struct RawLogFile {
    std::string path;
    core::RawLog log;  ///< SI units; see core/base/RawLog.h
    RawLogHeader header;
    std::vector<LasHeaderItem> parameters;  ///< every ~P item as read, known ones too
    std::vector<RawLogTimeGap> timeGaps;
    /// The LAS reader's and the profile's (gaps, repeated times among them), in the order they
    /// were found: io/Warning.h.
    std::vector<Warning> warnings;
    std::string encoding;  ///< of the source, e.g. "UTF-8"
    char decimalMark = '.';
    LasRowLines rowLines;

    /// Whether the log gives its wellhead latitude (~W LATI); without it log.site.latitude is NaN.
    [[nodiscard]] bool hasLatitude() const { return std::isfinite(log.site.latitude); }

    /// The source line of sample i (its first line when wrapped), for "FILE:LINE" messages.
    [[nodiscard]] std::size_t lineOf(std::size_t sample) const { return rowLines.lineOf(sample); }
};

}  // namespace apsida::io
