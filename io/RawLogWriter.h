#pragma once
// Writing a raw probe log back in the LAS 2.0 profile of shared/spec/raw-log.md, in the profile's
// own units: TIME.S DEPT.M GYRO.DEG/H ACCX.G ACCY.G ACCZ.G FRAM.DEG (TEMP.DEGC), with ~W LATI,
// LONG, ELEV, EKB, the ~P calibration and tie-on, and the strings of RawLogHeader. Decimals: time
// 3 (more when the smallest step needs them), depth 3, gyro 4, accelerometers 7, frame 2,
// temperature 2. Atomic like every LAS file written (io/LasWriter.h).

#include <string>

#include "RawLogFile.h"
#include "core/base/RawLog.h"

namespace apsida::io {

/// Writes log (SI units, core/base/RawLog.h) with the strings, parameters, ~O text and extra curves
/// of header. Throws std::invalid_argument when the sample vectors differ in length or time is
/// empty, std::runtime_error when the file cannot be written (nothing is left behind then).
void writeRawLog(const std::string& path, const core::RawLog& log, const RawLogHeader& header = {});

/// Writes a raw log as read, with everything kept from its source.
void writeRawLog(const std::string& path, const RawLogFile& file);

/// The text writeRawLog would write.
std::string formatRawLog(const core::RawLog& log, const RawLogHeader& header = {});

}  // namespace apsida::io
