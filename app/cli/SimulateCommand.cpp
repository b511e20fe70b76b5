#include "SimulateCommand.h"

#include <ostream>

#include "core/simulation/SimulationScenarios.h"
#include "io/AtomicFile.h"
#include "io/RawLogWriter.h"
#include "io/TruthTable.h"

namespace apsida::cli {

namespace {

/// FILE.las → FILE.truth.csv (the sample logs' naming).
std::string truthPathOf(const std::string& logPath) {
    const std::string stem =
        logPath.size() > 4 && (logPath.ends_with(".las") || logPath.ends_with(".LAS"))
            ? logPath.substr(0, logPath.size() - 4)
            : logPath;
    return stem + ".truth.csv";
}

}  // namespace

int runSimulate(const SimulateOptions& options, std::ostream& out, std::ostream& err) {
    auto settings = core::scenarioSettings(options.scenario);
    if (!settings) {
        err << "apsida-cli: " << settings.error() << '\n';
        return 2;
    }
    core::ScenarioSettings s = settings.value();
    if (options.seed)
        s.seed = *options.seed;
    if (options.sampleRate)
        s.sampleRate = *options.sampleRate;
    const auto scenario = core::makeScenario(options.scenario, s);
    if (!scenario) {
        err << "apsida-cli: " << scenario.error() << '\n';
        return 2;
    }
    const auto sim = scenario->simulate();
    if (!sim)
        throw std::runtime_error("simulate " + options.scenario + ": " + sim.error());

    const std::string logPath =
        options.outPath.empty() ? options.scenario + ".las" : options.outPath;
    const std::string truthPath = truthPathOf(logPath);
    io::RawLogHeader header;
    header.strings.well = "apsida-" + options.scenario;
    header.strings.company = "APSIDA SIMULATOR";
    header.strings.field = "SIMULATED";
    header.strings.serviceCompany = "APSIDA";
    header.strings.tool = "APSIDA-1AX-SIM";
    header.strings.serialNumber = "seed " + std::to_string(s.seed);
    header.otherText = "Simulated by apsida-cli simulate " + options.scenario + " (seed " +
                       std::to_string(s.seed) + "): " + scenario->description;
    // The truth first, then the log: both are written whole or not at all.
    io::AtomicFileSet files;
    files.add(truthPath, io::truthCsv(sim->truth));
    io::writeRawLog(logPath, sim->log, header);
    files.commit();
    out << "simulate " << options.scenario << ": " << sim->log.samples.size() << " samples at "
        << s.sampleRate << " Hz, " << sim->truth.stations.size() << " stations; wrote " << logPath
        << " and " << truthPath << '\n';
    return 0;
}

}  // namespace apsida::cli
