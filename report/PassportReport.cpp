#include "PassportReport.h"

#include <QAbstractTextDocumentLayout>
#include <QFileInfo>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPainterPath>
#include <QPalette>
#include <QPdfWriter>
#include <QSaveFile>
#include <QTemporaryDir>
#include <QTextBlock>
#include <QTextCursor>
#include <QTextDocument>
#include <QTextTable>
#include <algorithm>
#include <cmath>

#include "core/Units.h"

namespace apsida::report {

namespace {

using core::units::kDegree;

/// The passport's words in one language (the trade's terms: shared/notes/glossary.md).
struct Words {
    QString title, wellData, field, pad, well, company, service, tool, serial, calibration,
        surveyDate, interval, crew, lat, lon, latitudeUsed, grid, wellheadGrid, convergence, ekb,
        ground, inclinometry, md, inc, azTrue, azGrid, tvd, stretch, absDepth, north, east, disp,
        dispAz, dls, qcTitle, station, status, positions, formula, why, sigmaAz, earthRate, flags,
        inOut, whipstock, heading, toolface, sigma, plots, plan, section, azError, rose, settings,
        version, ok, rejected, none, page, dInc, dAz, accepted, yes, no, metre;
};

Words words(const QString& lang) {
    if (lang == QStringLiteral("ru"))
        return {QString::fromUtf8("Паспорт скважины: инклинометрия"),
                QString::fromUtf8("Данные скважины"),
                QString::fromUtf8("Месторождение"),
                QString::fromUtf8("Куст / площадь"),
                QString::fromUtf8("Скважина"),
                QString::fromUtf8("Недропользователь"),
                QString::fromUtf8("Сервисная компания"),
                QString::fromUtf8("Прибор"),
                QString::fromUtf8("Заводской номер"),
                QString::fromUtf8("Дата поверки"),
                QString::fromUtf8("Дата замера"),
                QString::fromUtf8("Интервал замера"),
                QString::fromUtf8("Исполнители"),
                QString::fromUtf8("Широта устья"),
                QString::fromUtf8("Долгота устья"),
                QString::fromUtf8("Широта, принятая в расчёте"),
                QString::fromUtf8("Картографическая проекция"),
                QString::fromUtf8("Устье в проекции (X, Y)"),
                QString::fromUtf8("Сближение меридианов"),
                QString::fromUtf8("Альтитуда стола ротора"),
                QString::fromUtf8("Альтитуда устья"),
                QString::fromUtf8("Инклинометрия"),
                QString::fromUtf8("Глубина по стволу, м"),
                QString::fromUtf8("Зенитный угол, °"),
                QString::fromUtf8("Азимут истинный, °"),
                QString::fromUtf8("Дирекционный угол, °"),
                QString::fromUtf8("Вертикальная глубина, м"),
                QString::fromUtf8("Удлинение, м"),
                QString::fromUtf8("Абс. отметка, м"),
                QString::fromUtf8("X (север), м"),
                QString::fromUtf8("Y (восток), м"),
                QString::fromUtf8("Смещение, м"),
                QString::fromUtf8("Азимут смещения, °"),
                QString::fromUtf8("Интенсивность, °/10 м"),
                QString::fromUtf8("Контроль качества по точкам"),
                QString::fromUtf8("Точка"),
                QString::fromUtf8("Состояние"),
                QString::fromUtf8("Положений"),
                QString::fromUtf8("Формула"),
                QString::fromUtf8("Причина"),
                QString::fromUtf8("σ азимута, °"),
                QString::fromUtf8("Контроль Ω гор., °/ч"),
                QString::fromUtf8("Замечания"),
                QString::fromUtf8("Сравнение спуска и подъёма"),
                QString::fromUtf8("Ориентирование отклонителя"),
                QString::fromUtf8("Азимут метки, °"),
                QString::fromUtf8("Угол установки, °"),
                QString::fromUtf8("σ, °"),
                QString::fromUtf8("Графики"),
                QString::fromUtf8("План"),
                QString::fromUtf8("Вертикальный профиль"),
                QString::fromUtf8("Погрешность азимута по глубине"),
                QString::fromUtf8("Ориентирование отклонителя (по часовой, взгляд вниз)"),
                QString::fromUtf8("Параметры обработки"),
                QString::fromUtf8("Программа"),
                QString::fromUtf8("принята"),
                QString::fromUtf8("отбракована"),
                QString::fromUtf8("—"),
                QString::fromUtf8("стр."),
                QString::fromUtf8("ΔЗУ, °"),
                QString::fromUtf8("ΔАз, °"),
                QString::fromUtf8("Допуск"),
                QString::fromUtf8("да"),
                QString::fromUtf8("нет"),
                QString::fromUtf8("м")};
    return {QStringLiteral("Well passport: directional survey"),
            QStringLiteral("Well data"),
            QStringLiteral("Field"),
            QStringLiteral("Pad / location"),
            QStringLiteral("Well"),
            QStringLiteral("Operator"),
            QStringLiteral("Service company"),
            QStringLiteral("Tool"),
            QStringLiteral("Serial number"),
            QStringLiteral("Calibration date"),
            QStringLiteral("Survey date"),
            QStringLiteral("Survey interval"),
            QStringLiteral("Crew"),
            QStringLiteral("Wellhead latitude"),
            QStringLiteral("Wellhead longitude"),
            QStringLiteral("Latitude used"),
            QStringLiteral("Map grid"),
            QStringLiteral("Wellhead on the grid (X, Y)"),
            QStringLiteral("Meridian convergence"),
            QStringLiteral("Rotary-table elevation (EKB)"),
            QStringLiteral("Ground elevation"),
            QStringLiteral("Inclinometry"),
            QStringLiteral("MD, m"),
            QStringLiteral("Inclination, °"),
            QStringLiteral("True azimuth, °"),
            QStringLiteral("Grid azimuth, °"),
            QStringLiteral("TVD, m"),
            QStringLiteral("MD − TVD, m"),
            QStringLiteral("Abs. depth, m"),
            QStringLiteral("X (north), m"),
            QStringLiteral("Y (east), m"),
            QStringLiteral("Displacement, m"),
            QStringLiteral("Its azimuth, °"),
            QStringLiteral("Dogleg, °/10 m"),
            QStringLiteral("Station QC"),
            QStringLiteral("Station"),
            QStringLiteral("Status"),
            QStringLiteral("Positions"),
            QStringLiteral("Formula"),
            QStringLiteral("Why"),
            QStringLiteral("σ azimuth, °"),
            QStringLiteral("Earth-rate check, °/h"),
            QStringLiteral("Flags"),
            QStringLiteral("In-run / out-run"),
            QStringLiteral("Whipstock orientation"),
            QStringLiteral("Housing-mark heading, °"),
            QStringLiteral("Gravity toolface, °"),
            QStringLiteral("σ, °"),
            QStringLiteral("Plots"),
            QStringLiteral("Plan view"),
            QStringLiteral("Vertical section"),
            QStringLiteral("Azimuth error against depth"),
            QStringLiteral("Whipstock orientation (clockwise, looking down-hole)"),
            QStringLiteral("Processing settings"),
            QStringLiteral("Software"),
            QStringLiteral("ok"),
            QStringLiteral("rejected"),
            QStringLiteral("—"),
            QStringLiteral("page"),
            QStringLiteral("ΔInc, °"),
            QStringLiteral("ΔAz, °"),
            QStringLiteral("Accepted"),
            QStringLiteral("yes"),
            QStringLiteral("no"),
            QStringLiteral("m")};
}

QString esc(const QString& s) {
    return s.toHtmlEscaped();
}
QString num(double v, int decimals) {
    if (!std::isfinite(v))
        return {};
    QString t = QString::number(v, 'f', decimals);
    if (t.startsWith('-') && t.count('0') + 2 == t.size())  // "-0.00" reads "0.00"
        t.remove(0, 1);
    return t;
}
QString deg(double rad, int decimals = 2) {
    return num(rad / kDegree, decimals);
}

/// A header item: an absent one is shown as a visible blank line, never left out.
QString item(const QString& name, const QString& value) {
    const QString shown = value.trimmed().isEmpty()
                              ? QStringLiteral("<span style='color:#999'>________________</span>")
                              : esc(value);
    return QStringLiteral("<tr><td width='40%'>%1</td><td><b>%2</b></td></tr>")
        .arg(esc(name), shown);
}

QString headerRow(const QStringList& cells) {
    QString row = QStringLiteral("<tr>");
    for (const QString& c : cells)
        row += QStringLiteral("<th bgcolor='#dde3ea'>%1</th>").arg(esc(c));
    return row + QStringLiteral("</tr>");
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

QString html(const PassportInput& in, const Words& w) {
    const core::ProcessedRun& run = *in.run;
    const io::RawLogFile& f = *in.log;
    const auto& s = f.header.strings;
    const auto& site = f.log.site;
    QString h = QStringLiteral("<html><body style='font-family:\"DejaVu Sans\"; font-size:9pt'>");
    h += QStringLiteral("<h2>%1</h2>").arg(esc(w.title));
    h += QStringLiteral("<h3>%1</h3><table width='100%' cellpadding='1'>").arg(esc(w.wellData));
    const auto param = [&](const char* mnemonic) {
        for (const auto& p : f.parameters)
            if (QString::fromStdString(p.mnemonic)
                    .compare(QLatin1String(mnemonic), Qt::CaseInsensitive) == 0)
                return QString::fromStdString(p.value);
        return QString();
    };
    double mdMin = 0.0, mdMax = 0.0;
    if (!run.trajectory.empty()) {
        mdMin = run.trajectory.front().station.measuredDepth;
        mdMax = run.trajectory.back().station.measuredDepth;
    }
    h += item(w.field, QString::fromStdString(s.field));
    h += item(w.pad, QString::fromStdString(s.location));
    h += item(w.well, QString::fromStdString(s.well));
    h += item(w.company, QString::fromStdString(s.company));
    h += item(w.service, QString::fromStdString(s.serviceCompany));
    h += item(w.tool, QString::fromStdString(s.tool));
    h += item(w.serial, QString::fromStdString(s.serialNumber));
    h += item(w.calibration, param("CALD"));
    h += item(w.surveyDate, QString::fromStdString(s.date));
    h += item(w.interval,
              run.trajectory.empty()
                  ? QString()
                  : QStringLiteral("%1 – %2 %3").arg(num(mdMin, 2), num(mdMax, 2), w.metre));
    h += item(w.crew, param("CREW"));
    h += item(w.lat, deg(site.latitude, 6) + QStringLiteral(" °"));
    h += item(w.lon, deg(site.longitude, 6) + QStringLiteral(" °"));
    h += item(w.latitudeUsed, deg(site.latitude, 6) + QStringLiteral(" °") +
                                  (f.latitudeFromOption ? QStringLiteral(" (option)") : QString()));
    h += item(w.grid, in.gridName);
    h += item(w.wellheadGrid, in.wellheadGrid
                                  ? QStringLiteral("%1, %2").arg(num(in.wellheadGrid->northing, 2),
                                                                 num(in.wellheadGrid->easting, 2))
                                  : QString());
    h += item(w.convergence,
              in.convergence ? deg(*in.convergence, 4) + QStringLiteral(" °") : QString());
    h += item(w.ekb, site.rotaryTableElevation
                         ? num(*site.rotaryTableElevation, 2) + QStringLiteral(" m")
                         : QString());
    h += item(w.ground, site.groundElevation
                            ? num(*site.groundElevation, 2) + QStringLiteral(" ") + w.metre
                            : QString());
    h += QStringLiteral("</table>");

    // The inclinometry table: its header row repeats on every page (headerRowCount below).
    h += QStringLiteral("<h3>%1</h3>").arg(esc(w.inclinometry)) + tableStart();
    h += headerRow({w.md, w.inc, w.azTrue, w.azGrid, w.tvd, w.stretch, w.absDepth, w.north, w.east,
                    w.disp, w.dispAz, w.dls});
    for (std::size_t i = 0; i < run.trajectory.size(); ++i) {
        const core::TrajectoryPoint& p = run.trajectory[i];
        const QString grid = i < in.grid.size() ? deg(in.grid[i].gridAzimuth) : QString();
        const QString absDepth = site.rotaryTableElevation
                                     ? num(*site.rotaryTableElevation - p.verticalDepth, 2)
                                     : QString();
        h += row({num(p.station.measuredDepth, 2), deg(p.station.inclination),
                  deg(p.station.azimuth), grid, num(p.verticalDepth, 2),
                  num(p.station.measuredDepth - p.verticalDepth, 2), absDepth, num(p.north, 2),
                  num(p.east, 2), num(p.displacement(), 2), deg(p.displacementAzimuth()),
                  num(p.doglegSeverity / kDegree * 10.0, 2)});
    }
    h += QStringLiteral("</table>");

    h += QStringLiteral("<h3>%1</h3>").arg(esc(w.qcTitle)) + tableStart();
    h += headerRow({w.station, w.md, w.status, w.positions, w.formula, w.sigmaAz, w.earthRate,
                    w.why, w.flags});
    int n = 0;
    bool anyWhipstock = false;
    for (const core::StationReport& st : run.run.point.stations) {
        ++n;
        const core::StationResult* r = st.ok && st.result ? &*st.result : nullptr;
        QString flags;
        for (const std::string& fl : st.flags)
            flags +=
                (flags.isEmpty() ? QString() : QStringLiteral("; ")) + QString::fromStdString(fl);
        h += row({QString::number(n), num(st.segment.depth, 2), st.ok ? w.ok : w.rejected,
                  QString::number(st.segment.positions.size()),
                  r ? QString::fromUtf8(core::toString(r->formula).data()) : QString(),
                  r && r->azimuthDefined ? deg(r->azimuth.sigma) : QString(),
                  r ? num(core::units::radpsToDegph(r->earthRateCheck), 3) : QString(),
                  QString::fromStdString(st.reason), flags});
        anyWhipstock = anyWhipstock || (r && r->inclination.value < 5.0 * kDegree);
    }
    h += QStringLiteral("</table>");

    if (!run.comparison.empty()) {
        h += QStringLiteral("<h3>%1</h3>").arg(esc(w.inOut)) + tableStart();
        h += headerRow({w.md, w.dInc, w.dAz, w.accepted});
        for (const core::ComparisonRow& c : run.comparison)
            h += row({num(c.measuredDepth, 2), deg(c.inclinationDifference, 3),
                      deg(c.azimuthDifference, 3), c.accepted ? w.yes : w.no});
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
            h += row({QString::number(n), num(st.segment.depth, 2), deg(r.inclination.value),
                      deg(r.housingHeading.value), deg(r.housingHeading.sigma),
                      r.toolfaceDefined ? deg(r.housingToolface.value) : QString(),
                      r.toolfaceDefined ? deg(r.housingToolface.sigma) : QString()});
        }
        h += QStringLiteral("</table>");
    }
    h += QStringLiteral("<h3>%1</h3><pre style='font-size:7pt'>%2</pre>")
             .arg(esc(w.settings), esc(in.settingsText));
    h += QStringLiteral("<p>%1: Apsida %2 — %3</p>")
             .arg(esc(w.version), esc(in.version),
                  esc(QFileInfo(QString::fromStdString(f.path)).fileName()));
    return h + QStringLiteral("</body></html>");
}

/// A framed plot area with a title; returns the inner rectangle.
QRectF frame(QPainter& p, const QRectF& r, const QString& title, double u) {
    p.setPen(QPen(Qt::black, 0));
    p.setFont(QFont(QStringLiteral("DejaVu Sans"), 9, QFont::Bold));
    p.drawText(r.adjusted(0, 0, 0, -r.height() + 16 * u), Qt::AlignLeft, title);
    const QRectF inner = r.adjusted(40 * u, 22 * u, -10 * u, -24 * u);
    p.setPen(QPen(QColor(120, 120, 120), 0));
    p.drawRect(inner);
    return inner;
}

/// A polyline of (x, y) in data units fitted into the rectangle, equal scales when asked.
void polyline(QPainter& p, const QRectF& r, const std::vector<QPointF>& pts, bool equal, bool yDown,
              const QColor& colour, bool markers) {
    if (pts.empty())
        return;
    double x0 = pts[0].x(), x1 = x0, y0 = pts[0].y(), y1 = y0;
    for (const QPointF& q : pts) {
        x0 = std::min(x0, q.x());
        x1 = std::max(x1, q.x());
        y0 = std::min(y0, q.y());
        y1 = std::max(y1, q.y());
    }
    double sx = r.width() / std::max(1e-9, x1 - x0), sy = r.height() / std::max(1e-9, y1 - y0);
    if (equal)
        sx = sy = std::min(sx, sy);
    auto map = [&](const QPointF& q) {
        const double y = yDown ? r.top() + (q.y() - y0) * sy : r.bottom() - (q.y() - y0) * sy;
        return QPointF(r.left() + (q.x() - x0) * sx, y);
    };
    QPainterPath path(map(pts[0]));
    for (const QPointF& q : pts)
        path.lineTo(map(q));
    p.setPen(QPen(colour, 1.5));
    p.drawPath(path);
    if (markers) {
        p.setBrush(colour);
        for (const QPointF& q : pts)
            p.drawEllipse(map(q), 2.0, 2.0);
        p.setBrush(Qt::NoBrush);
    }
    p.setPen(QPen(Qt::black, 0));
    p.setFont(QFont(QStringLiteral("DejaVu Sans"), 7));
    p.drawText(QRectF(r.left() - 40, r.top(), 38, 12), Qt::AlignRight,
               QString::number(yDown ? y0 : y1, 'f', 0));
    p.drawText(QRectF(r.left() - 40, r.bottom() - 12, 38, 12), Qt::AlignRight,
               QString::number(yDown ? y1 : y0, 'f', 0));
    p.drawText(QRectF(r.left(), r.bottom() + 2, 60, 12), Qt::AlignLeft,
               QString::number(x0, 'f', 0));
    p.drawText(QRectF(r.right() - 60, r.bottom() + 2, 60, 12), Qt::AlignRight,
               QString::number(x1, 'f', 0));
}

void drawRose(QPainter& p, const QRectF& r, const core::ProcessedRun& run, double u) {
    const QPointF c = r.center();
    const double radius = std::min(r.width(), r.height()) / 2.0 - 14.0 * u;
    p.setPen(QPen(QColor(120, 120, 120), 0));
    p.drawEllipse(c, radius, radius);
    p.setFont(QFont(QStringLiteral("DejaVu Sans"), 8, QFont::Bold));
    const char* names[] = {"N", "E", "S", "W"};
    for (int k = 0; k < 4; ++k) {
        const double a = k * 90.0 * kDegree;  // clockwise from north, up
        const QPointF at(c.x() + (radius + 8 * u) * std::sin(a),
                         c.y() - (radius + 8 * u) * std::cos(a));
        p.drawText(QRectF(at.x() - 8 * u, at.y() - 7 * u, 16 * u, 14 * u), Qt::AlignCenter,
                   QString::fromLatin1(names[k]));
    }
    int n = 0;
    for (const core::StationReport& st : run.run.point.stations) {
        ++n;
        if (!st.ok || !st.result)
            continue;
        const double a = st.result->housingHeading.value;
        const double s = st.result->housingHeading.sigma;
        const double ring = radius * (0.35 + 0.6 * (n % 5) / 5.0);
        QPainterPath wedge(c);
        wedge.arcTo(QRectF(c.x() - ring, c.y() - ring, 2 * ring, 2 * ring),
                    90.0 - (a + s) / kDegree, 2 * s / kDegree);
        wedge.closeSubpath();
        p.setPen(Qt::NoPen);
        p.setBrush(QColor(80, 140, 220, 90));
        p.drawPath(wedge);
        p.setBrush(QColor(30, 90, 180));
        const QPointF at(c.x() + ring * std::sin(a), c.y() - ring * std::cos(a));
        p.drawEllipse(at, 2.5 * u, 2.5 * u);
        p.setPen(QPen(Qt::black, 0));
        p.setFont(QFont(QStringLiteral("DejaVu Sans"), 6));
        p.drawText(at + QPointF(4 * u, -3 * u), QString::number(n));
        p.setBrush(Qt::NoBrush);
    }
}

void drawPlots(QPainter& p, const QRectF& page, const PassportInput& in, const Words& w, double u) {
    const core::ProcessedRun& run = *in.run;
    p.setFont(QFont(QStringLiteral("DejaVu Sans"), 12, QFont::Bold));
    p.drawText(page.adjusted(0, 0, 0, -page.height() + 24 * u), Qt::AlignLeft, w.plots);
    const double gap = 20 * u, half = (page.width() - gap) / 2.0, top = page.top() + 30 * u;
    const double h = (page.height() - 60 * u) / 2.0;
    const QRectF cells[4] = {QRectF(page.left(), top, half, h),
                             QRectF(page.left() + half + gap, top, half, h),
                             QRectF(page.left(), top + h + gap, half, h),
                             QRectF(page.left() + half + gap, top + h + gap, half, h)};
    std::vector<QPointF> plan, section, sigma;
    double sectionAz = 0.0;
    if (!run.trajectory.empty())
        sectionAz = run.trajectory.back().displacementAzimuth();
    for (const core::TrajectoryPoint& t : run.trajectory) {
        plan.emplace_back(t.east, t.north);
        section.emplace_back(t.north * std::cos(sectionAz) + t.east * std::sin(sectionAz),
                             t.verticalDepth);
    }
    for (const core::SurveyPoint& s : run.run.survey)
        if (s.azimuthDefined)
            sigma.emplace_back(s.station.measuredDepth, s.azimuthSigma / kDegree);
    polyline(p, frame(p, cells[0], w.plan, u), plan, true, false, QColor(20, 60, 160), u);
    polyline(p, frame(p, cells[1], w.section, u), section, true, true, QColor(20, 60, 160), u);
    polyline(p, frame(p, cells[2], w.azError, u), sigma, false, false, QColor(200, 90, 20), u);
    drawRose(p, frame(p, cells[3], w.rose, u), run, u);
}

}  // namespace

bool writePassport(const QString& path, const PassportInput& in, QString* error) {
    if (!in.run || !in.log) {
        if (error)
            *error = QStringLiteral("nothing to report");
        return false;
    }
    const Words w = words(in.language);
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        if (error)
            *error = path + QStringLiteral(": cannot write: ") + file.errorString();
        return false;
    }
    {
        QPdfWriter pdf(&file);
        pdf.setPageSize(QPageSize(QPageSize::A4));
        pdf.setPageOrientation(QPageLayout::Landscape);  // the inclinometry table has 12 columns
        pdf.setPageMargins(QMarginsF(15, 15, 15, 15), QPageLayout::Millimeter);
        pdf.setResolution(300);
        pdf.setTitle(w.title + QStringLiteral(" — ") +
                     QString::fromStdString(in.log->header.strings.well));
        pdf.setCreator(QStringLiteral("Apsida ") + in.version);
        QPainter painter(&pdf);
        const QRectF page = pdf.pageLayout().paintRectPixels(pdf.resolution());
        const double scale = pdf.resolution() / 72.0;  // points → device pixels
        // The layout measures fonts on the PDF device, so the page is in its pixels; a strip at
        // the bottom is left for the page number.
        const double footer = 14.0 * scale;
        QTextDocument doc;
        doc.documentLayout()->setPaintDevice(&pdf);
        doc.setPageSize(QSizeF(page.width(), page.height() - footer));
        doc.setHtml(html(in, w));
        // The data tables (every table but the well data) repeat their header row on each page.
        std::vector<QTextTable*> tables;
        for (QTextBlock b = doc.begin(); b.isValid(); b = b.next()) {
            QTextTable* t = QTextCursor(b).currentTable();
            if (t && std::find(tables.begin(), tables.end(), t) == tables.end())
                tables.push_back(t);
        }
        for (std::size_t k = 1; k < tables.size(); ++k) {
            QTextTableFormat f = tables[k]->format();
            f.setHeaderRowCount(1);
            tables[k]->setFormat(f);
        }
        // Lay everything out again: without it the blocks after a changed table keep stale
        // positions and are not painted (Qt 6.4).
        doc.markContentsDirty(0, doc.characterCount());
        const double pageHeight = doc.pageSize().height();
        // The laid-out height, not pageCount(): the header rows set above re-layout the tables.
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
        drawPlots(painter, QRectF(0, 0, page.width(), page.height() - footer), in, w, scale);
        painter.setFont(QFont(QStringLiteral("DejaVu Sans"), 7));
        painter.drawText(QRectF(0, page.height() - 40, page.width(), 40),
                         Qt::AlignRight | Qt::AlignBottom,
                         QStringLiteral("%1 %2 / %3").arg(w.page).arg(pages + 1).arg(pages + 1));
        painter.end();
    }
    if (!file.commit()) {
        if (error)
            *error = path + QStringLiteral(": cannot write: ") + file.errorString();
        return false;
    }
    return true;
}

}  // namespace apsida::report
