#pragma once
// Builds the whipstock rose: per station the housing-mark heading (north up) or the gravity
// toolface (high side up), both clockwise (conventions §5), each with its ±σ wedge and its
// number, the compass or high-side labels, degree ticks and the target face as a line. Drawn by
// a custom 2D context item (VTK 9.1 has no polar chart); the item lives in the .cpp.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "RoseGeometry.h"
#include "TrajectoryScene.h"

class vtkContextScene;

namespace apsida::core {
struct ProcessedRun;
}

namespace apsida::views {

/// What the rose is referenced to.
enum class RoseMode {
    Heading,   ///< housing-mark heading, north up
    Toolface,  ///< gravity toolface, high side up
    Auto,      ///< toolface when the stations' median inclination is above 5°, else heading
};

struct RoseMarker {
    int station = 0;     ///< index in run.point.stations
    double angle = 0.0;  ///< clockwise from the rose's up [rad]
    double sigma = 0.0;  ///< 1σ [rad]
    double ring = 0.7;   ///< radius fraction
    StationQc qc = StationQc::Ok;
};

class WhipstockScene {
  public:
    WhipstockScene();
    ~WhipstockScene();
    WhipstockScene(const WhipstockScene&) = delete;
    WhipstockScene& operator=(const WhipstockScene&) = delete;

    /// Adds the rose item to the scene (once).
    void attach(vtkContextScene* scene);
    /// The markers of the run in the mode (Auto resolved); the rose redraws with them.
    void build(const core::ProcessedRun& run, RoseMode mode);
    void clear();
    /// The target face [rad, the rose's reference], drawn as a line; none: not drawn.
    void setTargetFace(std::optional<double> angle);

    /// The station drawn as the selection (a ring round its marker); -1 none.
    void setSelected(int station);
    [[nodiscard]] int selected() const;

    /// The mode in use after Auto was resolved.
    [[nodiscard]] RoseMode resolvedMode() const;
    [[nodiscard]] const std::vector<RoseMarker>& markers() const;

    /// Heading or Toolface for Auto: the trade's 5° threshold (conventions §5) on the median
    /// inclination of the solved stations.
    static RoseMode resolve(const core::ProcessedRun& run, RoseMode mode);

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace apsida::views
