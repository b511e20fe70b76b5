#pragma once
// Builds the 3D scene of a run's well path (the "part manager" of the trajectory: the view only
// holds what this makes). World axes: x east, y north, z = −TVD (up is up), metres. The tube
// follows the minimum-curvature arcs, not the chords; stations sit where the trajectory puts
// their MD, rejected ones too (interpolated on the arc), coloured by their QC state. The 95 %
// uncertainty shows as rings normal to the hole and a translucent envelope joining them.

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "TextBox.h"

class vtkRenderer;

namespace apsida::core {
struct ProcessedRun;
struct StationReport;
}  // namespace apsida::core

namespace apsida::views {

struct PlannedPath;

/// What colours the tube.
enum class ColourBy {
    DoglegSeverity,  ///< °/10 m (or per 30 m), of the interval ending at each point
    AzimuthSigma,    ///< the survey's predicted 1σ of azimuth, °, linear in MD between points
};

/// A station's QC state as the views colour it.
enum class StationQc { Ok, Flagged, Rejected };

struct TrajectorySceneSettings {
    ColourBy colourBy = ColourBy::DoglegSeverity;
    /// MD between depth labels [m]; 0 picks a round interval giving about ten labels.
    double depthLabelInterval = 0.0;
    /// Dogleg severity per this many metres (10: the Russian convention; 30 elsewhere).
    int doglegPer = 10;
    /// The 95 % uncertainty of the run's position covariance: rings normal to the hole at
    /// UncertaintyGeometry's ellipsePoints and a translucent tube through them along the path.
    bool ellipses = true;
};

class TrajectoryScene {
  public:
    TrajectoryScene();
    ~TrajectoryScene();
    TrajectoryScene(const TrajectoryScene&) = delete;
    TrajectoryScene& operator=(const TrajectoryScene&) = delete;

    /// Replaces what it added to the renderer before with the run's scene, and frames the camera.
    void build(vtkRenderer* renderer, const core::ProcessedRun& run,
               const TrajectorySceneSettings& settings);
    /// The same with a survey plan beside the run, or alone (run null): the planned path as a
    /// dashed line, its predicted 95 % horizontal ellipses as rings at their TVD and the 95 % TVD
    /// interval as a vertical bar through each (settings.ellipses), in the plan's colour, under one
    /// exaggeration with the run's (PlannedPath's sharedExaggeration), named in a caption.
    void build(vtkRenderer* renderer, const core::ProcessedRun* run, const PlannedPath* plan,
               const TrajectorySceneSettings& settings);
    /// Removes its props from the renderer.
    void clear();

    /// The camera back to where build framed it.
    void resetCamera();
    /// The selection's marker at a world point, or hidden.
    void setHighlight(const std::optional<std::array<double, 3>>& world);
    [[nodiscard]] bool highlightShown() const;
    /// Shows the labels that fit this frame (before each render) and says where they are.
    void declutter(vtkRenderer* renderer);
    [[nodiscard]] std::vector<TextBox> textBoxes(vtkRenderer* renderer, double pixelRatio) const;
    /// World positions of the trajectory's points (run.trajectory, in order).
    [[nodiscard]] const std::vector<std::array<double, 3>>& pointPositions() const;

    /// World positions (east, north, −TVD) [m] of run.point.stations, in that order.
    [[nodiscard]] const std::vector<std::array<double, 3>>& stationPositions() const;
    [[nodiscard]] const std::vector<StationQc>& stationStates() const;
    /// The range of the tube's colour scale (°/10 m or °/30 m, or degrees of σ).
    [[nodiscard]] std::array<double, 2> colourRange() const;
    /// The number of uncertainty rings the last build drew (0 without ellipses or covariance).
    [[nodiscard]] std::size_t ellipseCount() const;
    /// Their display exaggeration (UncertaintyGeometry's runExaggeration; the caption says it).
    [[nodiscard]] double ellipseExaggeration() const;
    /// The plan's horizontal rings the last build drew (world coordinates, exaggerated), their
    /// centres, and the half-length of each TVD bar [m, exaggerated]; empty without a plan.
    [[nodiscard]] const std::vector<std::vector<std::array<double, 3>>>& plannedRings() const;
    [[nodiscard]] const std::vector<std::array<double, 3>>& plannedCentres() const;
    [[nodiscard]] const std::vector<double>& plannedBars() const;

    static StationQc qcOf(const core::StationReport& station);
    /// RGB in 0…1: ok green, flagged orange, rejected red.
    static std::array<double, 3> colourOf(StationQc state);

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace apsida::views
