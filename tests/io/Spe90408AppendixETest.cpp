// SPE 90408 (Torkildsen et al. 2004) Appendix E, Table E1: the NEV covariances of ISCWSA test well
// #1 (lat 60° N) for the six example gyro models of Appendix D, as transcribed by welleng into
// shared/reference/iscwsa/spe90408_appendixE_well1.csv. Acceptance as in the paper: ±1 %, or ±2 m²
// where the published value is below 200. The models come from spe90408_example_models.csv via
// io::parseSpe90408Model; the engine is core::propagateErrorModel.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/base/Units.h"
#include "core/trajectory/MinimumCurvature.h"
#include "core/uncertainty/PositionUncertainty.h"
#include "io/CsvTable.h"
#include "io/ErrorModelReader.h"
#include "io/FileBytes.h"

namespace apsida::io {
namespace {

const std::string kDir = std::string(APSIDA_SHARED_DIR) + "/reference/iscwsa/";

struct Published {
    std::string well;
    int model = 0;
    double md = 0.0;
    std::array<double, 6> nev{};  // NN NE NV EE EV VV
};

std::vector<Published> readPublished() {
    const CsvTable table = CsvTable::read(kDir + "spe90408_appendixE_well1.csv");
    std::vector<Published> out;
    for (const CsvTable::Row& row : table.rows()) {
        Published p;
        p.well = row.cells.at(0);
        p.model = std::stoi(row.cells.at(1).substr(6));
        p.md = table.number(row, 2);
        for (std::size_t i = 0; i < 6; ++i)
            p.nev[i] = table.number(row, 3 + i);
        out.push_back(p);
    }
    return out;
}

/// MD, inclination, azimuth from the first three columns of an ISCWSA well path file.
std::vector<core::SurveyStation> readWell(const std::string& file, double maxMd = 1e9) {
    const CsvTable table = CsvTable::read(kDir + file);
    std::vector<core::SurveyStation> out;
    for (const CsvTable::Row& row : table.rows()) {
        const double md = table.number(row, 0);
        if (md > maxMd + 1e-9)
            break;
        out.push_back({md, core::units::degToRad(table.number(row, 1)),
                       core::units::degToRad(table.number(row, 2))});
    }
    return out;
}

std::array<double, 6> cells(const Eigen::Matrix3d& c) {
    return {c(0, 0), c(0, 1), c(0, 2), c(1, 1), c(1, 2), c(2, 2)};
}

bool withinTolerance(double published, double ours) {
    if (std::abs(published) < 200.0)
        return std::abs(ours - published) <= 2.0;
    return std::abs(ours - published) <= 0.01 * std::abs(published);
}

/// The covariance of well #1 at its checkpoints for one model (the survey cut at the deepest
/// checkpoint: models 1 and 2 carry 1/cos I terms that cannot be evaluated at 90°).
std::map<double, Eigen::Matrix3d> computeWell1(int model, double deepest) {
    const std::string text = readFileBytes(kDir + "spe90408_example_models.csv");
    const core::ErrorModel m = parseSpe90408Model(text, "spe90408_example_models.csv", model);
    const auto stations = readWell("iscwsa1_wellpath.csv", deepest);
    const auto path = core::minimumCurvature(stations);
    EXPECT_TRUE(path.ok());
    const auto u = core::propagateErrorModel(m, path.value(), core::units::degToRad(60.0));
    EXPECT_TRUE(u.ok()) << (u.ok() ? "" : u.error());
    std::map<double, Eigen::Matrix3d> out;
    if (!u.ok())
        return out;
    for (std::size_t k = 0; k < stations.size(); ++k)
        out[stations[k].measuredDepth] = u->covariance[k];
    return out;
}

TEST(Spe90408AppendixE, Well1AllSixModels) {
    const auto published = readPublished();
    ASSERT_EQ(published.size(), 26u);
    std::map<int, double> deepest;
    for (const Published& p : published)
        deepest[p.model] = std::max(deepest[p.model], p.md);
    std::map<int, std::map<double, Eigen::Matrix3d>> ours;
    for (const auto& [model, md] : deepest)
        ours[model] = computeWell1(model, md);
    const char* names[6] = {"NN", "NE", "NV", "EE", "EV", "VV"};
    int matched = 0;
    std::ostringstream table;
    table << "| model | MD m | cell | published | ours | diff | result |\n"
          << "| --- | --- | --- | --- | --- | --- | --- |\n";
    for (const Published& p : published) {
        ASSERT_TRUE(ours[p.model].count(p.md)) << p.model << " " << p.md;
        const auto c = cells(ours[p.model][p.md]);
        for (std::size_t i = 0; i < 6; ++i) {
            const bool ok = withinTolerance(p.nev[i], c[i]);
            matched += ok ? 1 : 0;
            const double rel =
                p.nev[i] != 0.0 ? 100.0 * (c[i] - p.nev[i]) / std::abs(p.nev[i]) : 0.0;
            std::ostringstream diff;
            diff << std::fixed << std::setprecision(2);
            if (std::abs(p.nev[i]) < 200.0)
                diff << c[i] - p.nev[i];
            else
                diff << rel << " %";
            table << "| " << p.model << " | " << p.md << " | " << names[i] << " | " << p.nev[i]
                  << " | " << std::fixed << std::setprecision(1) << c[i] << std::defaultfloat
                  << std::setprecision(6) << " | " << diff.str() << " | " << (ok ? "pass" : "FAIL")
                  << " |\n";
            EXPECT_TRUE(ok) << "model " << p.model << " MD " << p.md << " " << names[i]
                            << ": published " << p.nev[i] << ", ours " << c[i];
        }
    }
    std::cout << table.str() << "matched " << matched << " of " << published.size() * 6 << '\n';
}

}  // namespace
}  // namespace apsida::io
