#pragma once
// The LAS reader: CWLS LOG ASCII Standard 2.0 as written (1.2 alike; 3.0 as far as the header and
// the first data set), with the profile of shared/spec/raw-log.md on top. The rules:
// * sections by the first letter after '~' (V W C P O A; any other kept as text; in 3.0 by name:
//   Log_Parameter, Log_Definition, Log_Data); nothing but blanks and '#' comments before the first;
// * header lines split at the first '.', the first blank after it and the last ':' (lasio's two
//   mending rules kept: "Cond..MS/M" names "Cond.", a leading '.' before a mnemonic is dropped);
//   repeated mnemonics (case-insensitive) become "GR", "GR:2", ...; empty ones "UNKNOWN";
// * data wrapped or not, blank- or tab-delimited (3.0: its DLM); '#' lines skipped;
// * NULL compared numerically (-999.25 matches -999.2500), and the common variants ("(null)",
//   dashes, NaN, #N/A, 1.#INF, 1.#IND, ERR, INF) read as missing: NaN;
// * comma decimal marks detected from the data (from its first MiB when a file is streamed; or
//   forced by an option), CR, LF and CRLF lines,
//   any encoding of io/TextEncoding.h; all text ends up UTF-8;
// * run-on numbers: "7.330-19508.961" is split in two; "7.020101130.188" (two points) cannot be
//   and reads as two missing values. Both leave a warning.
// * a wrong STOP (or STRT) is a warning; a well-formed number beyond the range of a double
//   (1e400) reads as missing with a warning naming its line; the last row (or wrapped record)
//   cut short because the file ends inside it is dropped with a warning. A row with too many
//   values, too few where another row follows, a number that does not parse, no ~C or no ~A,
//   or a file that is not LAS at all throws InputError "FILE:LINE: what". Warnings: io/Warning.h.

#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "LasFile.h"

namespace apsida::io {

struct LasReadOptions {
    enum class DecimalMark { Detect, Point, Comma };

    std::string encoding;  ///< iconv name ("CP1251", "UTF-16LE", ...); empty: detect
    DecimalMark decimalMark = DecimalMark::Detect;
    bool splitRunOnNumbers = true;  ///< mend run-on numbers as described above
    /// Told the share of the file's bytes read so far (0…1) after every piece read; returning
    /// false stops the read with ReadCancelled. Optional (readLas only; parseLas has its bytes).
    std::function<bool(double done)> progress;
};

/// The read was stopped by LasReadOptions::progress.
struct ReadCancelled : std::runtime_error {
    ReadCancelled() : std::runtime_error("cancelled") {}
};

/// Reads the file; throws InputError when it cannot be opened or is not a readable LAS file.
LasFile readLas(const std::string& path, const LasReadOptions& options = {});

/// readLas with the file read in pieces of chunkBytes (readLas: 1 MiB); the decimal mark is
/// detected from the first detectBytes of the ~A section (readLas: 1 MiB; parseLas: all of it).
/// The data after those first bytes are cut into up to maxParts parts (0: one per core, at most
/// 8) of at least partBytes (readLas: 4 MiB); each part but the first has its plain rows read
/// by a thread of its own and taken in order, the rest of it read in order as ever.
/// For the tests and the fuzzer, which check that the pieces' and the parts' boundaries change
/// nothing.
LasFile readLasChunked(const std::string& path, const LasReadOptions& options,
                       std::size_t chunkBytes, std::size_t detectBytes = std::size_t{1} << 20,
                       std::size_t partBytes = std::size_t{4} << 20, std::size_t maxParts = 0);

/// Parses bytes as if read from a file named path.
LasFile parseLas(std::string_view bytes, const std::string& path,
                 const LasReadOptions& options = {});

}  // namespace apsida::io
