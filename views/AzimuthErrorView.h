#pragma once
// The azimuth error of a run against MD (AzimuthErrorScene): the stations' predicted σ_A by
// formula and the continuous σ envelope above, the in-run/out-run azimuth differences with their
// acceptance band and, with a truth file beside the log, the actual errors in their ±σ band
// below; both charts zoom and pan together along MD. The selection is a diamond on the station's
// (or continuous point's) σ and on its in/out difference; a click on a station's marker picks it;
// the tooltip gives the values of the marker under the mouse.

#include <memory>
#include <vector>

#include "AzimuthErrorScene.h"
#include "RunView.h"
#include "io/TruthTable.h"

class vtkChartXY;

namespace apsida::views {

class AzimuthErrorView : public RunView {
    Q_OBJECT
  public:
    explicit AzimuthErrorView(QWidget* parent = nullptr);
    ~AzimuthErrorView() override;

    void setRun(const core::ProcessedRun& run, const core::RawLog& log) override;
    void clear() override;
    /// A diamond on the station's σ marker (a continuous point's σ by its MD) and on the in/out
    /// difference at its depth.
    void setHighlight(const Highlight& highlight) override;
    /// The station, continuous point, in/out difference or truth error under the mouse (within a
    /// few pixels), with its values.
    [[nodiscard]] QString toolTipAt(QPoint at) const override;
    /// Where station `index`'s σ marker is drawn, in widget coordinates (y down); (-1, -1) when
    /// it has none (rejected, or no σ).
    [[nodiscard]] QPointF stationPosition(int index) const;
    /// Whether a selection is drawn (in either chart).
    [[nodiscard]] bool highlightShown() const;
    [[nodiscard]] const AzimuthErrorScene& scene() const;

    /// The truth beside the log (run::Run::truth), for the runs set after it; empty: none.
    void setTruth(std::vector<io::TruthPoint> truth);

    [[nodiscard]] const AzimuthErrorScene::Counts& counts() const;

    /// Shows MD from..to [m] in both charts (as a zoom does; the tests' and a script's way).
    void setMdRange(double from, double to);

  private:
    void layOut(bool withComparison);
    /// A chart's point (MD, deg) in widget coordinates (y down); (-1, -1) before a layout.
    [[nodiscard]] QPointF widgetPointOf(const vtkChartXY* chart, double md, double value) const;

    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace apsida::views
