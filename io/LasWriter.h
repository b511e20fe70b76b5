#pragma once
// The LAS 2.0 writer: ~V ~W ~P ~C ~O ~A, unwrapped, header lines and data columns aligned, every
// curve with its own number of decimals (std::to_chars, no locale), NaN written as the NULL
// value. Files are written atomically (io/AtomicFileWriter.h): the old file or the whole new one.

#include <optional>
#include <string>
#include <vector>

#include "LasFile.h"

namespace apsida::io {

struct LasWriteCurve {
    std::string mnemonic;
    std::string unit;
    std::string description;
    const std::vector<double>* values = nullptr;  ///< not owned; one per row, NaN where missing
    /// Digits after the decimal point; nothing: the shortest text that reads back exactly.
    std::optional<int> decimals;
    /// Each value is written as value × scale (from the caller's unit to unit, without a copy).
    double scale = 1.0;
};

struct LasDocument {
    /// ~W items after the STRT STOP STEP NULL that the writer derives from the index curve.
    std::vector<LasHeaderItem> well;
    std::vector<LasHeaderItem> parameters;  ///< ~P; omitted when empty
    std::string otherText;                  ///< ~O; omitted when empty
    std::vector<LasWriteCurve> curves;      ///< the first is the index
    std::string nullText = "-999.25";       ///< NULL, written for NaN
};

/// Writes doc to path atomically. Throws std::invalid_argument when the curves differ in length
/// or there are none, std::runtime_error "PATH: cannot write: why" when the file cannot be
/// written (and then leaves no file behind, nor changes an existing one).
void writeLas(const std::string& path, const LasDocument& doc);

/// The text writeLas would write.
std::string formatLas(const LasDocument& doc);

}  // namespace apsida::io
