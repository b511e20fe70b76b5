#pragma once
// The processed trajectory as a WITSML 1.4.1.1 `trajectorys` document (namespace
// http://www.witsml.org/schemas/1series, version="1.4.1.1"), one `trajectory` with one
// `trajectoryStation` per trajectory point. Elements follow the sequences of the 1.4.1.1 data
// schema: obj_trajectory (nameWell, nameWellbore, name, dTimTrajStart?, dTimTrajEnd?, mdMn, mdMx,
// serviceCompany?, aziVertSect?, aziRef, trajectoryStation*, commonData) and cs_trajectoryStation
// (typeTrajStation, typeSurveyTool, md, tvd, incl, azi, dispNs, dispEw, vertSect?, dls,
// modelToolError?, matrixCov?): with the run's position covariance (ProcessedRun::
// positionCovariance, apsida-1ax) each station carries it as matrixCov (varianceNN … VertVert,
// m², 1σ; turned with dispNs/dispEw on grid north) and names the model in modelToolError.
// Units from the 1.4.1.1 unit enumerations: md/tvd/dispNs/dispEw/vertSect "m", incl/azi "dega",
// dls "dega/30m" (our °/10 m × 3). Point stations are typeTrajStation "gyro north seeking" with
// typeSurveyTool "gyroscopic north seeking"; continuous points "gyro inertial" / "gyroscopic
// inertial".

#include <optional>
#include <string>

#include "ExportContext.h"
#include "core/processing/Processing.h"

namespace apsida::io {

struct WitsmlOptions {
    enum class North { True, Grid };
    /// Grid: azimuths are ExportContext::grid's grid azimuths, dispNs/dispEw turned by the grid
    /// convergence at the first point, aziRef "grid north". Needs a grid value for every point.
    North azimuthReference = North::True;
    std::string uidWell;       ///< empty: from the well's name
    std::string uidWellbore;   ///< empty: uidWell + "-wb1"
    std::string uid;           ///< of the trajectory; empty: uidWell + "-gyro"
    std::string nameWellbore;  ///< empty: the well's name
    std::string name;          ///< of the trajectory; empty: "Gyro survey" and the log's DATE
    /// The vertical-section azimuth [rad] in the chosen reference; given: aziVertSect and each
    /// station's vertSect.
    std::optional<double> verticalSectionAzimuth;
};

/// The XML text (UTF-8, with the XML declaration). Throws std::invalid_argument when a grid
/// reference is asked for without a grid value for every point.
std::string witsmlTrajectory(const core::ProcessedRun& run, const ExportContext& context,
                             const WitsmlOptions& options = {});

}  // namespace apsida::io
