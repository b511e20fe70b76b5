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
#include "PlotMapping.h"
#include "core/base/Units.h"
#include "core/uncertainty/OneAxisUncertainty.h"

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
    // The accuracy statement: title, table columns, the sources, the sentences (with %n).
    QString accuracy, accSource, accStation, accContinuous, accMajor, accMinor, accMajorAz,
        accHighSide, accLateral, accSigmaTvd, accTvd95, accModel, accConfidence, accAxes, accRows,
        accBottom, accNotStated, ellipses, ellipsesScaled, ellipsesToScale;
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
                QString::fromUtf8("м"),
                QString::fromUtf8("Оценка точности"),
                QString::fromUtf8("Вид съёмки"),
                QString::fromUtf8("точечная"),
                QString::fromUtf8("непрерывная"),
                QString::fromUtf8("Эллипс в плане 95 %: большая полуось, м"),
                QString::fromUtf8("Малая полуось, м"),
                QString::fromUtf8("Азимут большой оси, °"),
                QString::fromUtf8("В апсидальной плоскости ±, м"),
                QString::fromUtf8("Поперёк апсидальной плоскости ±, м"),
                QString::fromUtf8("σ вертикальной глубины, м"),
                QString::fromUtf8("Вертикальная глубина ± 95 %, м"),
                QString::fromUtf8(
                    "Модель: %1, собственная модель прибора (соглашения §3–§7): у каждой точки "
                    "точечной съёмки — предсказанная σ азимута по выбранной для неё формуле и σ "
                    "зенитного угла, у каждой точки непрерывной съёмки — σ азимута после увязки "
                    "интервала по точкам; погрешности масштабного коэффициента ДУС и широты общие "
                    "для всего замера, погрешность азимута интервала непрерывной съёмки общая для "
                    "интервала и двух его точек; распространены по интервалам метода минимальной "
                    "кривизны."),
                QString::fromUtf8(
                    "Доверительная вероятность: эллипсы погрешностей — 95 % на плоскости (полуоси "
                    "k = 2.45 σ); вертикальная глубина — ± 95 % по одной координате (1.96 σ). "
                    "Относительно первой точки замера (глубина по стволу %1 м): участок выше неё "
                    "(от точки привязки или устья) не учтён."),
                QString::fromUtf8(
                    "«В апсидальной плоскости» и «поперёк апсидальной плоскости»: полуширина "
                    "эллипса 95 % в плоскости, нормальной к оси скважины, вдоль апсидальной "
                    "плоскости и поперёк неё."),
                QString::fromUtf8("Приведены все точки точечной съёмки; из точек непрерывной "
                                  "съёмки — первая на каждые %1 м (все точки — в таблице "
                                  "инклинометрии) и самая глубокая."),
                QString::fromUtf8(
                    "На глубине по стволу %1 м положение забоя находится внутри эллипса с "
                    "полуосями %2 м × %3 м (95 %), азимут большой оси %4°; вертикальная глубина "
                    "± %5 м (95 %)."),
                QString::fromUtf8("Точность не оценена: %1."),
                QString::fromUtf8("Эллипсы погрешностей 95 % (%1)"),
                QString::fromUtf8("увеличены ×%1"),
                QString::fromUtf8("в масштабе плана")};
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
            QStringLiteral("m"),
            QStringLiteral("Accuracy statement"),
            QStringLiteral("Source"),
            QStringLiteral("station"),
            QStringLiteral("continuous"),
            QStringLiteral("Plan ellipse 95 %: semi-major, m"),
            QStringLiteral("Semi-minor, m"),
            QStringLiteral("Major-axis azimuth, °"),
            QStringLiteral("High side ±, m"),
            QStringLiteral("Lateral ±, m"),
            QStringLiteral("σ TVD, m"),
            QStringLiteral("TVD ± 95 %, m"),
            QStringLiteral("Model: %1, the tool's own (conventions §3–§7): each station carries "
                           "the predicted σ of the azimuth formula selected for it and its σ of "
                           "inclination, each continuous point its σ of azimuth after the span's "
                           "closure on its stations; the gyro scale factor and the latitude are "
                           "errors common to the run, a continuous span's azimuth error is common "
                           "to the span and its two stations; propagated through the "
                           "minimum-curvature courses."),
            QStringLiteral("Confidence: the error ellipses 95 % in 2D (semi-axes k = 2.45 σ); TVD "
                           "± 95 % in 1D (1.96 σ). Relative to the first survey point (MD %1 m): "
                           "the course above it (from the tie-on or the wellhead) is not "
                           "included."),
            QStringLiteral("High side and lateral: the half-widths of the 95 % ellipse in the "
                           "plane normal to the hole, along the high side and across it."),
            QStringLiteral("Every station is listed; of the continuous points the first of every "
                           "%1 m (the inclinometry table has them all) and the deepest point."),
            QStringLiteral("At MD %1 m the bottom-hole position lies within an ellipse of %2 m × "
                           "%3 m semi-axes (95 %), major axis at azimuth %4°; TVD ± %5 m (95 %)."),
            QStringLiteral("Accuracy not stated: %1."),
            QStringLiteral("95 % ellipses (%1)"),
            QStringLiteral("drawn %1× enlarged"),
            QStringLiteral("to the plan's scale")};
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

