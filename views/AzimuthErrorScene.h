#pragma once
// Builds the azimuth-error plots of a run into two stacked charts sharing MD across (depth
// along x: σ_A grows with depth, and reading it left to right beside the in/out differences
// on the same depth axis is what a QC review does):
//   top     the stations' predicted σ_A by formula (sin ● / tg ■ / ml ◆ / vertical ✕: a vertical
//           station has no azimuth, so it shows its housing-mark heading σ), and the continuous
//           spans' σ envelope (0…σ per output point, one band per span);
//   bottom  the in-run/out-run azimuth differences (out − in) inside the band the run's own
//           budget expects of them, ±2σ of the difference with the two passes' σ combined and the
//           sources they share (the tool's constants, a station both rest on) counted once
//           (core::expectComparison, RunComparison.h), green inside / red outside; the trade's
//           acceptance (±1° above 10° of inclination, ±5° below: the row's own tolerance) as two
//           dashed grey edges; and, when a
//           truth file lies beside the log (the simulator's <stem>.truth.csv), the actual error
//           of every survey point (azimuth − truth, wrapped) inside its own ±σ band; the legend
//           says which is which.

#include <array>
#include <optional>
#include <span>
#include <vector>

#include "core/station/StationSettings.h"

class vtkChartXY;
class vtkPlot;

namespace apsida::core {
struct ProcessedRun;
}
namespace apsida::io {
struct TruthPoint;
}

namespace apsida::views {

class AzimuthErrorScene {
  public:
    /// What was plotted, for tests and the status bar.
    struct Counts {
        int sin = 0, tg = 0, ml = 0, vertical = 0;
        int continuousPoints = 0;
        int comparisonRows = 0;
        int expectedRows = 0;    ///< comparison rows with an expected band
        int insideExpected = 0;  ///< … whose azimuth difference lies inside it
        int truthRows = 0;       ///< survey points compared with the truth
    };

    /// A station's marker in the σ chart: its index in run.point.stations, MD [m], σ [deg] (the
    /// heading's for a vertical station) and the formula it was drawn as.
    struct StationPoint {
        int station = 0;
        double measuredDepth = 0.0, sigma = 0.0;
        core::AzimuthFormula formula = core::AzimuthFormula::Vertical;
    };
    /// A point of a series: MD [m], its value [deg] and the half-width of its band [deg] (the
    /// continuous σ: the value; in/out: the expected ±2σ, or the trade's tolerance where no band
    /// is stated; the truth: ±σ).
    struct SeriesPoint {
        double measuredDepth = 0.0, value = 0.0, band = 0.0;
        bool expected = false;  ///< in/out: `band` is the expected ±2σ, not the tolerance
    };

    void build(vtkChartXY* sigmaChart, vtkChartXY* differenceChart, const core::ProcessedRun& run,
               std::span<const io::TruthPoint> truth = {});
    [[nodiscard]] const Counts& counts() const { return counts_; }

    [[nodiscard]] const std::vector<StationPoint>& stationPoints() const { return stations_; }
    [[nodiscard]] const std::vector<SeriesPoint>& continuousPoints() const { return continuous_; }
    [[nodiscard]] const std::vector<SeriesPoint>& comparisonPoints() const { return comparison_; }
    [[nodiscard]] const std::vector<SeriesPoint>& truthPoints() const { return truth_; }

    /// The selection as a marker (a large orange diamond, no legend entry) at a point (MD, deg) of
    /// the σ chart and of the difference chart; none: the chart shows no selection.
    void setHighlight(vtkChartXY* sigmaChart, vtkChartXY* differenceChart,
                      const std::optional<std::array<double, 2>>& sigmaAt,
                      const std::optional<std::array<double, 2>>& differenceAt);
    [[nodiscard]] bool highlightShown() const { return highlight_[0] || highlight_[1]; }

  private:
    Counts counts_;
    std::vector<StationPoint> stations_;
    std::vector<SeriesPoint> continuous_, comparison_, truth_;
    std::array<vtkPlot*, 2> highlight_{};  // owned by the charts
};

}  // namespace apsida::views
