#pragma once
// A QWidget around one VtkWidget that can render itself into an image: the common base of the
// views of a processed run (RunView) and of the standalone charts (AllanView). Screenshots
// (--screenshot, tests) go through renderImage. Every view answers Home and a double-click with
// resetView, the mouse's rest with a tooltip (toolTipAt), a right click with contextMenuRequested,
// and says where it drew its text (textBoxes: 2D charts record every string their painter draws).

#include <QImage>
#include <QSize>
#include <QWidget>
#include <memory>
#include <vector>

#include "TextBox.h"

class vtkAbstractContextItem;
class vtkContextInteractorStyle;
class vtkContextView;

namespace apsida::views {

class VtkWidget;

class VtkView : public QWidget {
    Q_OBJECT
  public:
    explicit VtkView(QWidget* parent = nullptr);
    ~VtkView() override;

    /// Renders the view now and returns the frame. A top-level view (a screenshot, a test) is
    /// resized to `size` first (shown off-screen if it is hidden); a view inside a window is
    /// grabbed at its own size and `size` is ignored.
    QImage renderImage(QSize size = {});

    /// The VTK host (for tests and the main window's status-bar picks).
    [[nodiscard]] VtkWidget* vtkWidget() const { return vtk_; }

    /// Back to the whole of what the view shows (zoom and pan undone); Home, double-click.
    virtual void resetView() {}
    /// The tooltip at a point of the view (widget pixels, y down): the values of the station or
    /// sample under it; empty when nothing is there.
    [[nodiscard]] virtual QString toolTipAt(QPoint at) const;
    /// The text of the last frame, each string's box in widget pixels (y down).
    [[nodiscard]] virtual std::vector<TextBox> textBoxes() const;

  signals:
    /// A right click without a drag, at the view's point.
    void contextMenuRequested(QPoint at);

  protected:
    /// Hosts a 2D chart view in the widget: the context view renders into its window on white,
    /// shows `item` (a chart or a chart matrix) and takes the mouse through `style`.
    void hostChart(vtkContextView* view, vtkAbstractContextItem* item,
                   vtkContextInteractorStyle* style);
    /// Records the strings the context view's painter draws (hostChart does it for its view).
    void recordText(vtkContextView* view);

    /// Called by renderImage after the first frame is laid out and before the grab: views whose
    /// scene depends on the pixel layout (equal axes) adjust it here.
    virtual void beforeGrab() {}

  private:
    struct Impl;
    VtkWidget* vtk_;
    std::unique_ptr<Impl> impl_;
};

}  // namespace apsida::views
