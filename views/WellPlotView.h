#pragma once
// A 2D plot of the well path at true scale (one metre as long across as up): the common part of
// PlanView and SectionView. vtkChartXY's own zoom (wheel) and pan (left drag) work; the depth axis
// of a section is relabelled positive downward before every frame.

#include <array>
#include <memory>

#include "RunView.h"
#include "WellPlotScene.h"

namespace apsida::views {

class WellPlotView : public RunView {
    Q_OBJECT
  public:
    WellPlotView(WellProjection projection, QWidget* parent = nullptr);
    ~WellPlotView() override;

    void setRun(const core::ProcessedRun& run, const core::RawLog& log) override;
    void clear() override;
    /// The plan dashed with its predicted ellipses, beside the run or alone (rebuilds).
    void setPlan(std::shared_ptr<const PlannedPath> plan) override;

    /// Back to true scale around the whole well (after a zoom).
    void resetZoom();
    void resetView() override { resetZoom(); }
    void setHighlight(const Highlight& highlight) override;
    /// The station or survey point nearest the mouse within a few pixels, with its values.
    [[nodiscard]] QString toolTipAt(QPoint at) const override;
    /// The plot point under a widget point (plot units) and back.
    [[nodiscard]] std::array<double, 2> plotPointAt(QPoint at) const;
    [[nodiscard]] QPointF widgetPointOf(const std::array<double, 2>& plot) const;
    /// The 95 % error ellipses of the run's position covariance on or off (rebuilds).
    void setShowEllipses(bool show);
    [[nodiscard]] bool showEllipses() const;
    [[nodiscard]] const WellPlotScene& scene() const;

  protected:
    /// The section azimuth the next build uses [rad]; only SectionView changes it.
    void setAzimuthForBuild(double azimuth, bool useDefault);
    [[nodiscard]] double azimuthUsed() const;
    void rebuild();
    void beforeGrab() override;
    void resizeEvent(QResizeEvent* event) override;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace apsida::views