/// The accuracy statement: the model, the confidence, what it is relative to, the table and the
/// bottom-hole sentence; without a covariance only the reason (never zeros).
QString accuracyHtml(const AccuracyStatement& acc, const Words& w) {
    QString h = QStringLiteral("<h3>%1</h3>").arg(esc(w.accuracy));
    if (!acc.stated || acc.rows.empty())
        return h + QStringLiteral("<p>%1</p>")
                       .arg(esc(w.accNotStated.arg(QString::fromStdString(acc.note))));
    h += QStringLiteral("<p>%1</p><p>%2</p>")
             .arg(esc(w.accModel.arg(QLatin1String(core::kOneAxisModelName))),
                  esc(w.accConfidence.arg(num(acc.referenceDepth, 2))));
    h += tableStart();
    h += headerRow({w.md, w.accSource, w.accMajor, w.accMinor, w.accMajorAz, w.accHighSide,
                    w.accLateral, w.accSigmaTvd, w.accTvd95});
    // A circle (the reference point) has no major axis: its azimuth is left blank, not 0.
    const auto axis = [](const core::PointAccuracy& a) {
        return a.orientationDefined ? deg(a.horizontal.orientation, 1) : QStringLiteral("—");
    };
    for (const AccuracyRow& r : acc.rows) {
        const core::PointAccuracy& a = r.accuracy;
        h += row({num(r.measuredDepth, 2),
                  r.source == core::SurveySource::Station ? w.accStation : w.accContinuous,
                  num(a.horizontal.semiMajor, 2), num(a.horizontal.semiMinor, 2), axis(a),
                  num(a.highSide, 2), num(a.lateral, 2), num(a.sigmaVertical, 2),
                  num(a.vertical95, 2)});
    }
    h += QStringLiteral("</table><p>%1").arg(esc(w.accAxes));
    if (acc.continuousInterval > 0.0)
        h += QStringLiteral(" ") + esc(w.accRows.arg(num(acc.continuousInterval, 1)));
    const AccuracyRow& b = acc.rows.back();
    h += QStringLiteral("</p><p><b>%1</b></p>")
             .arg(esc(w.accBottom.arg(num(b.measuredDepth, 2),
                                      num(b.accuracy.horizontal.semiMajor, 2),
                                      num(b.accuracy.horizontal.semiMinor, 2), axis(b.accuracy),
                                      num(b.accuracy.vertical95, 2))));
    return h;
}

/// The words of the processing parameters' table.
struct ParameterWords {
    QString estimator, estimatorName[3], formula, formulaName[5], step, spans, spansClosed,
        spansOpen, grid, gridNone, latitude, fromLog, fromSettings, start, tieSource[3], tieValues,
        doglegPer, log, logValue, software, processedAt;
};

