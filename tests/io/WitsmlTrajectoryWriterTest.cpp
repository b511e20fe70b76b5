// The WITSML 1.4.1.1 trajectory: well-formed (xmllint --noout, when installed), the namespace and
// version, every trajectory point as a trajectoryStation, the elements of obj_trajectory and
// cs_trajectoryStation in the schema's order, their units, the dogleg converted to °/30 m, and the
// tool's own covariance as each station's matrixCov (turned with the components on grid north).

#include "io/WitsmlTrajectoryWriter.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <pugixml.hpp>
#include <vector>

#include "ExportTestSupport.h"

namespace apsida::io {
namespace {

using core::units::radToDeg;

// The sequences of the WITSML 1.4.1.1 data schema (obj_trajectory.xsd with grp_trajectory,
// cs_trajectoryStation.xsd), every element, so that the order of whatever is written is checked.
const std::vector<std::string> kTrajectoryOrder = {
    "nameWell",           "nameWellbore", "name",        "objectGrowing", "parentTrajectory",
    "dTimTrajStart",      "dTimTrajEnd",  "mdMn",        "mdMx",          "serviceCompany",
    "magDeclUsed",        "gridCorUsed",  "gridConUsed", "aziVertSect",   "dispNsVertSectOrig",
    "dispEwVertSectOrig", "definitive",   "memory",      "finalTraj",     "aziRef",
    "trajectoryStation",  "commonData",   "customData"};
const std::vector<std::string> kStationOrder = {"target",
                                                "dTimStn",
                                                "typeTrajStation",
                                                "typeSurveyTool",
                                                "calcAlgorithm",
                                                "md",
                                                "tvd",
                                                "incl",
                                                "azi",
                                                "mtf",
                                                "gtf",
                                                "dispNs",
                                                "dispEw",
                                                "vertSect",
                                                "dls",
                                                "rateTurn",
                                                "rateBuild",
                                                "mdDelta",
                                                "tvdDelta",
                                                "modelToolError",
                                                "iscwsaToolErrorModel",
                                                "gravTotalUncert",
                                                "dipAngleUncert",
                                                "magTotalUncert",
                                                "gravAccelCorUsed",
                                                "magXAxialCorUsed",
                                                "sagCorUsed",
                                                "magDrlstrCorUsed",
                                                "infieldRefCorUsed",
                                                "interpolatedInfieldRefCorUsed",
                                                "inHoleRefCorUsed",
                                                "axialMagInterferenceCorUsed",
                                                "cosagCorUsed",
                                                "MSACorUsed",
                                                "gravTotalFieldReference",
                                                "magTotalFieldReference",
                                                "magDipAngleReference",
                                                "magModelUsed",
                                                "magModelValid",
                                                "geoModelUsed",
                                                "statusTrajStation",
                                                "rawData",
                                                "corUsed",
                                                "valid",
                                                "matrixCov",
                                                "location",
                                                "sourceStation",
                                                "commonData",
                                                "extensionNameValue"};

/// cs_stnTrajMatrixCov's sequence as written (no biases: the model has none).
const std::vector<std::string> kCovarianceOrder = {
    "varianceNN", "varianceNE", "varianceNVert", "varianceEE", "varianceEVert", "varianceVertVert"};

/// The children's names, each checked to be in the sequence and not before its predecessor
/// (repeats only where allowed).
std::vector<std::string> orderedChildren(pugi::xml_node node, const std::vector<std::string>& seq,
                                         const std::vector<std::string>& repeatable) {
    std::vector<std::string> names;
    std::size_t last = 0;
    for (pugi::xml_node c = node.first_child(); c; c = c.next_sibling()) {
        if (c.type() != pugi::node_element)
            continue;
        const std::string name = c.name();
        const auto it = std::find(seq.begin(), seq.end(), name);
        EXPECT_NE(it, seq.end()) << name << " is not in the schema's sequence";
        const auto at = static_cast<std::size_t>(it - seq.begin());
        const bool repeat = !names.empty() && names.back() == name;
        if (repeat) {
            EXPECT_NE(std::find(repeatable.begin(), repeatable.end(), name), repeatable.end())
                << name << " repeated";
        } else if (!names.empty()) {
            EXPECT_GT(at, last) << name << " after " << names.back();
        }
        last = at;
        if (!repeat)
            names.push_back(name);
    }
    return names;
}

pugi::xml_document parse(const std::string& xml) {
    pugi::xml_document doc;
    const pugi::xml_parse_result r = doc.load_string(xml.c_str());
    EXPECT_TRUE(r) << r.description() << " at " << r.offset;
    return doc;
}

double value(pugi::xml_node station, const char* name, const char* uom) {
    const pugi::xml_node n = station.child(name);
    EXPECT_TRUE(n) << name;
    EXPECT_STREQ(n.attribute("uom").value(), uom) << name;
    return n.text().as_double();
}

TEST(WitsmlTrajectoryWriter, XmllintFindsItWellFormed) {
    const std::string xml = witsmlTrajectory(test::exportRun(), test::exportContext());
    if (std::system("command -v xmllint >/dev/null 2>&1") != 0)
        GTEST_SKIP() << "xmllint is not installed (Debian: libxml2-utils)";
    const auto path = test::exportTempPath("trajectory.xml");
    std::ofstream(path, std::ios::binary) << xml;
    const std::string command = "xmllint --noout '" + path.string() + "'";
    const int rc = std::system(command.c_str());
    std::filesystem::remove(path);
    EXPECT_EQ(rc, 0) << command;
}

TEST(WitsmlTrajectoryWriter, EveryStationWithTheRequiredElementsInOrder) {
    const core::ProcessedRun& run = test::exportRun();
    const std::string xml = witsmlTrajectory(run, test::exportContext());
    EXPECT_EQ(xml.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>", 0), 0U);
    const pugi::xml_document doc = parse(xml);
    const pugi::xml_node root = doc.document_element();
    EXPECT_STREQ(root.name(), "trajectorys");
    EXPECT_STREQ(root.attribute("xmlns").value(), "http://www.witsml.org/schemas/1series");
    EXPECT_STREQ(root.attribute("version").value(), "1.4.1.1");

    const pugi::xml_node traj = root.child("trajectory");
    ASSERT_TRUE(traj);
    EXPECT_FALSE(traj.next_sibling("trajectory"));
    EXPECT_STREQ(traj.attribute("uidWell").value(), "RU-1234B");
    EXPECT_STREQ(traj.attribute("uidWellbore").value(), "RU-1234B-wb1");
    EXPECT_TRUE(traj.attribute("uid"));
    const auto names = orderedChildren(traj, kTrajectoryOrder, {"trajectoryStation"});
    const std::vector<std::string> expected = {
        "nameWell", "nameWellbore",      "name",      "mdMn", "mdMx", "serviceCompany",
        "aziRef",   "trajectoryStation", "commonData"};
    EXPECT_EQ(names, expected);
    EXPECT_STREQ(traj.child_value("nameWell"), "1234Б");
    EXPECT_STREQ(traj.child_value("aziRef"), "true north");
    EXPECT_NEAR(value(traj, "mdMn", "m"), run.trajectory.front().station.measuredDepth, 5e-4);
    EXPECT_NEAR(value(traj, "mdMx", "m"), run.trajectory.back().station.measuredDepth, 5e-4);

    ASSERT_EQ(run.positionCovariance.size(), run.trajectory.size());
    const std::vector<std::string> stationElements = {
        "typeTrajStation", "typeSurveyTool", "md", "tvd", "incl", "azi", "dispNs", "dispEw", "dls",
        "modelToolError",  "matrixCov"};
    std::size_t i = 0;
    for (pugi::xml_node st = traj.child("trajectoryStation"); st;
         st = st.next_sibling("trajectoryStation"), ++i) {
        ASSERT_LT(i, run.trajectory.size());
        EXPECT_EQ(orderedChildren(st, kStationOrder, {}), stationElements) << "station " << i;
        EXPECT_TRUE(st.attribute("uid")) << "station " << i;
        const core::TrajectoryPoint& p = run.trajectory[i];
        const bool continuous = run.run.survey[i].source == core::SurveySource::Continuous;
        EXPECT_STREQ(st.child_value("typeTrajStation"),
                     continuous ? "gyro inertial" : "gyro north seeking");
        EXPECT_STREQ(st.child_value("typeSurveyTool"),
                     continuous ? "gyroscopic inertial" : "gyroscopic north seeking");
        EXPECT_NEAR(value(st, "md", "m"), p.station.measuredDepth, 5e-4);
        EXPECT_NEAR(value(st, "tvd", "m"), p.verticalDepth, 5e-4);
        EXPECT_NEAR(value(st, "incl", "dega"), radToDeg(p.station.inclination), 5e-5);
        EXPECT_NEAR(value(st, "azi", "dega"), radToDeg(p.station.azimuth), 5e-5);
        EXPECT_NEAR(value(st, "dispNs", "m"), p.north, 5e-4);
        EXPECT_NEAR(value(st, "dispEw", "m"), p.east, 5e-4);
        // Our °/10 m, three times over: °/30 m.
        EXPECT_NEAR(value(st, "dls", "dega/30m"), radToDeg(p.doglegSeverity) * 30.0, 5e-5);
        // The tool's own model: the 1σ NEV covariance, in cs_stnTrajMatrixCov's order.
        EXPECT_EQ(std::string(st.child_value("modelToolError")).rfind("apsida-1ax", 0), 0U);
        const pugi::xml_node m = st.child("matrixCov");
        std::vector<std::string> covNames;
        for (pugi::xml_node c = m.first_child(); c; c = c.next_sibling())
            covNames.emplace_back(c.name());
        EXPECT_EQ(covNames, kCovarianceOrder) << "station " << i;
        const Eigen::Matrix3d& c = run.positionCovariance[i];
        EXPECT_NEAR(value(m, "varianceNN", "m2"), c(0, 0), 5e-7);
        EXPECT_NEAR(value(m, "varianceNE", "m2"), c(0, 1), 5e-7);
        EXPECT_NEAR(value(m, "varianceNVert", "m2"), c(0, 2), 5e-7);
        EXPECT_NEAR(value(m, "varianceEE", "m2"), c(1, 1), 5e-7);
        EXPECT_NEAR(value(m, "varianceEVert", "m2"), c(1, 2), 5e-7);
        EXPECT_NEAR(value(m, "varianceVertVert", "m2"), c(2, 2), 5e-7);
    }
    EXPECT_EQ(i, run.trajectory.size());
    EXPECT_GT(run.positionCovariance.back()(1, 1), 1e-4);  // a covariance worth checking
}

// Without a covariance (the model could not be propagated) a station has neither element.
TEST(WitsmlTrajectoryWriter, NoCovarianceNoMatrix) {
    core::ProcessedRun run = test::exportRun();
    run.positionCovariance.clear();
    const pugi::xml_document doc = parse(witsmlTrajectory(run, test::exportContext()));
    const pugi::xml_node st = doc.document_element().child("trajectory").child("trajectoryStation");
    ASSERT_TRUE(st);
    EXPECT_FALSE(st.child("matrixCov"));
    EXPECT_FALSE(st.child("modelToolError"));
}

TEST(WitsmlTrajectoryWriter, GridNorthAndVerticalSection) {
    const core::ProcessedRun& run = test::exportRun();
    ExportContext context = test::exportContext(true);
    context.timeStart = "2024-05-14T09:30:00+03:00";
    context.timeEnd = "2024-05-14T12:10:00+03:00";
    WitsmlOptions options;
    options.azimuthReference = WitsmlOptions::North::Grid;
    options.verticalSectionAzimuth = 30.0 * core::units::kDegree;
    const pugi::xml_document doc = parse(witsmlTrajectory(run, context, options));
    const pugi::xml_node traj = doc.document_element().child("trajectory");
    const auto names = orderedChildren(traj, kTrajectoryOrder, {"trajectoryStation"});
    EXPECT_EQ(names[3], "dTimTrajStart");
    EXPECT_EQ(names[4], "dTimTrajEnd");
    EXPECT_STREQ(traj.child_value("aziRef"), "grid north");
    EXPECT_NEAR(value(traj, "aziVertSect", "dega"), 30.0, 1e-9);
    std::size_t i = 0;
    for (pugi::xml_node st = traj.child("trajectoryStation"); st;
         st = st.next_sibling("trajectoryStation"), ++i) {
        const auto stationNames = orderedChildren(st, kStationOrder, {});
        EXPECT_NE(std::find(stationNames.begin(), stationNames.end(), "vertSect"),
                  stationNames.end());
        const core::TrajectoryPoint& p = run.trajectory[i];
        EXPECT_NEAR(core::units::wrap180(radToDeg(p.station.azimuth) - value(st, "azi", "dega")),
                    1.5, 2e-4);
        // Grid components: the same horizontal distance, turned by the convergence.
        const double n = value(st, "dispNs", "m");
        const double e = value(st, "dispEw", "m");
        EXPECT_NEAR(std::hypot(n, e), p.displacement(), 2e-3);
        const double a = 30.0 * core::units::kDegree;
        EXPECT_NEAR(value(st, "vertSect", "m"), n * std::cos(a) + e * std::sin(a), 2e-3);
        // The north/east block turns with the components: its trace, determinant and the
        // vertical variance stay; the cross term follows the 1.5° turn.
        const pugi::xml_node m = st.child("matrixCov");
        const Eigen::Matrix3d& c = run.positionCovariance[i];
        const double nn = value(m, "varianceNN", "m2"), ee = value(m, "varianceEE", "m2");
        const double ne = value(m, "varianceNE", "m2");
        EXPECT_NEAR(nn + ee, c(0, 0) + c(1, 1), 2e-6);
        EXPECT_NEAR(nn * ee - ne * ne, c(0, 0) * c(1, 1) - c(0, 1) * c(0, 1),
                    1e-5 * (1.0 + c(0, 0) * c(1, 1)));
        EXPECT_NEAR(value(m, "varianceVertVert", "m2"), c(2, 2), 5e-7);
        const double g = 1.5 * core::units::kDegree;
        EXPECT_NEAR(nn,
                    c(0, 0) * std::cos(g) * std::cos(g) +
                        2.0 * c(0, 1) * std::cos(g) * std::sin(g) +
                        c(1, 1) * std::sin(g) * std::sin(g),
                    2e-6);
    }
    EXPECT_EQ(i, run.trajectory.size());
    EXPECT_THROW(witsmlTrajectory(run, test::exportContext(false), options), std::invalid_argument);
}

TEST(WitsmlTrajectoryWriter, ContinuousPointsAreInertialGyroStations) {
    core::ProcessedRun run = test::exportRun();
    ASSERT_GE(run.run.survey.size(), 3U);
    run.run.survey[1].source = core::SurveySource::Continuous;
    const pugi::xml_document doc = parse(witsmlTrajectory(run, test::exportContext()));
    const pugi::xml_node first =
        doc.document_element().child("trajectory").child("trajectoryStation");
    const pugi::xml_node second = first.next_sibling("trajectoryStation");
    EXPECT_STREQ(first.child_value("typeTrajStation"), "gyro north seeking");
    EXPECT_STREQ(second.child_value("typeTrajStation"), "gyro inertial");
    EXPECT_STREQ(second.child_value("typeSurveyTool"), "gyroscopic inertial");
    EXPECT_STREQ(second.next_sibling("trajectoryStation").child_value("typeSurveyTool"),
                 "gyroscopic north seeking");
}

}  // namespace
}  // namespace apsida::io
