#include "Numbers.h"

#include "io/CsvFormat.h"

namespace apsida::text {

QString fixed(double value, int decimals) {
    return QString::fromStdString(io::formatFixed(value, decimals));
}

QString degrees(double radians, int decimals) {
    return QString::fromStdString(io::formatDegrees(radians, decimals));
}

}  // namespace apsida::text
