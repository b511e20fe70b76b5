#pragma once
// The common shape of every view of a processed run: a VtkView fed by one call with the processed
// run and the raw log it came from. The main window keeps a list of RunView* and feeds them all
// the same way. A view keeps no reference to the data it is given: it builds its scene and lets go.

#include "VtkView.h"

namespace apsida::core {
struct ProcessedRun;
struct RawLog;
}  // namespace apsida::core

namespace apsida::views {

class RunView : public VtkView {
    Q_OBJECT
  public:
    explicit RunView(QWidget* parent = nullptr);
    ~RunView() override;

    /// Rebuilds the view's scene from the run and its log (both only read during the call).
    virtual void setRun(const core::ProcessedRun& run, const core::RawLog& log) = 0;
    /// Empties the view (no run loaded).
    virtual void clear() = 0;

  signals:
    /// The user clicked a station: its index in run.point.stations.
    void stationPicked(int index);
};

}  // namespace apsida::views
