#pragma once
// The raw log against time in stacked charts (RawLogScene): gyro, frame angle, depth, the three
// accelerometers and temperature, stations and positions shaded. vtkChartXY's own zoom (wheel)
// and pan (drag) work on any chart; the others follow in time, and every curve is re-decimated
// for the visible range before the frame is drawn.

#include <QRectF>
#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "RawLogScene.h"
#include "RunView.h"

namespace apsida::views {

class RawLogView : public RunView {
    Q_OBJECT
  public:
    explicit RawLogView(QWidget* parent = nullptr);
    ~RawLogView() override;

    void setRun(const core::ProcessedRun& run, const core::RawLog& log) override;
    void clear() override;
    /// The log's curves alone, the whole log, before it is processed (no stations yet); the view
    /// keeps the log (no copy).
    void showLog(std::shared_ptr<const core::RawLog> log);
    /// The stations of a run of the log last given to showLog or setRun (shaded, clickable); the
    /// curves and the range shown stay. What setRun does, without copying the curves again.
    void showRun(const core::ProcessedRun& run);

    /// A station: its span in view with a margin; a time: centred, the zoom kept.
    void setHighlight(const Highlight& highlight) override;
    /// The whole log.
    void resetView() override;
    /// The time under the mouse and every curve's value there (the nearest sample).
    [[nodiscard]] QString toolTipAt(QPoint at) const override;
    /// The time at a widget point, none outside the tracks.
    [[nodiscard]] std::optional<double> timeAt(QPoint at) const;

    /// Shows [t0, t1] of the log [s] in every chart (zoom to a station, say).
    void setTimeRange(double t0, double t1);
    /// The time range on display [s].
    [[nodiscard]] std::array<double, 2> timeRange() const;
    [[nodiscard]] const RawLogScene& scene() const;
    /// Track `topFirst`'s plot area in widget pixels (y down), as last laid out.
    [[nodiscard]] QRectF trackRect(std::size_t topFirst) const;
    /// Each station's time span [s] as shaded and clickable (none before the log is processed).
    [[nodiscard]] const std::vector<std::array<double, 2>>& stationSpans() const;

  private:
    void beforeRender();
    /// Every chart's plot-area corners of the last layout.
    [[nodiscard]] std::vector<int> layout() const;

    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace apsida::views
