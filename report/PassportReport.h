#pragma once
// The well passport (паспорт скважины) as PDF, in English or Russian: the header items, the
// inclinometry table of the trade, the station QC table, the whipstock orientation, plots drawn as
// vector graphics with QPainter, and the processing parameters with the software version. It is
// built into the module libapsida_passport.so (PassportModule.cpp), which run/PassportModule
// loads for both front ends when a passport is asked for; it needs no display (QPdfWriter on any
// QGuiApplication, the offscreen platform included). This header is the module's interface: it
// holds only plain and QtCore types.

#include <QByteArray>
#include <QString>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/processing/Processing.h"
#include "io/RawLogFile.h"
#include "io/RunDescription.h"
#include "io/TrajectoryTable.h"
#include "io/Warning.h"

class QPagedPaintDevice;

namespace apsida::report {

struct PassportInput {
    const core::ProcessedRun* run = nullptr;
    const io::RawLogFile* log = nullptr;
    core::WellSite site;  ///< as processed: the log's, with the settings' latitude
    QString language = QStringLiteral("en");  ///< "en" or "ru"
    /// Grid coordinates per trajectory point, the grid's name, the wellhead on it and the
    /// meridian convergence; empty when no grid was asked for.
    std::vector<io::GridValues> grid;
    QString gridName;
    std::optional<io::GridValues> wellheadGrid;
    std::optional<double> convergence;  ///< γ [rad]
    io::RunDescription description;     ///< the processing parameters (run::describe)
    /// The run's warnings (run::Run::warnings): the QC section lists them.
    std::vector<io::Warning> warnings;
    std::int64_t processedAt = 0;  ///< when the run was processed [s since 1970, UTC]
};

/// The PDF (A4) as bytes; false with the reason in `error`.
bool renderPassport(const PassportInput& input, QByteArray* pdf, QString* error);

/// The same pages painted on any paged device (a QPrinter: File ▸ Print the passport), which is
/// set to A4 landscape with the passport's margins first; false with the reason in `error`.
bool paintPassport(const PassportInput& input, QPagedPaintDevice* device, QString* error);

/// The module's entry point, `extern "C"` so that run/PassportModule finds it by this name:
/// bool apsida_render_passport(const PassportInput*, QByteArray*, QString*), renderPassport
/// after making sure a QGuiApplication exists.
inline constexpr const char* kPassportEntry = "apsida_render_passport";
/// The second: bool apsida_paint_passport(const PassportInput*, QPagedPaintDevice*, QString*).
inline constexpr const char* kPassportPaintEntry = "apsida_paint_passport";

}  // namespace apsida::report