ParameterWords parameterWords(const QString& lang) {
    if (lang == QStringLiteral("ru"))
        return {
            QString::fromUtf8("Оценка составляющих скорости"),
            {QString::fromUtf8("метод наименьших квадратов (LSQ)"),
             QString::fromUtf8("замкнутая форма, исправленная"),
             QString::fromUtf8("замкнутая форма статьи")},
            QString::fromUtf8("Формула азимута"),
            {QString::fromUtf8("автоматически: меньшая σ из sin и tg"),
             QString::fromUtf8("правило статьи (sin или tg)"), QStringLiteral("sin"),
             QStringLiteral("tg"), QString::fromUtf8("максимальное правдоподобие (ML)")},
            QString::fromUtf8("Шаг точек непрерывной съёмки"),
            QString::fromUtf8("Интервалы непрерывной съёмки"),
            QString::fromUtf8("увязаны по точке в конце интервала"),
            QString::fromUtf8("без увязки в конце"),
            QString::fromUtf8("Картографическая проекция"),
            QString::fromUtf8("не задана"),
            QString::fromUtf8("Широта, принятая в расчёте"),
            QString::fromUtf8("из файла замера"),
            QString::fromUtf8("задана пользователем"),
            QString::fromUtf8("Начало траектории"),
            {QString::fromUtf8("точка привязки, заданная пользователем"),
             QString::fromUtf8("точка привязки из файла замера (TIE*)"),
             QString::fromUtf8("точки привязки нет: ствол выше первой точки принят "
                               "вертикальным от устья")},
            QString::fromUtf8("глубина %1 м, вертикальная глубина %2 м, север %3 м, восток %4 м"),
            QString::fromUtf8("Интенсивность искривления на"),
            QString::fromUtf8("Файл замера"),
            QString::fromUtf8("%1 (%2 байт)"),
            QString::fromUtf8("Программа"),
            QString::fromUtf8("Дата обработки")};
    return {QStringLiteral("Rate estimator"),
            {QStringLiteral("least squares (LSQ)"), QStringLiteral("closed form, corrected"),
             QStringLiteral("the paper's closed form")},
            QStringLiteral("Azimuth formula"),
            {QStringLiteral("automatic: the smaller σ of sin and tg"),
             QStringLiteral("the paper's rule (sin or tg)"), QStringLiteral("sin"),
             QStringLiteral("tg"), QStringLiteral("maximum likelihood (ML)")},
            QStringLiteral("Continuous output step"),
            QStringLiteral("Continuous spans"),
            QStringLiteral("closed on the station after them"),
            QStringLiteral("open-ended"),
            QStringLiteral("Map grid"),
            QStringLiteral("none"),
            QStringLiteral("Latitude used"),
            QStringLiteral("the log's"),
            QStringLiteral("set by the user"),
            QStringLiteral("Trajectory start"),
            {QStringLiteral("the user's tie-on"), QStringLiteral("the log's tie-on (TIE*)"),
             QStringLiteral("no tie-on: the path above the first point is taken as vertical from "
                            "the wellhead")},
            QStringLiteral("MD %1 m, TVD %2 m, north %3 m, east %4 m"),
            QStringLiteral("Dogleg severity per"),
            QStringLiteral("Raw log"),
            QStringLiteral("%1 (%2 bytes)"),
            QStringLiteral("Software"),
            QStringLiteral("Processed on")};
}

/// The processing parameters of run::describe, worded: one (name, value) per row.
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
    rows.emplace_back(w.step, num(d.outputStep, 2) + metre);
    rows.emplace_back(w.spans, d.spansClosed ? w.spansClosed : w.spansOpen);
    rows.emplace_back(w.grid, d.gridName.empty() ? w.gridNone : QString::fromStdString(d.gridName));
    rows.emplace_back(w.latitude, deg(d.latitudeUsed, 6) + QStringLiteral(" °, ") +
                                      (d.latitudeFromSettings ? w.fromSettings : w.fromLog));
    // TieSource: User, Log, VerticalAbove (core/processing/Processing.h), in that order.
    QString start = w.tieSource[static_cast<int>(d.tieSource)];
    if (d.tieOn && d.tieSource != core::TieSource::VerticalAbove)
        start += QStringLiteral(": ") +
                 w.tieValues.arg(num(d.tieOn->measuredDepth, 2), num(d.tieOn->verticalDepth, 2),
                                 num(d.tieOn->north, 2), num(d.tieOn->east, 2));
    rows.emplace_back(w.start, start);
    rows.emplace_back(w.doglegPer, QString::number(d.doglegPer) + metre);
    rows.emplace_back(
        w.log,
        w.logValue.arg(QString::fromStdString(d.logName)).arg(static_cast<qulonglong>(d.logSize)));
    rows.emplace_back(w.software,
                      QStringLiteral("Apsida ") + QString::fromStdString(d.softwareVersion));
    rows.emplace_back(w.processedAt, QDateTime::fromSecsSinceEpoch(in.processedAt, Qt::UTC)
                                             .toString(QStringLiteral("yyyy-MM-dd HH:mm")) +
                                         QStringLiteral(" UTC"));
    return rows;
}

