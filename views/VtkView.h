#pragma once
// A QWidget around one VtkWidget that can render itself into an image: the common base of the
// views of a processed run (RunView) and of the standalone charts (AllanView). Screenshots
// (--screenshot, tests) go through renderImage.

#include <QImage>
#include <QSize>
#include <QWidget>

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

  protected:
    /// Hosts a 2D chart view in the widget: the context view renders into its window on white,
    /// shows `item` (a chart or a chart matrix) and takes the mouse through `style`.
    void hostChart(vtkContextView* view, vtkAbstractContextItem* item,
                   vtkContextInteractorStyle* style);

    /// Called by renderImage after the first frame is laid out and before the grab: views whose
    /// scene depends on the pixel layout (equal axes) adjust it here.
    virtual void beforeGrab() {}

  private:
    VtkWidget* vtk_;
};

}  // namespace apsida::views
