#pragma once
// The raw-log reader: the LAS 2.0 profile of shared/spec/raw-log.md on top of io/LasReader.h.
// Every rule it breaks is an InputError "FILE:LINE: what" (or "FILE: what" where no line
// applies):
// * ~W LATI and LONG required and numeric, |LATI| <= 90, |LONG| <= 180; a missing LATI is
//   accepted (site.latitude NaN) when RawLogReadOptions::requireLatitude is false, because the
//   run's settings give one (the override is the processing's, never written into the log's
//   values); ELEV, EKB optional;
// * curves TIME DEPT GYRO ACCX ACCY ACCZ FRAM required (case-insensitive), TEMP optional, each
//   with a known unit (synonyms and conversions in RawLogReader.cpp); others kept as read;
// * ~P GKX GKY GKZ GSF FOFS TIE* numeric with known units; the tie-on TIEMD TIETVD TIEN TIEE all
//   four or none; unknown parameters kept;
// * TIME in every row and increasing: time going back is an error, a row repeating the previous
//   row's time is dropped with a warning (TimeRepeated, its line and time); a required curve
//   with no usable sample is an error; NULL samples are NaN; frame angles wrapped to [0, 2π);
//   gaps in time are warnings. Every warning (the LAS reader's first) lands in
//   RawLogFile::warnings with its file, line, kind and values (io/Warning.h).

#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "LasFile.h"
#include "LasReader.h"
#include "RawLogFile.h"

namespace apsida::io {

struct RawLogReadOptions {
    std::string encoding;  ///< passed to the LAS reader; empty: detect
    LasReadOptions::DecimalMark decimalMark = LasReadOptions::DecimalMark::Detect;
    /// False: a log without ~W LATI (or with an empty one) is read, its site.latitude NaN; the
    /// caller supplies the latitude to the processing (the CLI's --latitude, the desktop's
    /// settings). A LATI that is there is always checked.
    bool requireLatitude = true;
    /// A step in time more than gapFactor times the median step is reported as a gap.
    double gapFactor = 5.0;
    /// The share of the file read (LasReadOptions::progress); false stops the read with
    /// ReadCancelled. Optional; readRawLog only.
    std::function<bool(double done)> progress;
};

/// Reads and checks the raw log at path; throws InputError on any breach of the profile.
RawLogFile readRawLog(const std::string& path, const RawLogReadOptions& options = {});

/// The same on bytes, as if read from a file named path (tests, the fuzzer).
RawLogFile parseRawLog(std::string_view bytes, const std::string& path,
                       const RawLogReadOptions& options = {});

/// The profile applied to a LAS file already read; its curve data are moved out of las.
RawLogFile rawLogFromLas(LasFile&& las, const RawLogReadOptions& options = {});

}  // namespace apsida::io