QString html(const PassportInput& in, const Words& w, const AccuracyStatement& acc) {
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
    const io::RunDescription& d = in.description;
    const ParameterWords pw = parameterWords(in.language);
    // The log's own LATI here (blank when it has none); the latitude the processing took, and
    // where it came from, among the processing parameters below.
    h += item(w.lat, d.latitudeOfLog ? deg(*d.latitudeOfLog, 6) + QStringLiteral(" °") : QString());
    h += item(w.lon, deg(site.longitude, 6) + QStringLiteral(" °"));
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
    h += accuracyHtml(acc, w);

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
    h += QStringLiteral("<h3>%1</h3><table width='100%' cellpadding='1'>").arg(esc(w.settings));
    for (const auto& [name, value] : parameterRows(in, pw))
        h += item(name, value);
    h += QStringLiteral("</table>");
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

/// A polyline of (x, y) in data units on a plot's mapping, with the bounds at the frame's corners
/// (u: device pixels per point).
void polyline(QPainter& p, const QRectF& r, const PlotMapping& m, const std::vector<QPointF>& pts,
              const QColor& colour, bool markers, double u) {
    if (pts.empty())
        return;
    const std::vector<QPointF> page = m.map(pts);
    QPainterPath path(page[0]);
    for (const QPointF& q : page)
        path.lineTo(q);
    p.setPen(QPen(colour, 1.5));
    p.drawPath(path);
    if (markers) {
        p.setBrush(colour);
        for (const QPointF& q : page)
            p.drawEllipse(q, 2.0, 2.0);
        p.setBrush(Qt::NoBrush);
    }
    p.setPen(QPen(Qt::black, 0));
    p.setFont(QFont(QStringLiteral("DejaVu Sans"), 7));
    // The label boxes in points (they were device pixels: 12 px at 300 dpi cut the digits).
    p.drawText(QRectF(r.left() - 40 * u, r.top(), 38 * u, 12 * u), Qt::AlignRight | Qt::AlignTop,
               QString::number(m.yDown() ? m.yMin() : m.yMax(), 'f', 0));
    p.drawText(QRectF(r.left() - 40 * u, r.bottom() - 12 * u, 38 * u, 12 * u),
               Qt::AlignRight | Qt::AlignBottom,
               QString::number(m.yDown() ? m.yMax() : m.yMin(), 'f', 0));
    p.drawText(QRectF(r.left(), r.bottom() + 2 * u, 60 * u, 12 * u), Qt::AlignLeft,
               QString::number(m.xMin(), 'f', 0));
    p.drawText(QRectF(r.right() - 60 * u, r.bottom() + 2 * u, 60 * u, 12 * u), Qt::AlignRight,
               QString::number(m.xMax(), 'f', 0));
}

void polyline(QPainter& p, const QRectF& r, const std::vector<QPointF>& pts, bool equal, bool yDown,
              const QColor& colour, double u) {
    polyline(p, r, PlotMapping(r, pts, equal, yDown), pts, colour, true, u);
}

const QColor kEllipseLine(235, 140, 60);
const QColor kEllipseFill(250, 200, 150, 90);

/// The plan (x east, y north, equal scales) with the 95 % horizontal ellipses at the statement's
/// points, enlarged by a stated factor when they would be too small to see, and their caption.
void drawPlan(QPainter& p, const QRectF& r, const std::vector<QPointF>& plan,
              const AccuracyStatement& acc, const Words& w, double u) {
    std::vector<std::vector<QPointF>> outlines;
    double magnification = 1.0;
    if (acc.stated && !plan.empty()) {
        const PlotMapping path(r, plan, true, false);
        const double extent = std::max(path.xMax() - path.xMin(), path.yMax() - path.yMin());
        double largest = 0.0;
        for (const AccuracyRow& row : acc.rows)
            largest = std::max(largest, row.accuracy.horizontal.semiMajor);
        magnification = core::ellipseDisplayScale(largest, extent, kPlanEllipseShare);
        for (const AccuracyRow& row : acc.rows)
            if (row.accuracy.horizontal.semiMajor > 0.0)
                outlines.push_back(planEllipseOutline(row.north, row.east, row.accuracy.horizontal,
                                                      magnification));
    }
    // The fit holds the ellipses too, a little inside the frame, so that none is cut by it.
    std::vector<QPointF> fit = plan;
    for (const auto& o : outlines)
        fit.insert(fit.end(), o.begin(), o.end());
    const PlotMapping m(outlines.empty() ? r : r.adjusted(4 * u, 4 * u, -4 * u, -4 * u), fit, true,
                        false);
    p.save();
    p.setClipRect(r);
    p.setPen(QPen(kEllipseLine, 1.5));
    p.setBrush(kEllipseFill);
    for (const auto& o : outlines) {
        const std::vector<QPointF> page = m.map(o);
        p.drawPolygon(page.data(), static_cast<int>(page.size()));
    }
    p.restore();
    polyline(p, r, m, plan, QColor(20, 60, 160), true, u);
    if (outlines.empty())
        return;
    // The caption: a swatch and "95 % ellipses (apsida-1ax), drawn N× enlarged".
    const QString caption =
        w.ellipses.arg(QLatin1String(core::kOneAxisModelName)) + QStringLiteral(", ") +
        (magnification > 1.0 ? w.ellipsesScaled.arg(QString::number(magnification, 'g', 6))
                             : w.ellipsesToScale);
    // Centred under the frame, between the axis labels, where it covers no data.
    const QFont font(QStringLiteral("DejaVu Sans"), 7);
    p.setFont(font);
    const double width = QFontMetricsF(font, p.device()).horizontalAdvance(caption);
    const double left = r.center().x() - (width + 18 * u) / 2.0, top = r.bottom() + 2 * u;
    const QRectF swatch(left, top + 2.5 * u, 14 * u, 7 * u);
    p.setPen(QPen(kEllipseLine, 1.5));
    p.setBrush(kEllipseFill);
    p.drawEllipse(swatch);
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(Qt::black, 0));
    p.drawText(QRectF(swatch.right() + 4 * u, top, width + 2 * u, 12 * u),
               Qt::AlignLeft | Qt::AlignVCenter, caption);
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

void drawPlots(QPainter& p, const QRectF& page, const PassportInput& in, const Words& w,
               const AccuracyStatement& acc, double u) {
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
    drawPlan(p, frame(p, cells[0], w.plan, u), plan, acc, w, u);
    polyline(p, frame(p, cells[1], w.section, u), section, true, true, QColor(20, 60, 160), u);
    polyline(p, frame(p, cells[2], w.azError, u), sigma, false, false, QColor(200, 90, 20), u);
    drawRose(p, frame(p, cells[3], w.rose, u), run, u);
}

}  // namespace

