#pragma once
// The common shape of every view of a processed run: a VtkView fed by one call with the processed
// run and the raw log it came from. The main window keeps a list of RunView* and feeds them all
// the same way. A view keeps no reference to the data it is given: it builds its scene and lets go.
// The selection the window shows in every view (a station or a continuous point) comes in through
// setHighlight; a station the user clicks in a view goes out through stationPicked.

#include <memory>
#include <optional>

#include "VtkView.h"

namespace apsida::core {
struct ProcessedRun;
struct RawLog;
}  // namespace apsida::core

namespace apsida::views {

struct PlannedPath;

/// What the window has selected, for the views to show: a station (its index in
/// run.point.stations, -1 none) or a point of the survey by its MD and time.
struct Highlight {
    int station = -1;
    std::optional<double> measuredDepth;  ///< [m]
    std::optional<double> time;           ///< [s]
    [[nodiscard]] bool empty() const { return station < 0 && !measuredDepth && !time; }
};

class RunView : public VtkView {
    Q_OBJECT
  public:
    explicit RunView(QWidget* parent = nullptr);
    ~RunView() override;

    /// Rebuilds the view's scene from the run and its log (both only read during the call).
    virtual void setRun(const core::ProcessedRun& run, const core::RawLog& log) = 0;
    /// Empties the view (no run loaded); a plan it shows stays.
    virtual void clear() = 0;
    /// A survey plan to show beside the run, or alone (PlannedPath.h); null: none. The views that
    /// draw a well path (3D, plan, section) draw it; the default ignores it.
    virtual void setPlan(std::shared_ptr<const PlannedPath> plan);
    /// Shows the selection (a marker on the station or point; the raw log brings it into view).
    /// The default shows nothing.
    virtual void setHighlight(const Highlight& highlight);
    [[nodiscard]] const Highlight& highlight() const { return highlight_; }

  signals:
    /// The user clicked a station: its index in run.point.stations.
    void stationPicked(int index);

  protected:
    Highlight highlight_;
};

}  // namespace apsida::views
