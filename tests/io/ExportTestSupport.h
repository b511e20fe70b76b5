#pragma once
// A processed run for the export tests: the simulator's `stations` scenario at 10 Hz through
// core::processLog (made once per test process), with the context a raw log would give.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "core/base/Units.h"
#include "core/processing/Processing.h"
#include "core/simulation/SimulationScenarios.h"
#include "io/ExportContext.h"

namespace apsida::io::test {

inline const core::Simulation& exportSimulation() {
    static const core::Simulation sim = [] {
        core::ScenarioSettings s = core::scenarioSettings("stations").value();
        s.sampleRate = 10.0;
        return core::makeScenario("stations", s).value().simulate().value();
    }();
    return sim;
}

inline const core::ProcessedRun& exportRun() {
    static const core::ProcessedRun run = [] {
        auto r = core::processLog(exportSimulation().log, {});
        if (!r.ok())
            throw std::runtime_error(r.error());
        return std::move(r).value();
    }();
    return run;
}

/// The strings of a Russian log, the simulated site with an EKB; no grid unless withGrid (then a
/// made-up grid: convergence 1.5°, a false easting).
inline ExportContext exportContext(bool withGrid = false) {
    ExportContext c;
    c.strings.company = "ООО «Татнефть»";
    c.strings.well = "1234Б";
    c.strings.field = "Ромашкинское";
    c.strings.location = "куст 7";
    c.strings.serviceCompany = "Gyro & Co";
    c.strings.date = "2024-05-14";
    c.strings.uwi = "RU-1234B";
    c.site = exportSimulation().log.site;
    c.site.rotaryTableElevation = 182.5;
    c.softwareVersion = "0.1.0";
    c.sourceFile = "sample-stations.las";
    if (withGrid) {
        for (const core::TrajectoryPoint& p : exportRun().trajectory)
            c.grid.push_back(
                {500000.0 + p.east, 6100000.0 + p.north,
                 core::units::wrapTwoPi(p.station.azimuth - 1.5 * core::units::kDegree)});
    }
    return c;
}

/// A fresh file path in the temporary directory (removed by the caller).
inline std::filesystem::path exportTempPath(const std::string& name) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    return std::filesystem::temp_directory_path() /
           ("apsida-" + std::string(info->name()) + "-" + std::to_string(::getpid()) + "-" + name);
}

}  // namespace apsida::io::test
