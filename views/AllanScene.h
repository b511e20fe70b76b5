#pragma once
// Builds the Allan-deviation plot of a static record (io/StaticRecordAnalysis.h) into one chart,
// both axes logarithmic (decades across, 1-2-5 steps up): σ_A(τ) as a line with a marker per τ, the
// white-noise line N/√τ over the points its coefficient was fitted on (the −1/2 region), the
// bias-instability floor 0.664·B across, and the advised dwell as a vertical line with the position
// σ on it; a legend names them. Units on the axes: s across, °/h (gyro) or mg (accelerometers) up.
// VTK's embedded font has no Greek: the chart says tau and sigma.

class vtkChartXY;

namespace apsida::io {
struct StaticRecordAnalysis;
}

namespace apsida::views {

class AllanScene {
  public:
    /// What was plotted, for tests.
    struct Counts {
        int curvePoints = 0;      ///< σ_A(τ) points
        int whiteLinePoints = 0;  ///< points of the N/√τ line (0: none drawn)
        bool floor = false;       ///< the 0.664·B line
        bool dwell = false;       ///< the advised-dwell marker
    };

    void build(vtkChartXY* chart, const io::StaticRecordAnalysis& analysis);
    /// Empties the chart (no record).
    void clear(vtkChartXY* chart);
    [[nodiscard]] const Counts& counts() const { return counts_; }

  private:
    Counts counts_;
};

}  // namespace apsida::views
