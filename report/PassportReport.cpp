#include "PassportReport.h"

#include <QAbstractTextDocumentLayout>
#include <QBuffer>
#include <QDateTime>
#include <QFontMetricsF>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPainterPath>
#include <QPalette>
#include <QPdfWriter>
#include <QTemporaryDir>
#include <QTextBlock>
#include <QTextCursor>
#include <QTextDocument>
#include <QTextTable>
#include <algorithm>
#include <cmath>

#include "AccuracyStatement.h"
#include "PassportPlots.h"
#include "PassportWords.h"
#include "PlotMapping.h"
#include "core/base/Units.h"
#include "core/uncertainty/OneAxisUncertainty.h"
#include "text/Numbers.h"
#include "text/Wording.h"

namespace apsida::report {

namespace {

using core::units::kDegree;

QString esc(const QString& s) {
    return s.toHtmlEscaped();
}
using text::degrees;
using text::fixed;

/// A header item: an absent one is shown as a visible blank line, never left out.
QString item(const QString& name, const QString& value) {
    const QString shown = value.trimmed().isEmpty()
                              ? QStringLiteral("<span style='color:#999'>________________</span>")
                              : esc(value);
    return QStringLiteral("<tr><td width='40%'>%1</td><td><b>%2</b></td></tr>")
        .arg(esc(name), shown);
}

/// A data table's column header, the first thing after its tableStart(): in <thead>, so that Qt's
/// HTML import makes it the table's header row (QTextTableFormat::headerRowCount), the one row
/// repeated at the top of each page the table breaks onto. A key/value table (the well data, the
/// processing parameters) has none and repeats nothing.
QString headerRow(const QStringList& cells) {
    QString row = QStringLiteral("<thead><tr>");
    for (const QString& c : cells)
        row += QStringLiteral("<th bgcolor='#dde3ea'>%1</th>").arg(esc(c));
    return row + QStringLiteral("</tr></thead>");
}

QString row(const QStringList& cells) {
    QString r = QStringLiteral("<tr>");
    for (const QString& c : cells)
        r += QStringLiteral("<td align='right'>%1</td>").arg(esc(c));
    return r + QStringLiteral("</tr>");
}

QString tableStart() {
    return QStringLiteral(
        "<table border='1' cellspacing='0' cellpadding='2' width='100%' "
        "style='border-collapse:collapse; font-size:7pt'>");
}

/// The accuracy statement: the model, the confidence, what it is relative to, the table and the
/// bottom-hole sentence; without a covariance only the reason (never zeros).
QString accuracyHtml(const AccuracyStatement& acc, const PassportWords& w,
                     const text::Wording& say) {
    QString h = QStringLiteral("<h3>%1</h3>").arg(esc(w.accuracy));
    if (!acc.stated || acc.rows.empty())
        return h + QStringLiteral("<p>%1</p>").arg(esc(w.accNotStated.arg(say.messages(acc.note))));
    h += QStringLiteral("<p>%1</p><p>%2</p>")
             .arg(esc(w.accModel.arg(QLatin1String(core::kOneAxisModelName))),
                  esc(w.accConfidence.arg(fixed(acc.referenceDepth, 2))));
    h += tableStart();
    h += headerRow({w.md, w.accSource, w.accMajor, w.accMinor, w.accMajorAz, w.accHighSide,
                    w.accLateral, w.accSigmaTvd, w.accTvd95});
    // A circle (the reference point) has no major axis: its azimuth is left blank, not 0.
    const auto axis = [](const core::PointAccuracy& a) {
        return a.orientationDefined ? degrees(a.horizontal.orientation, 1) : QStringLiteral("—");
    };
    for (const AccuracyRow& r : acc.rows) {
        const core::PointAccuracy& a = r.accuracy;
        h += row({fixed(r.measuredDepth, 2),
                  r.source == core::SurveySource::Station ? w.accStation : w.accContinuous,
                  fixed(a.horizontal.semiMajor, 2), fixed(a.horizontal.semiMinor, 2), axis(a),
                  fixed(a.highSide, 2), fixed(a.lateral, 2), fixed(a.sigmaVertical, 2),
                  fixed(a.vertical95, 2)});
    }
    h += QStringLiteral("</table><p>%1").arg(esc(w.accAxes));
    if (acc.continuousInterval > 0.0)
        h += QStringLiteral(" ") + esc(w.accRows.arg(fixed(acc.continuousInterval, 1)));
    const AccuracyRow& b = acc.rows.back();
    h += QStringLiteral("</p><p><b>%1</b></p>")
             .arg(esc(w.accBottom.arg(fixed(b.measuredDepth, 2),
                                      fixed(b.accuracy.horizontal.semiMajor, 2),
                                      fixed(b.accuracy.horizontal.semiMinor, 2), axis(b.accuracy),
                                      fixed(b.accuracy.vertical95, 2))));
    return h;
}

std::vector<std::pair<QString, QString>> parameterRows(const PassportInput& in,
                                                       const ParameterWords& w) {
    const io::RunDescription& d = in.description;
    const QString metre =
        in.language == QStringLiteral("ru") ? QString::fromUtf8(" м") : QStringLiteral(" m");
    std::vector<std::pair<QString, QString>> rows;
    const int estimator = d.estimator == core::RateEstimator::LeastSquares ? 0
                          : d.estimator == core::RateEstimator::Corrected  ? 1
                                                                           : 2;
    rows.emplace_back(w.estimator, w.estimatorName[estimator]);
    // FormulaPolicy: Auto, Rule, Sin, Tg, Ml (core/station/StationSettings.h), in that order.
    rows.emplace_back(w.formula, w.formulaName[static_cast<int>(d.formula)]);
    rows.emplace_back(w.step, fixed(d.outputStep, 2) + metre);
    rows.emplace_back(w.spans, d.spansClosed ? w.spansClosed : w.spansOpen);
    rows.emplace_back(w.grid, d.gridName.empty() ? w.gridNone : QString::fromStdString(d.gridName));
    rows.emplace_back(w.latitude, degrees(d.latitudeUsed, 6) + QStringLiteral(" °, ") +
                                      (d.latitudeFromSettings ? w.fromSettings : w.fromLog));
    QString start = text::Wording(in.language).tieSource(d.tieSource);
    if (d.tieOn && d.tieSource != core::TieSource::VerticalAbove)
        start += QStringLiteral(": ") +
                 w.tieValues.arg(fixed(d.tieOn->measuredDepth, 2), fixed(d.tieOn->verticalDepth, 2),
                                 fixed(d.tieOn->north, 2), fixed(d.tieOn->east, 2));
    rows.emplace_back(w.start, start);
    rows.emplace_back(w.doglegPer, QString::number(d.doglegPer) + metre);
    const core::ToolModel& t = d.tool;
    const double degph = core::units::kDegreePerHour;
    rows.emplace_back(w.toolModel, w.toolGyro.arg(QString::fromStdString(t.name))
                                           .arg(fixed(t.gyro.angleRandomWalk / (kDegree / 60.0), 3))
                                           .arg(fixed(t.gyro.biasSigma / degph, 3))
                                           .arg(fixed(t.gyro.trendSigma / (degph / 3600.0), 3))
                                           .arg(fixed(t.gyro.instabilitySigma / degph, 3))
                                           .arg(fixed(t.gyro.instabilityTime, 0))
                                           .arg(fixed(t.gyro.temperatureCoefficient / degph, 4))
                                           .arg(fixed(t.gyro.gSensitivitySigma / degph, 4))
                                           .arg(fixed(t.gyro.scaleFactorSigma * 1e6, 0))
                                           .arg(fixed(t.gyro.misalignmentYSigma / kDegree, 3))
                                           .arg(fixed(t.gyro.misalignmentZSigma / kDegree, 3)) +
                                       QStringLiteral("; ") +
                                       w.toolOther.arg(fixed(t.accelerometers.biasSigma, 5))
                                           .arg(fixed(t.accelerometers.scaleFactorSigma * 1e6, 0))
                                           .arg(fixed(t.frame.indexingSigma / kDegree, 3))
                                           .arg(fixed(t.depth.scaleFactorSigma * 1e6, 0))
                                           .arg(fixed(t.depth.offsetSigma, 2)));
    rows.emplace_back(
        w.log,
        w.logValue.arg(QString::fromStdString(d.logName)).arg(static_cast<qulonglong>(d.logSize)));
    if (!d.logSha256.empty())
        rows.emplace_back(w.logChecksum, QString::fromStdString(d.logSha256));
    rows.emplace_back(w.software,
                      QStringLiteral("Apsida ") + QString::fromStdString(d.softwareVersion));
    rows.emplace_back(w.processedAt, QDateTime::fromSecsSinceEpoch(in.processedAt, Qt::UTC)
                                             .toString(QStringLiteral("yyyy-MM-dd HH:mm")) +
                                         QStringLiteral(" UTC"));
    return rows;
}

/// Every warning of the reader and the run, worded in the passport's language: where (the line of
/// the log, when one applies) and what; "none" when the log was read without one.
QString warningsHtml(const std::vector<io::Warning>& warnings, const PassportWords& w,
                     const text::Wording& say) {
    QString h = QStringLiteral("<h3>%1</h3>").arg(esc(w.warnings));
    if (warnings.empty())
        return h + QStringLiteral("<p>%1</p>").arg(esc(w.noWarnings));
    h += tableStart() + headerRow({w.warnWhere, w.warnText});
    for (const io::Warning& warning : warnings) {
        const QString where = warning.line > 0 ? w.warnLine.arg(warning.line) : QString();
        h += QStringLiteral("<tr><td>%1</td><td>%2</td></tr>")
                 .arg(esc(where), esc(say.warning(warning)));
    }
    return h + QStringLiteral("</table>");
}

QString html(const PassportInput& in, const PassportWords& w, const AccuracyStatement& acc) {
    const core::ProcessedRun& run = *in.run;
    const text::Wording say(in.language);
    const io::RawLogFile& f = *in.log;
    const auto& s = f.header.strings;
    // As processed: the project's rotary-table elevation wins over the log's EKB (run::process).
    const auto& site = in.site;
    const io::RunDescription& d = in.description;
    QString h = QStringLiteral("<html><body style='font-family:\"DejaVu Sans\"; font-size:9pt'>");
    h += QStringLiteral("<h2>%1</h2>").arg(esc(w.title));
    h += QStringLiteral("<h3>%1</h3><table width='100%' cellpadding='1'>").arg(esc(w.wellData));
    double mdMin = 0.0, mdMax = 0.0;
    if (!run.trajectory.empty()) {
        mdMin = run.trajectory.front().station.measuredDepth;
        mdMax = run.trajectory.back().station.measuredDepth;
    }
    h += item(w.field, QString::fromStdString(s.field));
    h += item(w.pad, QString::fromStdString(d.pad));  // the project's, else ~W LOC
    h += item(w.well, QString::fromStdString(s.well));
    h += item(w.company, QString::fromStdString(s.company));
    h += item(w.service, QString::fromStdString(s.serviceCompany));
    h += item(w.tool, QString::fromStdString(s.tool));
    h += item(w.serial, QString::fromStdString(s.serialNumber));
    h += item(w.calibration, QString::fromStdString(d.calibrationDate));
    h += item(w.surveyDate, QString::fromStdString(s.date));
    h += item(w.interval,
              run.trajectory.empty()
                  ? QString()
                  : QStringLiteral("%1 – %2 %3").arg(fixed(mdMin, 2), fixed(mdMax, 2), w.metre));
    h += item(w.crew, QString::fromStdString(d.crew));
    const ParameterWords pw = parameterWords(in.language);
    // The log's own LATI here (blank when it has none); the latitude the processing took, and
    // where it came from, among the processing parameters below.
    h += item(w.lat,
              d.latitudeOfLog ? degrees(*d.latitudeOfLog, 6) + QStringLiteral(" °") : QString());
    h += item(w.lon, degrees(site.longitude, 6) + QStringLiteral(" °"));
    h += item(w.grid, in.gridName);
    h += item(w.wellheadGrid,
              in.wellheadGrid ? QStringLiteral("%1, %2").arg(fixed(in.wellheadGrid->northing, 2),
                                                             fixed(in.wellheadGrid->easting, 2))
                              : QString());
    h += item(w.convergence,
              in.convergence ? degrees(*in.convergence, 4) + QStringLiteral(" °") : QString());
    h += item(w.ekb, site.rotaryTableElevation
                         ? fixed(*site.rotaryTableElevation, 2) + QStringLiteral(" ") + w.metre
                         : QString());
    h += item(w.ground, site.groundElevation
                            ? fixed(*site.groundElevation, 2) + QStringLiteral(" ") + w.metre
                            : QString());
    h += QStringLiteral("</table>");

    // The inclinometry table: its header row repeats on every page (headerRowCount below).
    h += QStringLiteral("<h3>%1</h3>").arg(esc(w.inclinometry)) + tableStart();
    h += headerRow({w.md, w.inc, w.azTrue, w.azGrid, w.tvd, w.stretch, w.absDepth, w.north, w.east,
                    w.disp, w.dispAz, w.dls});
    for (std::size_t i = 0; i < run.trajectory.size(); ++i) {
        const core::TrajectoryPoint& p = run.trajectory[i];
        const QString grid = i < in.grid.size() ? degrees(in.grid[i].gridAzimuth) : QString();
        const QString absDepth = site.rotaryTableElevation
                                     ? fixed(*site.rotaryTableElevation - p.verticalDepth, 2)
                                     : QString();
        h += row({fixed(p.station.measuredDepth, 2), degrees(p.station.inclination),
                  degrees(p.station.azimuth), grid, fixed(p.verticalDepth, 2),
                  fixed(p.station.measuredDepth - p.verticalDepth, 2), absDepth, fixed(p.north, 2),
                  fixed(p.east, 2), fixed(p.displacement(), 2), degrees(p.displacementAzimuth()),
                  degrees(p.doglegPer(10.0), 2)});
    }
    h += QStringLiteral("</table>");
    h += accuracyHtml(acc, w, say);

    h += QStringLiteral("<h3>%1</h3>").arg(esc(w.qcTitle)) + tableStart();
    h += headerRow({w.station, w.md, w.status, w.positions, w.formula, w.sigmaAz, w.earthRate,
                    w.why, w.flags});
    int n = 0;
    bool anyWhipstock = false;
    for (const core::StationReport& st : run.run.point.stations) {
        ++n;
        const core::StationResult* r = st.ok && st.result ? &*st.result : nullptr;
        QString flags;
        for (const core::Message& fl : st.flags)
            flags += (flags.isEmpty() ? QString() : QStringLiteral("; ")) + say.message(fl);
        h += row({QString::number(n), fixed(st.segment.depth, 2), st.ok ? w.ok : w.rejected,
                  QString::number(st.segment.positions.size()),
                  r ? say.formula(r->formula) : QString(),
                  r && r->azimuthDefined ? degrees(r->azimuth.sigma) : QString(),
                  r ? fixed(core::units::radpsToDegph(r->earthRateCheck), 3) : QString(),
                  say.messages(st.reason), flags});
        anyWhipstock = anyWhipstock || (r && r->inclination.value < 5.0 * kDegree);
    }
    h += QStringLiteral("</table>");
    h += warningsHtml(in.warnings, w, say);

    if (!run.comparison.empty()) {
        h += QStringLiteral("<h3>%1</h3>").arg(esc(w.inOut)) + tableStart();
        // The trade's acceptance and the band the run's own budget expects (RunComparison.h).
        h += headerRow({w.md, w.dInc, w.dAz, w.accepted, w.sigmaDAz, w.withinExpected});
        for (const core::ComparisonRow& c : run.comparison)
            h += row({fixed(c.measuredDepth, 2), degrees(c.inclinationDifference, 3),
                      degrees(c.azimuthDifference, 3), c.accepted ? w.yes : w.no,
                      c.expectedStated ? degrees(c.azimuthDifferenceSigma, 3) : w.none,
                      c.expectedStated ? (c.withinExpected ? w.yes : w.no) : w.none});
        h += QStringLiteral("</table>");
    }
    if (anyWhipstock) {
        h += QStringLiteral("<h3>%1</h3>").arg(esc(w.whipstock)) + tableStart();
        h += headerRow({w.station, w.md, w.inc, w.heading, w.sigma, w.toolface, w.sigma});
        n = 0;
        for (const core::StationReport& st : run.run.point.stations) {
            ++n;
            if (!st.ok || !st.result || st.result->inclination.value >= 5.0 * kDegree)
                continue;
            const core::StationResult& r = *st.result;
            h += row({QString::number(n), fixed(st.segment.depth, 2), degrees(r.inclination.value),
                      degrees(r.housingHeading.value), degrees(r.housingHeading.sigma),
                      r.toolfaceDefined ? degrees(r.housingToolface.value) : QString(),
                      r.toolfaceDefined ? degrees(r.housingToolface.sigma) : QString()});
        }
        h += QStringLiteral("</table>");
    }
    h += QStringLiteral("<h3>%1</h3><table width='100%' cellpadding='1'>").arg(esc(w.settings));
    for (const auto& [name, value] : parameterRows(in, pw))
        h += item(name, value);
    h += QStringLiteral("</table>");
    return h + QStringLiteral("</body></html>");
}

}  // namespace

bool paintPassport(const PassportInput& in, QPagedPaintDevice* device, QString* error) {
    if (!in.run || !in.log || !device) {
        if (error)
            *error = QStringLiteral("nothing to report");
        return false;
    }
    const PassportWords w = passportWords(in.language);
    const AccuracyStatement acc = accuracyStatement(*in.run);
    QPagedPaintDevice& pdf = *device;
    pdf.setPageSize(QPageSize(QPageSize::A4));
    pdf.setPageOrientation(QPageLayout::Landscape);  // the inclinometry table has 12 columns
    pdf.setPageMargins(QMarginsF(15, 15, 15, 15), QPageLayout::Millimeter);
    const int resolution = pdf.logicalDpiX();
    {
        QPainter painter(&pdf);
        if (!painter.isActive()) {
            if (error)
                *error = QStringLiteral("passport: the device cannot be painted on");
            return false;
        }
        const QRectF page = pdf.pageLayout().paintRectPixels(resolution);
        const double scale = resolution / 72.0;  // points → device pixels
        // The layout measures fonts on the PDF device, so the page is in its pixels; a strip at
        // the bottom is left for the page number.
        const double footer = 14.0 * scale;
        QTextDocument doc;
        doc.documentLayout()->setPaintDevice(&pdf);
        // No ligatures: "fi" as one glyph reads back as U+FB01 from the PDF's text (search, copy).
        QFont font = doc.defaultFont();
        font.setStyleStrategy(QFont::PreferNoShaping);
        doc.setDefaultFont(font);
        doc.setPageSize(QSizeF(page.width(), page.height() - footer));
        doc.setHtml(html(in, w, acc));
        // Lay everything out again: without it the blocks after a table with a header row keep
        // stale positions and are not painted (Qt 6.4).
        doc.markContentsDirty(0, doc.characterCount());
        const double pageHeight = doc.pageSize().height();
        // No heading alone at a page's foot: one with less room below it than a few rows of what
        // it heads starts the next page (in order, each move shifting those after it).
        const double keep = 48.0 * scale;
        for (QTextBlock b = doc.begin(); b.isValid(); b = b.next()) {
            if (b.blockFormat().headingLevel() == 0)
                continue;
            const QRectF rect = doc.documentLayout()->blockBoundingRect(b);
            const double pageBottom = (std::floor(rect.top() / pageHeight) + 1.0) * pageHeight;
            if (pageBottom - rect.bottom() >= keep)
                continue;
            QTextBlockFormat f = b.blockFormat();
            f.setPageBreakPolicy(QTextFormat::PageBreak_AlwaysBefore);
            QTextCursor(b).setBlockFormat(f);
            // Again after each move: Qt 6.4 relays out from the changed block only, and the blocks
            // after a table with a header row (<thead>) keep stale positions, so the headings
            // checked next and the blocks painted would be read where they no longer are (the
            // Russian sample's last three headings were not painted at all).
            doc.markContentsDirty(0, doc.characterCount());
        }
        // The laid-out height, not pageCount(): the tables' header rows re-layout them.
        const int pages = std::max(
            doc.pageCount(), static_cast<int>(std::ceil(doc.size().height() / pageHeight - 1e-9)));
        for (int i = 0; i < pages; ++i) {
            if (i > 0)
                pdf.newPage();
            painter.save();
            painter.translate(0, -i * pageHeight);
            doc.drawContents(&painter,
                             QRectF(0, i * pageHeight, doc.pageSize().width(), pageHeight));
            painter.restore();
            painter.setFont(QFont(QStringLiteral("DejaVu Sans"), 7));
            painter.drawText(QRectF(0, page.height() - 40, page.width(), 40),
                             Qt::AlignRight | Qt::AlignBottom,
                             QStringLiteral("%1 %2 / %3").arg(w.page).arg(i + 1).arg(pages + 1));
        }
        pdf.newPage();
        drawPassportPlots(painter, QRectF(0, 0, page.width(), page.height() - footer), in, w, acc,
                          scale);
        painter.setFont(QFont(QStringLiteral("DejaVu Sans"), 7));
        painter.drawText(QRectF(0, page.height() - 40, page.width(), 40),
                         Qt::AlignRight | Qt::AlignBottom,
                         QStringLiteral("%1 %2 / %3").arg(w.page).arg(pages + 1).arg(pages + 1));
        painter.end();
    }
    return true;
}

bool renderPassport(const PassportInput& in, QByteArray* pdfBytes, QString* error) {
    if (!in.run || !in.log) {
        if (error)
            *error = QStringLiteral("nothing to report");
        return false;
    }
    QBuffer file(pdfBytes);
    if (!file.open(QIODevice::WriteOnly)) {
        if (error)
            *error = QStringLiteral("passport: ") + file.errorString();
        return false;
    }
    bool ok = false;
    {
        QPdfWriter pdf(&file);
        pdf.setResolution(300);
        pdf.setTitle(passportWords(in.language).title + QStringLiteral(" — ") +
                     QString::fromStdString(in.log->header.strings.well));
        pdf.setCreator(QStringLiteral("Apsida ") +
                       QString::fromStdString(in.description.softwareVersion));
        ok = paintPassport(in, &pdf, error);
    }
    file.close();
    return ok;
}

}  // namespace apsida::report
