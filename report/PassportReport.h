#pragma once
// The well passport (паспорт скважины) as PDF, in English or Russian: the header items, the
// inclinometry table of the trade, the station QC table, the whipstock orientation, plots drawn as
// vector graphics with QPainter, and the processing settings with the software version. The same
// code runs from the desktop app and from `apsida-cli process --report`, and needs no display
// (QPdfWriter on any QGuiApplication, the offscreen platform included).

#include <QString>
#include <optional>
#include <string>
#include <vector>

#include "core/processing/Processing.h"
#include "io/RawLogFile.h"
#include "io/TrajectoryTable.h"

namespace apsida::report {

struct PassportInput {
    const core::ProcessedRun* run = nullptr;
    const io::RawLogFile* log = nullptr;
    QString language = QStringLiteral("en");  ///< "en" or "ru"
    /// Grid coordinates per trajectory point, the grid's name, the wellhead on it and the
    /// meridian convergence; empty when no grid was asked for.
    std::vector<io::GridValues> grid;
    QString gridName;
    std::optional<io::GridValues> wellheadGrid;
    std::optional<double> convergence;  ///< γ [rad]
    QString settingsText;               ///< the processing settings, one line each
    QString version;                    ///< the software's
};

/// Writes the PDF (A4) whole or not at all; false with the reason in `error`.
bool writePassport(const QString& path, const PassportInput& input, QString* error);

}  // namespace apsida::report
