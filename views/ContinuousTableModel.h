#pragma once
// The continuous survey's points in a table (a thin adapter over core's results): one row per
// output point of every solved span, in the run's order — span, MD, inclination, azimuth after
// the closure, its predicted σ, whether the point was bridged across a singular stretch, and the
// span's flags. The station table's sibling for a continuous run.

#include <QAbstractTableModel>
#include <vector>

namespace apsida::core {
struct ProcessedRun;
struct ContinuousPoint;
}  // namespace apsida::core

namespace apsida::views {

class ContinuousTableModel : public QAbstractTableModel {
    Q_OBJECT
  public:
    enum Column { Span, Depth, Inclination, Azimuth, SigmaAzimuth, Bridged, Flags, ColumnCount };
    /// Extra roles: the point's MD [m] and time [s], as doubles.
    enum Role { MeasuredDepthRole = Qt::UserRole + 1, TimeRole };

    explicit ContinuousTableModel(QObject* parent = nullptr);

    /// Replaces the content (the model keeps the pointer until the next call).
    void setRun(const core::ProcessedRun* run);
    /// The row of the point nearest to an MD, -1 without points.
    [[nodiscard]] int rowNear(double measuredDepth) const;

    [[nodiscard]] int rowCount(const QModelIndex& parent = {}) const override;
    [[nodiscard]] int columnCount(const QModelIndex& parent = {}) const override;
    [[nodiscard]] QVariant data(const QModelIndex& index, int role) const override;
    [[nodiscard]] QVariant headerData(int section, Qt::Orientation orientation,
                                      int role) const override;

  private:
    struct Row {
        std::size_t span;
        const core::ContinuousPoint* point;
    };
    const core::ProcessedRun* run_ = nullptr;
    std::vector<Row> rows_;
};

}  // namespace apsida::views
