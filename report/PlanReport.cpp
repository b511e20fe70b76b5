#include "PlanReport.h"

#include <QAbstractTextDocumentLayout>
#include <QBuffer>
#include <QFont>
#include <QMarginsF>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QStringList>
#include <QTextDocument>
#include <cmath>

#include "core/base/Units.h"
#include "text/Numbers.h"
#include "text/Wording.h"

namespace apsida::report {

namespace {

struct PlanWords {
    QString title, well, latitude, tool, mode, point, continuous, tolerance, horizontal, tvd, none,
        programme, kind, station, span, md, positions, dwell, formula, note, predicted, ellipse,
        method, rigTime, hours, minutes, verdict, meets, fails, binding, bindingH, bindingV,
        cheaper, cheaperStation, fewerStations, initial, closing, quadrantExtra, quadrantNeighbour,
        intermediate, afterBridge, spanNote, more, sigmaA, allan, relative, chance, metre, second,
        depth, azimuthTolerance, bindingA, worstAzimuth;
};

PlanWords planWords(const QString& language) {
    if (language == QStringLiteral("ru"))
        return {
            QStringLiteral("Программа инклинометрии"),
            QStringLiteral("Проектный профиль"),
            QStringLiteral("Широта"),
            QStringLiteral("Прибор"),
            QStringLiteral("Режим"),
            QStringLiteral("точечный замер"),
            QStringLiteral("непрерывный замер"),
            QStringLiteral("Допуск (95 %, на забое)"),
            QStringLiteral("по горизонтали"),
            QStringLiteral("по вертикали"),
            QStringLiteral("не задан"),
            QStringLiteral("Программа"),
            QStringLiteral("Вид"),
            QStringLiteral("точка"),
            QStringLiteral("интервал"),
            QStringLiteral("Глубина, м"),
            QStringLiteral("Положений"),
            QStringLiteral("Выдержка, с"),
            QStringLiteral("Формула"),
            QStringLiteral("Примечание"),
            QStringLiteral("Прогноз точности на забое (относительно первой точки)"),
            QStringLiteral("эллипс 95 %"),
            QStringLiteral("погрешность метода минимальной кривизны"),
            QStringLiteral("Время на скважине"),
            QStringLiteral("ч"),
            QStringLiteral("мин"),
            QStringLiteral("Заключение"),
            QStringLiteral("программа обеспечивает допуск"),
            QStringLiteral(
                "ни одна программа в пределах возможностей прибора не обеспечивает допуск"),
            QStringLiteral("определяющее ограничение"),
            QStringLiteral("допуск по горизонтали"),
            QStringLiteral("допуск по вертикали"),
            QStringLiteral("На ступень дешевле"),
            QStringLiteral("программа на точке дешевле"),
            QStringLiteral("на одну точку меньше"),
            QStringLiteral("начальная точка"),
            QStringLiteral("замыкающая точка на забое"),
            QStringLiteral("слабый квадрант: добавить ещё одно положение"),
            QStringLiteral("слабый квадрант: ближе надёжная соседняя точка"),
            QStringLiteral("промежуточная точка: ограничивает дрейф"),
            QStringLiteral("после почти вертикального участка"),
            QStringLiteral("непрерывно до %1 м, не быстрее %2 м/с, рамка у апсидальной плоскости"),
            QStringLiteral("ещё %1 точек — в programme.csv"),
            QStringLiteral("σ азимута"),
            QStringLiteral("выдержка по Аллану"),
            QStringLiteral("относительно первой точки"),
            QStringLiteral("Вероятность, что истинная погрешность на забое в пределах допуска"),
            QStringLiteral("м"),
            QStringLiteral("с"),
            QStringLiteral("Глубина"),
            QStringLiteral("σ азимута каждой точки"),
            QStringLiteral("допуск по азимуту"),
            QStringLiteral("наибольшая σ азимута точки")};
    return {QStringLiteral("Survey programme"),
            QStringLiteral("Planned path"),
            QStringLiteral("Latitude"),
            QStringLiteral("Tool"),
            QStringLiteral("Mode"),
            QStringLiteral("point survey"),
            QStringLiteral("continuous survey"),
            QStringLiteral("Tolerance (95 %, at TD)"),
            QStringLiteral("horizontal"),
            QStringLiteral("TVD"),
            QStringLiteral("none"),
            QStringLiteral("Programme"),
            QStringLiteral("Kind"),
            QStringLiteral("station"),
            QStringLiteral("span"),
            QStringLiteral("MD, m"),
            QStringLiteral("Positions"),
            QStringLiteral("Dwell, s"),
            QStringLiteral("Formula"),
            QStringLiteral("Note"),
            QStringLiteral("Predicted accuracy at TD (relative to the first station)"),
            QStringLiteral("95 % ellipse"),
            QStringLiteral("minimum curvature's error"),
            QStringLiteral("Rig time"),
            QStringLiteral("h"),
            QStringLiteral("min"),
            QStringLiteral("Verdict"),
            QStringLiteral("the programme meets the tolerance"),
            QStringLiteral("no programme within the tool's limits meets the tolerance"),
            QStringLiteral("binding constraint"),
            QStringLiteral("the horizontal tolerance"),
            QStringLiteral("the TVD tolerance"),
            QStringLiteral("One notch cheaper"),
            QStringLiteral("a cheaper station programme"),
            QStringLiteral("one station fewer"),
            QStringLiteral("initial station"),
            QStringLiteral("closing station at TD"),
            QStringLiteral("quadrant-weak: add one more position"),
            QStringLiteral("quadrant-weak: a firm station nearer"),
            QStringLiteral("intermediate station: bounds the drift"),
            QStringLiteral("after the near-vertical stretch"),
            QStringLiteral(
                "continuous to %1 m at %2 m/s at most, the frame held near the apsidal plane"),
            QStringLiteral("%1 more stations: see programme.csv"),
            QStringLiteral("σ azimuth"),
            QStringLiteral("the gyro's Allan dwell"),
            QStringLiteral("relative to the first station"),
            QStringLiteral("Chance that the true error at TD is within the tolerance"),
            QStringLiteral("m"),
            QStringLiteral("s"),
            QStringLiteral("MD"),
            QStringLiteral("σ azimuth of every station"),
            QStringLiteral("the azimuth tolerance"),
            QStringLiteral("largest station σ azimuth")};
}

using text::fixed;

QString noteOf(const core::PlannedStop& s, const PlanWords& w) {
    switch (s.note) {
        case core::StopNote::Initial:
            return w.initial;
        case core::StopNote::Closing:
            return w.closing;
        case core::StopNote::QuadrantExtra:
            return w.quadrantExtra;
        case core::StopNote::QuadrantNeighbour:
            return w.quadrantNeighbour;
        case core::StopNote::Intermediate:
            return w.intermediate;
        case core::StopNote::AfterBridge:
            return w.afterBridge;
        case core::StopNote::None:
            break;
    }
    return {};
}

QString html(const PlanReportInput& in, const PlanWords& w) {
    const core::SurveyPlan& p = *in.plan;
    const core::ProgrammeEvaluation& e = p.programme;
    QString h;
    h += QStringLiteral("<h2>%1</h2>").arg(w.title);
    h += QStringLiteral("<p>%1: <b>%2</b>; %3 %4°; %5: %6; %7: %8.<br/>%9: %10 %11, %12 %13.</p>")
             .arg(w.well, in.planName.toHtmlEscaped(), w.latitude, text::degrees(in.latitude, 4),
                  w.tool, in.toolName.toHtmlEscaped(), w.mode,
                  p.mode == core::SurveyMode::Point ? w.point : w.continuous, w.tolerance,
                  w.horizontal,
                  in.toleranceHorizontal
                      ? fixed(*in.toleranceHorizontal, 2) + QStringLiteral(" ") + w.metre
                      : w.none,
                  w.tvd,
                  in.toleranceVertical
                      ? fixed(*in.toleranceVertical, 2) + QStringLiteral(" ") + w.metre
                      : w.none);
    if (in.toleranceAzimuth)  // after the tolerances' sentence, before its full stop
        h.insert(
            h.lastIndexOf(QStringLiteral(".</p>")),
            QStringLiteral(", %1 %2°")
                .arg(w.azimuthTolerance, fixed(core::units::radToDeg(*in.toleranceAzimuth), 3)));
    const long seconds = std::lround(e.rigTime);
    h += QStringLiteral("<p><b>%1</b>: %2 %3 %4 %5; %6 %7 %8.</p>")
             .arg(w.rigTime)
             .arg(seconds / 3600)
             .arg(w.hours)
             .arg((seconds % 3600) / 60)
             .arg(w.minutes, w.allan, fixed(p.allanDwell, 0), w.second);
    h += QStringLiteral("<h3>%1</h3>").arg(w.programme);
    h += QStringLiteral(
             "<table border='1' cellspacing='0' cellpadding='2' width='100%'><tr><th>%1</th>"
             "<th>%2</th><th>%3</th><th>%4</th><th>%5</th><th>%6, °</th><th>%7</th></tr>")
             .arg(w.kind, w.md, w.positions, w.dwell, w.formula, w.sigmaA, w.note);
    constexpr std::size_t kRows = 34;
    std::size_t shown = 0;
    for (std::size_t i = 0; i < e.stops.size(); ++i) {
        const core::PlannedStop& s = e.stops[i];
        const bool last = i + 1 == e.stops.size();
        if (shown >= kRows && !last) {
            if (shown == kRows)
                h += QStringLiteral("<tr><td colspan='7'>%1</td></tr>")
                         .arg(w.more.arg(e.stops.size() - kRows - 1));
            ++shown;
            continue;
        }
        ++shown;
        h +=
            QStringLiteral(
                "<tr><td>%1</td><td align='right'>%2</td><td align='right'>%3</td>"
                "<td align='right'>%4</td><td>%5</td><td align='right'>%6</td>"
                "<td>%7</td></tr>")
                .arg(w.station, fixed(s.measuredDepth, 1), QString::number(s.programme.positions),
                     fixed(s.programme.dwell, 0), text::Wording(in.language).formula(s.formula),
                     s.formula == core::AzimuthFormula::Vertical ? QStringLiteral("—")
                                                                 : text::degrees(s.sigmaAzimuth, 3),
                     noteOf(s, w));
        if (i < e.spans.size() && shown <= kRows)
            h += QStringLiteral(
                     "<tr><td>%1</td><td align='right'>%2</td><td colspan='5'>%3</td>"
                     "</tr>")
                     .arg(w.span, fixed(e.spans[i].fromDepth, 1),
                          w.spanNote.arg(fixed(e.spans[i].toDepth, 1), fixed(e.spans[i].speed, 2)));
    }
    h += QStringLiteral("</table>");
    const core::PredictedPoint& td = e.accuracy.back();
    h += QStringLiteral("<h3>%1</h3>").arg(w.predicted);
    h += QStringLiteral("<p>%1 %2 %3: %4 %5 × %6 %3; %7 ± %8 %3; %9 %10 %3 / %11 %3.</p>")
             .arg(w.depth, fixed(td.measuredDepth, 1), w.metre, w.ellipse,
                  fixed(td.accuracy.horizontal.semiMajor, 3),
                  fixed(td.accuracy.horizontal.semiMinor, 3), w.tvd,
                  fixed(td.accuracy.vertical95, 3), w.method,
                  fixed(e.methodError.head<2>().norm(), 3))
             .arg(fixed(std::abs(e.methodError.z()), 3));
    QString worst;
    if (in.toleranceAzimuth)
        worst = QStringLiteral(", %1 %2° (%3 %4 %5)")
                    .arg(w.worstAzimuth, fixed(core::units::radToDeg(e.worstSigmaAzimuth), 3),
                         w.depth, fixed(e.worstSigmaAzimuthDepth, 1), w.metre);
    h += QStringLiteral("<h3>%1</h3><p><b>%2</b>; %3 %4 %9, %5 %6 %9%10; %7: %8.</p>")
             .arg(w.verdict, p.meets ? w.meets : w.fails, w.horizontal, fixed(e.horizontal95, 3),
                  w.tvd, fixed(e.vertical95, 3), w.binding,
                  e.binding == core::Binding::Vertical  ? w.bindingV
                  : e.binding == core::Binding::Azimuth ? w.bindingA
                                                        : w.bindingH,
                  w.metre)
             .arg(worst);
    if (in.toleranceHorizontal || in.toleranceVertical) {
        QStringList parts;
        if (in.toleranceHorizontal)
            parts << w.horizontal + QStringLiteral(" ") +
                         fixed(100.0 * core::chanceWithinHorizontal(e, *in.toleranceHorizontal),
                               1) +
                         QStringLiteral(" %");
        if (in.toleranceVertical)
            parts << w.tvd + QStringLiteral(" ") +
                         fixed(100.0 * core::chanceWithinVertical(e, *in.toleranceVertical), 1) +
                         QStringLiteral(" %");
        h += QStringLiteral("<p>%1: %2.</p>").arg(w.chance, parts.join(QStringLiteral(", ")));
    }
    if (p.meets && (p.cheaperStation || p.fewerStations)) {
        h += QStringLiteral("<p>%1:").arg(w.cheaper);
        if (p.cheaperStation)
            h += QStringLiteral(" %1 (%2 × %3 %4) — %5 %6 %7;")
                     .arg(w.cheaperStation, QString::number(p.cheaperStationProgramme.positions),
                          fixed(p.cheaperStationProgramme.dwell, 0), w.second, w.horizontal,
                          fixed(p.cheaperStation->horizontal95, 3), w.metre);
        if (p.fewerStations)
            h += QStringLiteral(" %1 — %2 %3 %4.")
                     .arg(w.fewerStations, w.horizontal, fixed(p.fewerStations->horizontal95, 3),
                          w.metre);
        h += QStringLiteral("</p>");
    }
    h += QStringLiteral("<p><small>Apsida %1</small></p>").arg(in.softwareVersion.toHtmlEscaped());
    return h;
}

}  // namespace

bool renderPlanReport(const PlanReportInput& in, QByteArray* pdfBytes, QString* error) {
    if (!in.plan || !pdfBytes || in.plan->programme.stops.empty() ||
        in.plan->programme.accuracy.empty()) {
        if (error)
            *error = QStringLiteral("nothing to report");
        return false;
    }
    const PlanWords w = planWords(in.language);
    QBuffer file(pdfBytes);
    if (!file.open(QIODevice::WriteOnly)) {
        if (error)
            *error = QStringLiteral("plan: ") + file.errorString();
        return false;
    }
    {
        QPdfWriter pdf(&file);
        pdf.setResolution(300);
        pdf.setTitle(w.title + QStringLiteral(" — ") + in.planName);
        pdf.setCreator(QStringLiteral("Apsida ") + in.softwareVersion);
        pdf.setPageSize(QPageSize(QPageSize::A4));
        pdf.setPageMargins(QMarginsF(15, 15, 15, 15), QPageLayout::Millimeter);
        QPainter painter(&pdf);
        if (!painter.isActive()) {
            if (error)
                *error = QStringLiteral("plan: the PDF cannot be painted on");
            return false;
        }
        const int resolution = pdf.logicalDpiX();
        const QRectF page = pdf.pageLayout().paintRectPixels(resolution);
        QTextDocument doc;
        doc.documentLayout()->setPaintDevice(&pdf);
        QFont font = doc.defaultFont();
        font.setStyleStrategy(QFont::PreferNoShaping);
        font.setPointSizeF(8.0);
        doc.setDefaultFont(font);
        doc.setPageSize(QSizeF(page.width(), page.height()));
        doc.setHtml(html(in, w));
        // One page: what does not fit is cut, the table above is capped so that it fits.
        doc.drawContents(&painter, QRectF(0, 0, page.width(), page.height()));
    }
    file.close();
    return true;
}

}  // namespace apsida::report
