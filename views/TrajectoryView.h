#pragma once
// The well path in 3D: the tube coloured by dogleg severity or azimuth σ, the stations in their
// QC colours, wellhead, north arrow, MD labels and axes (built by TrajectoryScene). Trackball
// camera; a click on or near a station emits stationPicked with its index.

#include <memory>

#include "RunView.h"
#include "TrajectoryScene.h"

namespace apsida::views {

class TrajectoryView : public RunView {
    Q_OBJECT
  public:
    explicit TrajectoryView(QWidget* parent = nullptr);
    ~TrajectoryView() override;

    void setRun(const core::ProcessedRun& run, const core::RawLog& log) override;
    void clear() override;
    /// The plan dashed with its predicted ellipses and TVD bars, beside the run or alone.
    void setPlan(std::shared_ptr<const PlannedPath> plan) override;
    /// A marker on the station (at its MD on the path) or on the point at the highlight's MD.
    void setHighlight(const Highlight& highlight) override;
    /// The camera as first framed.
    void resetView() override;
    /// The survey point nearest the mouse within a few pixels: its MD, inclination, azimuth,
    /// TVD, north, east (and its station number).
    [[nodiscard]] QString toolTipAt(QPoint at) const override;
    /// The labels shown in the last frame (SceneLabels: they never overlap) and the colour scale.
    [[nodiscard]] std::vector<TextBox> textBoxes() const override;

    /// Recolours the tube (rebuilds the scene from the last run).
    void setColourBy(ColourBy colourBy);
    [[nodiscard]] ColourBy colourBy() const;
    /// MD between depth labels [m]; 0: automatic.
    void setDepthLabelInterval(double metres);
    /// Dogleg severity shown per 10 or 30 m.
    void setDoglegPer(int metres);
    /// The 95 % uncertainty envelope and rings on or off.
    void setShowEllipses(bool show);
    [[nodiscard]] bool showEllipses() const;

    /// The station's position on screen in widget coordinates (for tests and tooltips); (-1, -1)
    /// when the index is out of range.
    [[nodiscard]] QPointF stationOnScreen(int index) const;
    [[nodiscard]] const TrajectoryScene& scene() const;

  private:
    void rebuild();
    void onPicked(std::array<double, 3> world);

    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace apsida::views
