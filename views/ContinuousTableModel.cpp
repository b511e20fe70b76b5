#include "ContinuousTableModel.h"

#include <QBrush>
#include <QColor>
#include <cmath>
#include <limits>

#include "core/base/Units.h"
#include "core/processing/Processing.h"
#include "text/Numbers.h"
#include "text/Wording.h"

namespace apsida::views {

namespace {

using text::degrees;
using text::fixed;

}  // namespace

ContinuousTableModel::ContinuousTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void ContinuousTableModel::setRun(const core::ProcessedRun* run) {
    beginResetModel();
    run_ = run;
    rows_.clear();
    if (run)
        for (std::size_t k = 0; k < run->run.continuous.size(); ++k) {
            const core::ContinuousSpanReport& span = run->run.continuous[k];
            if (!span.solved || !span.result)
                continue;
            for (const core::ContinuousPoint& p : span.result->points)
                rows_.push_back({k, &p});
        }
    endResetModel();
}

int ContinuousTableModel::rowNear(double md) const {
    int best = -1;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < rows_.size(); ++i) {
        const double d = std::abs(rows_[i].point->measuredDepth - md);
        if (d < bestDistance) {
            bestDistance = d;
            best = static_cast<int>(i);
        }
    }
    return best;
}

int ContinuousTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

int ContinuousTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant ContinuousTableModel::data(const QModelIndex& index, int role) const {
    if (!run_ || !index.isValid() || index.row() >= static_cast<int>(rows_.size()))
        return {};
    const Row& row = rows_[static_cast<std::size_t>(index.row())];
    const core::ContinuousPoint& p = *row.point;
    const core::ContinuousSpanReport& span = run_->run.continuous[row.span];
    if (role == MeasuredDepthRole)
        return p.measuredDepth;
    if (role == TimeRole)
        return p.time;
    if (role == Qt::BackgroundRole && p.bridged)
        return QBrush(QColor(255, 236, 200));
    if (role == Qt::TextAlignmentRole)
        return index.column() == Flags ? QVariant(Qt::AlignLeft | Qt::AlignVCenter)
                                       : QVariant(Qt::AlignRight | Qt::AlignVCenter);
    if (role == Qt::ToolTipRole && index.column() == Flags) {
        QStringList lines{text::Wording().say(span.reason)};
        for (const core::Message& f : span.result->flags)
            lines << text::Wording().say(f);
        return lines.join('\n');
    }
    if (role != Qt::DisplayRole && role != Qt::EditRole)
        return {};
    switch (index.column()) {
        case Span:
            return tr("%1 (%2)")
                .arg(row.span + 1)
                .arg(span.result->downward ? tr("in") : tr("out"));
        case Depth:
            return fixed(p.measuredDepth, 2);
        case Inclination:
            return degrees(p.inclination);
        case Azimuth:
            return degrees(p.azimuth);
        case SigmaAzimuth:
            return degrees(p.azimuthSigma, 3);
        case Bridged:
            return p.bridged ? tr("bridged") : QString();
        case Flags: {
            QStringList flags;
            for (const core::Message& m : span.result->flags) {
                const QString f = text::Wording().say(m);
                flags << f.left(f.indexOf(QLatin1Char(':')));
            }
            return flags.join(QStringLiteral(", "));
        }
        default:
            return {};
    }
}

QVariant ContinuousTableModel::headerData(int section, Qt::Orientation orientation,
                                          int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return QAbstractTableModel::headerData(section, orientation, role);
    switch (section) {
        case Span:
            return tr("Span");
        case Depth:
            return tr("MD, m");
        case Inclination:
            return tr("Inclination, °");
        case Azimuth:
            return tr("Azimuth, °");
        case SigmaAzimuth:
            return tr("σ azimuth, °");
        case Bridged:
            return tr("Bridged");
        case Flags:
            return tr("QC");
        default:
            return {};
    }
}

}  // namespace apsida::views
