#pragma once
// Builds the 2D plots of the well path into a vtkChartXY: the plan (east across, north up) and
// the vertical section (the displacement along a section azimuth across, −TVD up so that depth
// reads downward), with the stations marked in their QC colours and the wellhead, and the 95 %
// error ellipses of the run's position covariance (UncertaintyGeometry) when asked for.

#include <QString>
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

struct PlannedPath;

enum class WellProjection { Plan, Section };

class WellPlotScene {
  public:
    /// Clears the chart's plots and adds the path, the stations and the wellhead, and with
    /// `ellipses` the 95 % ellipses (plan: horizontal; section: in the section plane) at
    /// UncertaintyGeometry's ellipsePoints. For a section, `sectionAzimuth` is the direction the
    /// displacement is measured along [rad from north].
    void build(vtkChartXY* chart, const core::ProcessedRun& run, WellProjection projection,
               double sectionAzimuth, bool ellipses = true);
    /// The same with a survey plan beside the run, or alone (run null): the planned path dashed
    /// and its predicted 95 % ellipses (plan: horizontal; section: in the section plane, which
    /// shows the TVD interval) in another colour, under one exaggeration with the run's
    /// (PlannedPath's sharedExaggeration), named in the legend.
    void build(vtkChartXY* chart, const core::ProcessedRun* run, const PlannedPath* plan,
               WellProjection projection, double sectionAzimuth, bool ellipses);

    /// The planned ellipses the last build drew, their outlines in plot units (exaggerated by
    /// ellipseExaggeration) and their centres.
    [[nodiscard]] std::size_t plannedEllipseCount() const { return plannedOutlines_.size(); }
    [[nodiscard]] const std::vector<std::vector<std::array<double, 2>>>& plannedOutlines() const {
        return plannedOutlines_;
    }
    [[nodiscard]] const std::vector<std::array<double, 2>>& plannedCentres() const {
        return plannedCentres_;
    }
    /// The legend's name of the planned ellipses (empty when none were drawn).
    [[nodiscard]] const QString& plannedLabel() const { return plannedLabel_; }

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
    /// The same of a plan's path (when no run is open).
    static double defaultSectionAzimuth(const PlannedPath& plan);

  private:
    std::array<double, 4> bounds_{0, 1, 0, 1};
    WellProjection projection_ = WellProjection::Plan;
    double azimuth_ = 0.0;
    std::vector<std::array<double, 2>> stations_, points_;
    vtkPlot* highlight_ = nullptr;  // owned by the chart
    std::size_t ellipseCount_ = 0;
    std::vector<std::vector<std::array<double, 2>>> plannedOutlines_;
    std::vector<std::array<double, 2>> plannedCentres_;
    QString plannedLabel_;
    double exaggeration_ = 1.0;
};

}  // namespace apsida::views
