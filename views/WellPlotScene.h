#pragma once
// Builds the 2D plots of the well path into a vtkChartXY: the plan (east across, north up) and
// the vertical section (the displacement along a section azimuth across, −TVD up so that depth
// reads downward), with the stations marked in their QC colours and the wellhead, and the 95 %
// error ellipses of the run's position covariance (UncertaintyGeometry) when asked for.

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

class vtkChartXY;
class vtkPlot;

namespace apsida::core {
struct ProcessedRun;
}

namespace apsida::views {

enum class WellProjection { Plan, Section };

class WellPlotScene {
  public:
    /// Clears the chart's plots and adds the path, the stations and the wellhead, and with
    /// `ellipses` the 95 % ellipses (plan: horizontal; section: in the section plane) at
    /// UncertaintyGeometry's ellipsePoints. For a section, `sectionAzimuth` is the direction the
    /// displacement is measured along [rad from north].
    void build(vtkChartXY* chart, const core::ProcessedRun& run, WellProjection projection,
               double sectionAzimuth, bool ellipses = true);

    /// The number of ellipses the last build drew, and their display exaggeration
    /// (UncertaintyGeometry's runExaggeration; the legend names it).
    [[nodiscard]] std::size_t ellipseCount() const { return ellipseCount_; }
    [[nodiscard]] double ellipseExaggeration() const { return exaggeration_; }

    /// A marker on a point of the plot (plot units), or none; replaces the last one.
    void setHighlight(vtkChartXY* chart, const std::optional<std::array<double, 2>>& at);
    [[nodiscard]] bool highlightShown() const { return highlight_ != nullptr; }
    /// Where the stations (run.point.stations, in order) and the trajectory's points were drawn,
    /// in plot units.
    [[nodiscard]] const std::vector<std::array<double, 2>>& stationPoints() const {
        return stations_;
    }
    [[nodiscard]] const std::vector<std::array<double, 2>>& trajectoryPoints() const {
        return points_;
    }
    /// A point of the trajectory (by MD) in plot units.
    [[nodiscard]] std::array<double, 2> at(const core::ProcessedRun& run, double md) const;

    /// The extent of what was plotted, in plot units: x min, x max, y min, y max [m].
    [[nodiscard]] const std::array<double, 4>& bounds() const { return bounds_; }

    /// The section azimuth of the trade's default: the direction of the bottom point's
    /// horizontal displacement [rad]; 0 for a well without displacement.
    static double defaultSectionAzimuth(const core::ProcessedRun& run);

  private:
    std::array<double, 4> bounds_{0, 1, 0, 1};
    WellProjection projection_ = WellProjection::Plan;
    double azimuth_ = 0.0;
    std::vector<std::array<double, 2>> stations_, points_;
    vtkPlot* highlight_ = nullptr;  // owned by the chart
    std::size_t ellipseCount_ = 0;
    double exaggeration_ = 1.0;
};

}  // namespace apsida::views
