#pragma once
// io's number formatting (io/CsvFormat.h: fixed decimals, no locale, "-0.000" as "0.000", empty
// when not finite) as QString, for the layers that show numbers through Qt: the views' tables and
// panels, the passport. The one degrees formatter is io::formatDegrees; this only converts.

#include <QString>

namespace apsida::text {

/// io::formatFixed as a QString.
[[nodiscard]] QString fixed(double value, int decimals);
/// io::formatDegrees (an angle [rad] in degrees) as a QString.
[[nodiscard]] QString degrees(double radians, int decimals = 2);

}  // namespace apsida::text
