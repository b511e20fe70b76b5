#pragma once
// The common shape of every view of a processed run: a QWidget around one VtkWidget, fed by one
// call with the processed run and the raw log it came from. The main window keeps a list of
// RunView* and feeds them all the same way; screenshots (--screenshot, tests) go through
// renderImage. A view keeps no reference to the data it is given: it builds its scene and lets go.

#include <QImage>
#include <QSize>
#include <QWidget>

namespace apsida::core {
struct ProcessedRun;
struct RawLog;
}  // namespace apsida::core

namespace apsida::views {

class VtkWidget;

class RunView : public QWidget {
    Q_OBJECT
  public:
    explicit RunView(QWidget* parent = nullptr);
    ~RunView() override;

    /// Rebuilds the view's scene from the run and its log (both only read during the call).
    virtual void setRun(const core::ProcessedRun& run, const core::RawLog& log) = 0;
    /// Empties the view (no run loaded).
    virtual void clear() = 0;

    /// Renders the view now and returns the frame. A top-level view (a screenshot, a test) is
    /// resized to `size` first (shown off-screen if it is hidden); a view inside a window is
    /// grabbed at its own size and `size` is ignored.
    QImage renderImage(QSize size = {});

    /// The VTK host (for tests and the main window's status-bar picks).
    [[nodiscard]] VtkWidget* vtkWidget() const { return vtk_; }

  signals:
    /// The user clicked a station: its index in run.point.stations.
    void stationPicked(int index);

  protected:
    /// Called by renderImage after the first frame is laid out and before the grab: views whose
    /// scene depends on the pixel layout (equal axes) adjust it here.
    virtual void beforeGrab() {}

  private:
    VtkWidget* vtk_;
};

}  // namespace apsida::views
