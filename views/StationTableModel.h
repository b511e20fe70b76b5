#pragma once
// The station table of the review (a thin adapter over core's results): one row per station in
// time order, rejected ones included; the user's overrides are marked. Editing happens through
// the app's undoable commands, not here.

#include <QAbstractTableModel>
#include <map>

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
    /// Extra roles: the station's 0-based index, and whether the user changed it.
    enum Role { StationIndexRole = Qt::UserRole + 1, OverriddenRole };

    explicit StationTableModel(QObject* parent = nullptr);

    /// Replaces the content (a reset: the table shows the new run).
    void setRun(const core::ProcessedRun* run,
                const std::map<std::size_t, core::StationOverride>& overrides);

    [[nodiscard]] int rowCount(const QModelIndex& parent = {}) const override;
    [[nodiscard]] int columnCount(const QModelIndex& parent = {}) const override;
    [[nodiscard]] QVariant data(const QModelIndex& index, int role) const override;
    [[nodiscard]] QVariant headerData(int section, Qt::Orientation orientation,
                                      int role) const override;

  private:
    const core::ProcessedRun* run_ = nullptr;
    std::map<std::size_t, core::StationOverride> overrides_;
};

}  // namespace apsida::views
