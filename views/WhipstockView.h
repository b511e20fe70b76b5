#pragma once
// The whipstock rose (WhipstockScene): per station the housing-mark heading or the gravity
// toolface with its ±σ wedge, large labels and station numbers, and the target face the crew
// sets. Mode Auto leads with the toolface above 5° of inclination, the heading below (§5).

#include <memory>
#include <optional>

#include "RunView.h"
#include "WhipstockScene.h"

namespace apsida::views {

class WhipstockView : public RunView {
    Q_OBJECT
  public:
    explicit WhipstockView(QWidget* parent = nullptr);
    ~WhipstockView() override;

    void setRun(const core::ProcessedRun& run, const core::RawLog& log) override;
    void clear() override;
    /// A ring round the selected station's marker.
    void setHighlight(const Highlight& highlight) override;
    /// The station whose marker is under the mouse (within a few pixels): its MD, inclination and
    /// the rose's angle (heading or toolface) with its σ.
    [[nodiscard]] QString toolTipAt(QPoint at) const override;

    void setMode(RoseMode mode);
    [[nodiscard]] RoseMode mode() const;
    /// Heading or Toolface, Auto resolved for the current run.
    [[nodiscard]] RoseMode resolvedMode() const;
    /// The target face [degrees, in the rose's reference: heading or toolface], drawn as a line.
    void setTargetFace(double degrees);
    void clearTargetFace();

    /// Where station `index`'s marker is drawn, in widget coordinates (y down); (-1, -1) when
    /// the station has no marker in this mode.
    [[nodiscard]] QPointF markerPosition(int index) const;
    [[nodiscard]] const WhipstockScene& scene() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace apsida::views
