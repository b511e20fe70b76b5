#include "StationTableModel.h"

#include <QBrush>
#include <QColor>
#include <QFont>
#include <cmath>

#include "core/base/Units.h"
#include "text/Numbers.h"
#include "text/Wording.h"

namespace apsida::views {

namespace {

using text::degrees;
using text::fixed;

QString formulaName(core::AzimuthFormula f) {
    switch (f) {
        case core::AzimuthFormula::Sin:
            return QStringLiteral("sin");
        case core::AzimuthFormula::Tg:
            return QStringLiteral("tg");
        case core::AzimuthFormula::Ml:
            return QStringLiteral("ml");
        case core::AzimuthFormula::Vertical:
            return StationTableModel::tr("vertical");
    }
    return {};
}

}  // namespace

StationTableModel::StationTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void StationTableModel::setRun(const core::ProcessedRun* run,
                               const std::map<std::size_t, core::StationOverride>& overrides) {
    beginResetModel();
    run_ = run;
    overrides_ = overrides;
    endResetModel();
}

void StationTableModel::setChangedByEdit(std::set<std::size_t> stations, const QString& edit) {
    changed_ = std::move(stations);
    edit_ = edit;
    if (rowCount() > 0)
        emit dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
}

int StationTableModel::rowCount(const QModelIndex& parent) const {
    if (parent.isValid() || !run_)
        return 0;
    return static_cast<int>(run_->run.point.stations.size());
}

int StationTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant StationTableModel::data(const QModelIndex& index, int role) const {
    if (!run_ || !index.isValid())
        return {};
    const auto row = static_cast<std::size_t>(index.row());
    const core::StationReport& s = run_->run.point.stations.at(row);
    const auto found = overrides_.find(row);
    const bool overridden = found != overrides_.end() && !found->second.empty();
    const core::StationOverride none;
    const core::StationOverride& o = overridden ? found->second : none;
    const bool changed = changed_.count(row) > 0;
    // Which cells the user's override set: each marked in its own column only.
    const bool marked = (index.column() == Formula && o.formula) ||
                        (index.column() == Azimuth && o.quadrant) ||
                        (index.column() == Status && o.excluded) ||
                        (index.column() == Positions && !o.excludedPositions.empty());
    if (role == StationIndexRole)
        return static_cast<qulonglong>(row);
    if (role == OverriddenRole)
        return overridden;
    if (role == ChangedByEditRole)
        return changed;
    if (role == Qt::ForegroundRole && !s.ok)
        return QBrush(QColor(160, 40, 40));
    if (role == Qt::BackgroundRole && changed)
        return QBrush(QColor(255, 250, 160));
    if (role == Qt::BackgroundRole && s.ok && !s.flags.empty())
        return QBrush(QColor(255, 236, 200));
    if (role == Qt::FontRole && marked) {
        QFont f;
        f.setBold(true);
        return f;
    }
    if (role == Qt::ToolTipRole && changed && index.column() != Reason && index.column() != Flags)
        return tr("Changed by the last edit (%1), not by an override of its own").arg(edit_);
    if (role == Qt::ToolTipRole && marked) {
        if (index.column() == Formula)
            return tr("Formula set by the user");
        if (index.column() == Azimuth)
            return o.quadrant == core::QuadrantChoice::Mirror
                       ? tr("Quadrant set by the user: the mirror 180° − A")
                       : tr("Quadrant set by the user: the formulas' branch");
        if (index.column() == Status)
            return tr("Excluded by the user");
        return tr("Positions excluded by the user");
    }
    if (role == Qt::TextAlignmentRole)
        return index.column() == Reason || index.column() == Flags
                   ? QVariant(Qt::AlignLeft | Qt::AlignVCenter)
                   : QVariant(Qt::AlignRight | Qt::AlignVCenter);
    if (role == Qt::ToolTipRole && (index.column() == Reason || index.column() == Flags)) {
        QStringList lines{text::Wording().say(s.reason)};
        for (const core::Message& f : s.flags)
            lines << text::Wording().say(f);
        return lines.join('\n');
    }
    if (role != Qt::DisplayRole && role != Qt::EditRole)
        return {};
    const core::StationResult* r = s.ok && s.result ? &*s.result : nullptr;
    switch (index.column()) {
        case Number:
            return static_cast<int>(row + 1);
        case Status:
            return s.ok ? tr("ok") : tr("rejected");
        case Depth:
            return fixed(s.segment.depth, 2);
        case Inclination:
            return r ? degrees(r->inclination.value) : QString();
        case Azimuth:
            return r && r->azimuthDefined ? degrees(r->azimuth.value) : QString();
        case SigmaAzimuth:
            return r && r->azimuthDefined ? degrees(r->azimuth.sigma) : QString();
        case Formula:
            return r ? formulaName(r->formula) + (o.formula ? QStringLiteral(" *") : QString())
                     : QString();
        case Reason:
            return text::Wording().say(s.reason);
        case Positions:
            return static_cast<int>(s.segment.positions.size());
        case Toolface:
            return r && r->toolfaceDefined ? degrees(r->housingToolface.value, 1) : QString();
        case Heading:
            return r ? degrees(r->housingHeading.value) : QString();
        case EarthRateCheck:
            return r ? fixed(core::units::radpsToDegph(r->earthRateCheck), 3) : QString();
        case Flags: {
            // Each flag by its first words ("quadrant", "Earth rate"), the whole in the tooltip;
            // one mention of each.
            QStringList flags;
            const text::Wording say;
            for (const core::Message& f : s.flags) {
                const QString text = say.message(f);
                const QString head = text.left(text.indexOf(QLatin1Char(':')));
                if (!flags.contains(head))
                    flags << head;
            }
            return flags.join(QStringLiteral(", "));
        }
        default:
            return {};
    }
}

QVariant StationTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return QAbstractTableModel::headerData(section, orientation, role);
    switch (section) {
        case Number:
            return tr("#");
        case Status:
            return tr("Status");
        case Depth:
            return tr("MD, m");
        case Inclination:
            return tr("Inclination, °");
        case Azimuth:
            return tr("Azimuth, °");
        case SigmaAzimuth:
            return tr("σ azimuth, °");
        case Formula:
            return tr("Formula");
        case Reason:
            return tr("Why");
        case Positions:
            return tr("Positions");
        case Toolface:
            return tr("Toolface, °");
        case Heading:
            return tr("Heading, °");
        case EarthRateCheck:
            return tr("Earth-rate check, °/h");
        case Flags:
            return tr("QC");
        default:
            return {};
    }
}

}  // namespace apsida::views
