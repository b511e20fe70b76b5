#pragma once
// The station table of the review (a thin adapter over core's results): one row per station in
// time order, rejected ones included; the user's overrides are marked. Editing happens through
// the app's undoable commands, not here.

#include <QAbstractTableModel>
#include <map>
#include <set>

#include "core/processing/PointSurvey.h"
#include "core/processing/Processing.h"

namespace apsida::views {

class StationTableModel : public QAbstractTableModel {
    Q_OBJECT
  public:
    enum Column {
        Number,
        Status,
        Depth,
        Inclination,
        Azimuth,
        SigmaAzimuth,
        Formula,
        Reason,
        Positions,
        Toolface,
        Heading,
        EarthRateCheck,
        Flags,
        ColumnCount
    };
    /// Extra roles: the station's 0-based index, whether the user changed it, and whether the last
    /// edit changed it as a side effect (an edit of another station).
    enum Role { StationIndexRole = Qt::UserRole + 1, OverriddenRole, ChangedByEditRole };

    explicit StationTableModel(QObject* parent = nullptr);

    /// Replaces the content (a reset: the table shows the new run).
    void setRun(const core::ProcessedRun* run,
                const std::map<std::size_t, core::StationOverride>& overrides);
    /// The stations the last edit changed besides the one edited (highlighted, with a tooltip
    /// naming the edit); empty clears the marks.
    void setChangedByEdit(std::set<std::size_t> stations, const QString& edit);

    [[nodiscard]] int rowCount(const QModelIndex& parent = {}) const override;
    [[nodiscard]] int columnCount(const QModelIndex& parent = {}) const override;
    [[nodiscard]] QVariant data(const QModelIndex& index, int role) const override;
    [[nodiscard]] QVariant headerData(int section, Qt::Orientation orientation,
                                      int role) const override;

  private:
    const core::ProcessedRun* run_ = nullptr;
    std::map<std::size_t, core::StationOverride> overrides_;
    std::set<std::size_t> changed_;
    QString edit_;
};

}  // namespace apsida::views
