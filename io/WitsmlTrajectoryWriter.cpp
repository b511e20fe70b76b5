#include "WitsmlTrajectoryWriter.h"

#include <Eigen/Core>
#include <cmath>
#include <pugixml.hpp>
#include <sstream>
#include <stdexcept>

#include "CsvFormat.h"
#include "core/base/Units.h"

namespace apsida::io {

namespace {

namespace u = core::units;

constexpr const char* kNamespace = "http://www.witsml.org/schemas/1series";
constexpr const char* kVersion = "1.4.1.1";
constexpr const char* kModelToolError =
    "apsida-1ax: the one-axis gyro tool's own model, 1 sigma, relative to the first station";

/// A uid of letters, digits, '-' and '_' from free text; fallback when nothing is left.
std::string uidFrom(const std::string& text, const std::string& fallback) {
    std::string out;
    for (const char c : text) {
        const auto uc = static_cast<unsigned char>(c);
        if ((uc >= '0' && uc <= '9') || (uc >= 'A' && uc <= 'Z') || (uc >= 'a' && uc <= 'z') ||
            c == '-' || c == '_')
            out += c;
        else if (!out.empty() && out.back() != '-')
            out += '-';
    }
    while (!out.empty() && out.back() == '-')
        out.pop_back();
    if (out.size() > 64)
        out.resize(64);
    return out.empty() ? fallback : out;
}

void text(pugi::xml_node parent, const char* name, const std::string& value) {
    parent.append_child(name).text().set(value.c_str());
}

void measure(pugi::xml_node parent, const char* name, const char* uom, const std::string& value) {
    pugi::xml_node n = parent.append_child(name);
    n.append_attribute("uom") = uom;
    n.text().set(value.c_str());
}

void measure(pugi::xml_node parent, const char* name, const char* uom, double value, int decimals) {
    measure(parent, name, uom, formatFixed(value, decimals));
}

/// The tool's own model (apsida-1ax) as the station's modelToolError and matrixCov
/// (cs_stnTrajMatrixCov: the 1σ variances in m², no biases: the model has none). On grid north
/// the north/east block turns with dispNs/dispEw: (n, e) → (n cos γ + e sin γ, e cos γ − n sin γ).
void covariance(pugi::xml_node station, const Eigen::Matrix3d& nev, double cosG, double sinG) {
    Eigen::Matrix3d turn = Eigen::Matrix3d::Identity();
    turn.topLeftCorner<2, 2>() << cosG, sinG, -sinG, cosG;
    const Eigen::Matrix3d c = turn * (0.5 * (nev + nev.transpose())) * turn.transpose();
    text(station, "modelToolError", kModelToolError);
    pugi::xml_node m = station.append_child("matrixCov");
    measure(m, "varianceNN", "m2", c(0, 0), 6);
    measure(m, "varianceNE", "m2", c(0, 1), 6);
    measure(m, "varianceNVert", "m2", c(0, 2), 6);
    measure(m, "varianceEE", "m2", c(1, 1), 6);
    measure(m, "varianceEVert", "m2", c(1, 2), 6);
    measure(m, "varianceVertVert", "m2", c(2, 2), 6);
}

}  // namespace

std::string witsmlTrajectory(const core::ProcessedRun& run, const ExportContext& context,
                             const WitsmlOptions& options) {
    const bool grid = options.azimuthReference == WitsmlOptions::North::Grid;
    const std::size_t n = run.trajectory.size();
    if (grid && context.grid.size() < n)
        throw std::invalid_argument(
            "WITSML: a grid azimuth reference needs a grid value for "
            "every trajectory point");
    // Grid: a direction of true azimuth A has grid azimuth A − γ, γ the convergence.
    const double convergence =
        grid && n > 0 ? u::wrapPi(run.trajectory[0].station.azimuth - context.grid[0].gridAzimuth)
                      : 0.0;
    const double cosG = std::cos(convergence);
    const double sinG = std::sin(convergence);

    const RawLogStrings& s = context.strings;
    const std::string wellName = s.well.empty() ? std::string("unnamed well") : s.well;
    const std::string uidWell =
        options.uidWell.empty() ? uidFrom(s.uwi.empty() ? s.well : s.uwi, "well") : options.uidWell;
    const std::string uidWellbore =
        options.uidWellbore.empty() ? uidWell + "-wb1" : options.uidWellbore;
    const std::string uid = options.uid.empty() ? uidWell + "-gyro" : options.uid;
    std::string name = options.name;
    if (name.empty())
        name = s.date.empty() ? std::string("Gyro survey") : "Gyro survey " + s.date;

    pugi::xml_document doc;
    pugi::xml_node decl = doc.append_child(pugi::node_declaration);
    decl.append_attribute("version") = "1.0";
    decl.append_attribute("encoding") = "UTF-8";
    pugi::xml_node root = doc.append_child("trajectorys");
    root.append_attribute("xmlns") = kNamespace;
    root.append_attribute("version") = kVersion;

    pugi::xml_node traj = root.append_child("trajectory");
    traj.append_attribute("uidWell") = uidWell.c_str();
    traj.append_attribute("uidWellbore") = uidWellbore.c_str();
    traj.append_attribute("uid") = uid.c_str();
    text(traj, "nameWell", wellName);
    text(traj, "nameWellbore", options.nameWellbore.empty() ? wellName : options.nameWellbore);
    text(traj, "name", name);
    if (!context.timeStart.empty())
        text(traj, "dTimTrajStart", context.timeStart);
    if (!context.timeEnd.empty())
        text(traj, "dTimTrajEnd", context.timeEnd);
    if (n > 0) {
        measure(traj, "mdMn", "m", run.trajectory.front().station.measuredDepth, 3);
        measure(traj, "mdMx", "m", run.trajectory.back().station.measuredDepth, 3);
    }
    if (!s.serviceCompany.empty())
        text(traj, "serviceCompany", s.serviceCompany);
    if (options.verticalSectionAzimuth)
        measure(traj, "aziVertSect", "dega",
                formatDegrees(u::wrapTwoPi(*options.verticalSectionAzimuth), 4));
    text(traj, "aziRef", grid ? "grid north" : "true north");

    for (std::size_t i = 0; i < n; ++i) {
        const core::TrajectoryPoint& p = run.trajectory[i];
        const bool continuous =
            i < run.run.survey.size() && run.run.survey[i].source == core::SurveySource::Continuous;
        const double azimuth = grid ? context.grid[i].gridAzimuth : p.station.azimuth;
        const double north = grid ? p.north * cosG + p.east * sinG : p.north;
        const double east = grid ? p.east * cosG - p.north * sinG : p.east;

        pugi::xml_node st = traj.append_child("trajectoryStation");
        st.append_attribute("uid") = ("stn-" + std::to_string(i + 1)).c_str();
        text(st, "typeTrajStation", continuous ? "gyro inertial" : "gyro north seeking");
        text(st, "typeSurveyTool", continuous ? "gyroscopic inertial" : "gyroscopic north seeking");
        measure(st, "md", "m", p.station.measuredDepth, 3);
        measure(st, "tvd", "m", p.verticalDepth, 3);
        measure(st, "incl", "dega", formatDegrees(p.station.inclination, 4));
        measure(st, "azi", "dega", formatDegrees(u::wrapTwoPi(azimuth), 4));
        measure(st, "dispNs", "m", north, 3);
        measure(st, "dispEw", "m", east, 3);
        if (options.verticalSectionAzimuth) {
            const double a = *options.verticalSectionAzimuth;
            measure(st, "vertSect", "m", north * std::cos(a) + east * std::sin(a), 3);
        }
        // rad/m → °/30 m (the 1.4.1.1 anglePerLengthUom has dega/30m and dega/m, not /10 m).
        measure(st, "dls", "dega/30m", formatDegrees(p.doglegPer(30.0), 4));
        if (run.positionCovariance.size() == n)
            covariance(st, run.positionCovariance[i], cosG, sinG);
    }

    pugi::xml_node common = traj.append_child("commonData");
    text(common, "sourceName", "Apsida " + context.softwareVersion);
    std::string comment =
        "Gyroscopic inclinometer survey processed by Apsida " + context.softwareVersion;
    if (!context.sourceFile.empty())
        comment += " from " + context.sourceFile;
    comment += "; minimum curvature";
    if (!run.trajectory.empty())
        comment += "; start: " + std::string(tieSourceSentence(run.tieSource));
    text(common, "comments", comment);

    std::ostringstream out;
    doc.save(out, "  ", pugi::format_default, pugi::encoding_utf8);
    return out.str();
}

}  // namespace apsida::io
