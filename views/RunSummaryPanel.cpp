#include "RunSummaryPanel.h"

#include <QFormLayout>
#include <QLabel>
#include <algorithm>
#include <cmath>

#include "core/base/Units.h"
#include "core/processing/Processing.h"
#include "text/Numbers.h"
#include "text/Wording.h"

namespace apsida::views {

namespace {

using text::degrees;

}  // namespace

RunSummaryPanel::RunSummaryPanel(QWidget* parent) : QWidget(parent), form_(new QFormLayout(this)) {
    form_->setRowWrapPolicy(QFormLayout::WrapLongRows);
    form_->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    const std::pair<const char*, QString> rows[] = {
        {"stations", tr("Stations")}, {"spans", tr("Continuous")},
        {"inout", tr("In / out")},    {"qc", tr("QC")},
        {"warnings", tr("Warnings")}, {"ellipse", tr("At TD, 95 %")},
        {"tvd", tr("TVD at TD")}};
    for (const auto& [name, title] : rows) {
        auto* label = new QLabel;
        label->setObjectName(QString::fromLatin1(name));
        label->setWordWrap(true);
        label->setTextInteractionFlags(Qt::TextSelectableByMouse);
        label->setAlignment(Qt::AlignLeft | Qt::AlignTop);
        auto* caption = new QLabel(title);
        caption->setObjectName(QString::fromLatin1(name) + QStringLiteral("Caption"));
        caption->setAlignment(Qt::AlignLeft | Qt::AlignTop);
        form_->addRow(caption, label);
    }
    clear();
}

QLabel* RunSummaryPanel::value(const char* name) {
    return findChild<QLabel*>(QString::fromLatin1(name));
}

QString RunSummaryPanel::text(const QString& row) const {
    const auto* label = findChild<QLabel*>(row);
    return label ? label->text() : QString();
}

void RunSummaryPanel::clear() {
    for (const char* name : {"stations", "spans", "inout", "qc", "warnings", "ellipse", "tvd"})
        value(name)->setText(QStringLiteral("—"));
}

void RunSummaryPanel::setRun(const core::ProcessedRun& run, std::size_t warnings) {
    const auto& stations = run.run.point.stations;
    const auto solved = static_cast<std::size_t>(
        std::count_if(stations.begin(), stations.end(), [](const auto& s) { return s.ok; }));
    value("stations")
        ->setText(tr("%1 solved, %2 rejected").arg(solved).arg(stations.size() - solved));

    QStringList spans;
    for (std::size_t k = 0; k < run.run.continuous.size(); ++k) {
        const core::ContinuousSpanReport& c = run.run.continuous[k];
        QString line = tr("%1: %2–%3 m")
                           .arg(k + 1)
                           .arg(c.span.startDepth, 0, 'f', 1)
                           .arg(c.span.endDepth, 0, 'f', 1);
        if (!c.solved || !c.result) {
            spans << line + tr(", not solved: %1").arg(text::Wording().say(c.reason));
            continue;
        }
        const core::ContinuousResult& r = *c.result;
        line += tr(", %1, %2 points")
                    .arg(r.downward ? tr("in-run") : tr("out-run"))
                    .arg(r.points.size());
        if (r.closure.closed)
            line += tr("; misfit %1 ± %2°, initial azimuth corrected by %3°")
                        .arg(degrees(r.closure.misfit, 3), degrees(r.closure.misfitSigma, 3),
                             degrees(-r.closure.initialAzimuthCorrection, 3));
        else
            line += tr("; not closed");
        if (!r.points.empty())
            line += tr("; σA at the end %1°").arg(degrees(r.points.back().azimuthSigma, 3));
        spans << line;
    }
    value("spans")->setText(spans.isEmpty() ? tr("none (a point survey)") : spans.join('\n'));

    if (run.comparison.empty()) {
        value("inout")->setText(tr("no second pass"));
    } else {
        std::size_t accepted = 0, stated = 0, expected = 0;
        double worstInc = 0.0, worstAz = 0.0;
        for (const core::ComparisonRow& r : run.comparison) {
            accepted += r.accepted ? 1 : 0;
            stated += r.expectedStated ? 1 : 0;
            expected += r.expectedStated && r.withinExpected ? 1 : 0;
            worstInc = std::max(worstInc, std::abs(r.inclinationDifference));
            worstAz = std::max(worstAz, std::abs(r.azimuthDifference));
        }
        const bool all = accepted == run.comparison.size();
        QString text = tr("%1: %2 of %3 depths within the acceptance; largest ΔInc %4°, ΔAz %5°")
                           .arg(all ? tr("accepted") : tr("NOT accepted"))
                           .arg(accepted)
                           .arg(run.comparison.size())
                           .arg(degrees(worstInc, 3), degrees(worstAz, 3));
        // The band the run's own budget expects (core::expectComparison).
        if (stated > 0)
            text += '\n' + tr("%1 of %2 within the expected ±2σ of both runs (the tool's "
                              "constants counted once)")
                               .arg(expected)
                               .arg(stated);
        value("inout")->setText(text);
    }

    std::size_t flagged = 0;
    for (const auto& s : stations)
        flagged += s.ok && !s.flags.empty() ? 1 : 0;
    std::size_t spanFlags = 0;
    for (const auto& c : run.run.continuous)
        spanFlags += c.result ? c.result->flags.size() : 0;
    value("qc")->setText(tr("%1 station(s) flagged, %2 span flag(s), %3 run flag(s)")
                             .arg(flagged)
                             .arg(spanFlags)
                             .arg(run.qc.flags.size()));
    value("warnings")->setText(QString::number(warnings));

    if (run.accuracy.empty() || run.trajectory.empty()) {
        const QString why =
            run.uncertaintyNote.empty()
                ? tr("not stated")
                : tr("not stated: %1").arg(text::Wording().say(run.uncertaintyNote));
        value("ellipse")->setText(why);
        value("tvd")->setText(why);
        return;
    }
    const core::PointAccuracy& a = run.accuracy.back();
    const double md = run.trajectory.back().station.measuredDepth;
    QString ellipse = tr("MD %1 m: %2 × %3 m")
                          .arg(md, 0, 'f', 1)
                          .arg(a.horizontal.semiMajor, 0, 'f', 2)
                          .arg(a.horizontal.semiMinor, 0, 'f', 2);
    if (a.orientationDefined)
        ellipse += tr(", major axis at %1°").arg(degrees(a.horizontal.orientation, 1));
    value("ellipse")->setText(ellipse);
    value("tvd")->setText(tr("%1 ± %2 m (95 %)")
                              .arg(run.trajectory.back().verticalDepth, 0, 'f', 2)
                              .arg(a.vertical95, 0, 'f', 2));
}

}  // namespace apsida::views