bool renderPassport(const PassportInput& in, QByteArray* pdfBytes, QString* error) {
    if (!in.run || !in.log) {
        if (error)
            *error = QStringLiteral("nothing to report");
        return false;
    }
    const Words w = words(in.language);
    const AccuracyStatement acc = accuracyStatement(*in.run);
    QBuffer file(pdfBytes);
    if (!file.open(QIODevice::WriteOnly)) {
        if (error)
            *error = QStringLiteral("passport: ") + file.errorString();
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
        pdf.setCreator(QStringLiteral("Apsida ") +
                       QString::fromStdString(in.description.softwareVersion));
        QPainter painter(&pdf);
        const QRectF page = pdf.pageLayout().paintRectPixels(pdf.resolution());
        const double scale = pdf.resolution() / 72.0;  // points → device pixels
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
        drawPlots(painter, QRectF(0, 0, page.width(), page.height() - footer), in, w, acc, scale);
        painter.setFont(QFont(QStringLiteral("DejaVu Sans"), 7));
        painter.drawText(QRectF(0, page.height() - 40, page.width(), 40),
                         Qt::AlignRight | Qt::AlignBottom,
                         QStringLiteral("%1 %2 / %3").arg(w.page).arg(pages + 1).arg(pages + 1));
        painter.end();
    }
    file.close();
    return true;
}

}  // namespace apsida::report
