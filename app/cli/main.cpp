// apsida-cli: the batch face of the core (shared/spec/cli.md). Exit codes: 0 success, 2 bad input
// or usage (one line on stderr), 1 any other failure. This is the module libapsida_cli.so; the
// program file apsida-cli (Launcher.cpp) loads it and calls apsida_cli_main.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <exception>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "AllanCommand.h"
#include "BenchCommand.h"
#include "PlanCommand.h"
#include "ProcessCommand.h"
#include "SimulateCommand.h"
#include "SummaryCommand.h"
#include "TrajectoryCommand.h"
#include "UncertaintyCommand.h"
#include "core/planning/StationPrediction.h"
#include "core/simulation/SimulationScenarios.h"
#include "core/station/RateSolver.h"
#include "io/InputError.h"
#include "io/ToolModelFile.h"
#include "run/Version.h"

namespace {
constexpr int kExitBadInput = 2;
constexpr int kExitFailure = 1;
}  // namespace

extern "C" __attribute__((visibility("default"))) int apsida_cli_main(int argc, char** argv) {
    CLI::App app{"Apsida: post-processing of one-axis gyroscopic inclinometer logs", "apsida-cli"};
    app.set_version_flag("--version", std::string("apsida-cli ") + apsida::kVersion);
    app.require_subcommand(1);

    std::string benchTable;
    std::string benchEstimator = "lsq";
    CLI::App* bench = app.add_subcommand(
        "bench", "Recompute a dividing-head bench test (five positions 90 degrees apart)");
    bench->add_option("TABLE", benchTable, "CSV with w0_1,w90,w180,w270,w0_2 [deg/h]")->required();
    bench->add_option("--estimator", benchEstimator, "lsq, corrected or paper")
        ->check(CLI::IsMember({"lsq", "corrected", "paper"}));

    apsida::cli::ProcessRequest process;
    std::string processEstimator = "lsq";
    std::string processFormula = "auto";
    std::optional<double> processLatitude;
    std::vector<std::string> processExports;
    std::string processCsvLocale = "point";
    CLI::App* processCmd = app.add_subcommand(
        "process", "Find and solve the stations of a raw probe log; write stations.csv");
    processCmd
        ->add_option("LOG", process.logPath, "raw probe log (LAS 2.0, shared/spec/raw-log.md)")
        ->required();
    processCmd->add_option("--out", process.outDir,
                           "output folder (default: <log name>-apsida/ beside the log)");
    processCmd->add_option("--latitude", processLatitude, "wellhead latitude [deg], overrides LATI")
        ->check(CLI::Range(-90.0, 90.0));
    processCmd->add_option("--estimator", processEstimator, "lsq, corrected or paper")
        ->check(CLI::IsMember({"lsq", "corrected", "paper"}));
    processCmd->add_option("--formula", processFormula, "auto, rule, sin, tg or ml")
        ->check(CLI::IsMember({"auto", "rule", "sin", "tg", "ml"}));
    processCmd
        ->add_option("--step", process.settings.step,
                     "metres between output points of a continuous span")
        ->check(CLI::PositiveNumber);
    processCmd->add_flag("--open-ended", process.settings.openEnded,
                         "do not close continuous spans on the station after them");
    processCmd->add_option("--grid", process.settings.grid,
                           "map grid: utm[:ZONE[N|S]], gk-sk42[:ZONE], gk-gsk2011[:ZONE], "
                           "EPSG:n or none (default utm)");
    processCmd->add_option("--report", process.outputs.passportPath,
                           "write the well passport (PDF) here");
    processCmd
        ->add_option("--lang", process.outputs.language,
                     "language of the summary, the passport and the warnings' text: en or ru")
        ->check(CLI::IsMember({"en", "ru"}));
    processCmd
        ->add_option("--export", processExports,
                     "also write csv (survey.csv), las (survey.las), witsml (trajectory.xml), "
                     "json (result.json)")
        ->delimiter(',')
        ->check(CLI::IsMember({"csv", "las", "witsml", "json"}));
    processCmd
        ->add_option("--csv-locale", processCsvLocale,
                     "survey.csv: point (, and .) or comma (; and , for Russian spreadsheets)")
        ->check(CLI::IsMember({"point", "comma"}));
    std::string processTieOn;
    processCmd->add_option("--tie-on", processTieOn, "MD,TVD,N,E[,INC,AZ] of a known point");
    std::string processTool;
    processCmd->add_option("--tool", processTool,
                           "tool model JSON: the sensor data sheet the error budget propagates");

    std::string surveyPath, trajectoryOut, trajectoryTieOn;
    CLI::App* trajectoryCmd =
        app.add_subcommand("trajectory", "Minimum curvature on a survey table (MD, inc, az)");
    trajectoryCmd->add_option("SURVEY", surveyPath, "CSV: MD [m], inclination, azimuth [deg]")
        ->required();
    trajectoryCmd->add_option("--out", trajectoryOut, "write the table here instead of stdout");
    trajectoryCmd->add_option("--tie-on", trajectoryTieOn, "MD,TVD,N,E of the first station");

    apsida::cli::UncertaintyOptions uncertainty;
    CLI::App* uncertaintyCmd = app.add_subcommand(
        "uncertainty", "Position covariance (N, E, V) of a survey under an ISCWSA error model");
    uncertaintyCmd
        ->add_option("SURVEY", uncertainty.surveyPath, "CSV: MD [m], inclination, azimuth [deg]")
        ->required();
    uncertaintyCmd
        ->add_option("--model", uncertainty.model,
                     "spe90408-1..6, GYRO-NS, GYRO-NS-CT, GYRO-MWD, apsida-1ax (on a "
                     "trajectory.csv of process, with its sigma_azimuth_deg) or an ISCWSA .json "
                     "file")
        ->required();
    uncertaintyCmd->add_option("--latitude", uncertainty.latitudeDeg, "wellhead latitude [deg]")
        ->required()
        ->check(CLI::Range(-89.999, 89.999));
    uncertaintyCmd->add_option("--out", uncertainty.outPath, "write the table here, not stdout");
    std::string uncertaintyTool;
    uncertaintyCmd->add_option("--tool", uncertaintyTool,
                               "tool model JSON for apsida-1ax (its depth scale factor)");

    apsida::cli::SimulateOptions simulate;
    std::optional<std::uint64_t> simulateSeed;
    std::optional<double> simulateRate;
    CLI::App* simulateCmd = app.add_subcommand(
        "simulate", "Write the raw log of a simulated run and its truth (<FILE>.truth.csv)");
    // Every scenario the simulator knows, named from its own list (a new one cannot be left out).
    std::string scenarios;
    const auto names = apsida::core::scenarioNames();
    for (std::size_t i = 0; i < names.size(); ++i)
        scenarios += std::string(i == 0                  ? ""
                                 : i + 1 == names.size() ? " or "
                                                         : ", ") +
                     std::string(names[i]);
    simulateCmd->add_option("SCENARIO", simulate.scenario, scenarios)->required();
    simulateCmd->add_option("--out", simulate.outPath, "the log to write (default SCENARIO.las)");
    simulateCmd->add_option("--seed", simulateSeed, "random seed of the sensor errors and noise");
    simulateCmd->add_option("--rate", simulateRate, "sampling rate [Hz]")
        ->check(CLI::Range(0.5, 1000.0));

    apsida::cli::AllanCommandOptions allan;
    CLI::App* allanCmd = app.add_subcommand(
        "allan",
        "Allan deviation of a static record: tau_s,adev_degph rows, then "
        "angle_random_walk_degpsqrth, bias_instability_degph, dwell_s, position_sigma_degph "
        "(accelerometers: mg)");
    allanCmd->add_option("LOG", allan.logPath, "raw probe log of the probe standing still (LAS)")
        ->required();
    allanCmd->add_option("--curve", allan.curve, "GYRO (deg/h, default), ACCX, ACCY or ACCZ (mg)")
        ->check(CLI::IsMember({"GYRO", "ACCX", "ACCY", "ACCZ"}, CLI::ignore_case));
    allanCmd->add_option("--min-dwell", allan.minDwell, "shortest dwell to advise [s] (10)")
        ->check(CLI::PositiveNumber);
    allanCmd->add_option("--max-dwell", allan.maxDwell, "longest dwell to advise [s] (600)")
        ->check(CLI::PositiveNumber);
    allanCmd->add_option("--save-tool", allan.saveToolPath,
                         "write a tool model JSON with this record's ARW and bias instability "
                         "(Gauss-Markov sigma = B/0.62, tau = tau_A/1.9; GYRO only)");
    allanCmd->add_option("--name", allan.saveToolName,
                         "the name of the tool model --save-tool writes (default: the record's "
                         "file name without its extension)");
    std::string allanTool;
    allanCmd->add_option("--tool", allanTool, "the tool model --save-tool starts from");

    apsida::cli::PlanOptions plan;
    std::string planTool;
    CLI::App* planCmd = app.add_subcommand(
        "plan",
        "Survey programme for a planned well: stations, dwell, formula, predicted accuracy, rig "
        "time; exit 3 when no programme within the tool's limits meets the tolerances");
    planCmd
        ->add_option("PLAN", plan.planPath, "planned path CSV: MD [m], inclination, azimuth [deg]")
        ->required();
    planCmd->add_option("--latitude", plan.latitudeDeg, "wellhead latitude [deg]")
        ->required()
        ->check(CLI::Range(-89.999, 89.999));
    planCmd->add_option("--tool", planTool, "tool model JSON (data sheet and operational limits)");
    planCmd
        ->add_option("--tolerance-h", plan.toleranceHorizontal,
                     "95 % horizontal semi-major axis at TD [m]")
        ->check(CLI::PositiveNumber);
    planCmd->add_option("--tolerance-tvd", plan.toleranceVertical, "95 % TVD half-width at TD [m]")
        ->check(CLI::PositiveNumber);
    planCmd
        ->add_option("--tolerance-azimuth", plan.toleranceAzimuthDeg,
                     "every station's predicted 1-sigma azimuth [deg] (stations solved as vertical "
                     "have none)")
        ->check(CLI::PositiveNumber);
    planCmd->add_option("--mode", plan.mode, "point (default) or continuous")
        ->check(CLI::IsMember({"point", "continuous"}));
    planCmd
        ->add_option("--spacing", plan.spacing,
                     "point survey: stations every M metres (default: the fewest that meet)")
        ->check(CLI::PositiveNumber);
    planCmd
        ->add_option("--positions", plan.positions,
                     "frame positions per station, 4 to 11: K - 1 angles 360/(K - 1) degrees "
                     "apart and the return to the first (default: the planner's choice of 5 to 9 "
                     "with the dwell, by the tool's Allan parameters)")
        ->check(CLI::Range(4, apsida::core::maximumPositions({})));
    planCmd->add_option("--out", plan.outDir,
                        "folder for programme.csv and predicted-accuracy.csv");
    planCmd->add_option("--report", plan.reportPath, "write the one-page programme (PDF)");
    planCmd->add_option("--lang", plan.language, "language of the PDF: en or ru")
        ->check(CLI::IsMember({"en", "ru"}));

    std::string summaryDir, summaryOut;
    CLI::App* summaryCmd = app.add_subcommand(
        "summary",
        "every result.json below DIR as one CSV row per run (well, stations, QC and "
        "warning counts, accuracy at TD)");
    summaryCmd->add_option("DIR", summaryDir, "folder of the runs' output folders")->required();
    summaryCmd->add_option("--out", summaryOut, "write the CSV here (default: standard output)");

    // CLI11 reports a mistyped command as "a subcommand is required": name the word instead.
    const auto known = [&app](const std::string& name) {
        for (const CLI::App* sub : app.get_subcommands({})) {
            if (sub->get_name() == name)
                return true;
        }
        return false;
    };
    if (argc > 1 && argv[1][0] != '-' && !known(argv[1])) {
        std::cerr << "apsida-cli: unknown command '" << argv[1] << "' (try --help)\n";
        return kExitBadInput;
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion&) {
        std::cout << "apsida-cli " << apsida::kVersion << '\n';
        return 0;
    } catch (const CLI::ParseError& e) {
        std::cerr << "apsida-cli: " << e.what() << '\n';
        return kExitBadInput;
    }

    try {
        if (bench->parsed()) {
            const auto estimator = apsida::core::rateEstimatorFromString(benchEstimator);
            return apsida::cli::runBench(benchTable, *estimator, std::cout, std::cerr);
        }
        if (processCmd->parsed()) {
            process.settings.estimator = *apsida::core::rateEstimatorFromString(processEstimator);
            process.settings.formula = *apsida::core::formulaPolicyFromString(processFormula);
            process.settings.latitudeDeg = processLatitude;
            if (!processTieOn.empty())
                process.settings.tieOn = apsida::cli::parseTieOn(processTieOn);
            if (!processTool.empty())
                process.settings.tool = apsida::io::readToolModel(processTool);
            for (const std::string& name : processExports) {
                const auto format = apsida::run::exportFormatFromString(name);
                if (!format)
                    throw apsida::io::InputError("--export", "'" + name + "' is not a format");
                process.outputs.exports.push_back(*format);
            }
            process.outputs.csvLocale = processCsvLocale == "comma" ? apsida::io::CsvLocale::Comma
                                                                    : apsida::io::CsvLocale::Point;
            return apsida::cli::runProcess(process, std::cout, std::cerr);
        }
        if (simulateCmd->parsed()) {
            simulate.seed = simulateSeed;
            simulate.sampleRate = simulateRate;
            return apsida::cli::runSimulate(simulate, std::cout, std::cerr);
        }
        if (allanCmd->parsed()) {
            if (!allanTool.empty())
                allan.base = apsida::io::readToolModel(allanTool);
            return apsida::cli::runAllan(allan, std::cout, std::cerr);
        }
        if (summaryCmd->parsed())
            return apsida::cli::runSummary(summaryDir, summaryOut, std::cout, std::cerr);
        if (uncertaintyCmd->parsed()) {
            if (!uncertaintyTool.empty())
                uncertainty.tool = apsida::io::readToolModel(uncertaintyTool);
            return apsida::cli::runUncertainty(uncertainty, std::cout, std::cerr);
        }
        if (planCmd->parsed()) {
            if (!planTool.empty())
                plan.tool = apsida::io::readToolModel(planTool);
            return apsida::cli::runPlan(plan, std::cout, std::cerr);
        }
        if (trajectoryCmd->parsed()) {
            std::optional<apsida::core::TieOn> tie;
            if (!trajectoryTieOn.empty())
                tie = apsida::cli::parseTieOn(trajectoryTieOn);
            return apsida::cli::runTrajectory(surveyPath, trajectoryOut, tie, std::cout, std::cerr);
        }
    } catch (const apsida::io::InputError& e) {
        std::cerr << e.what() << '\n';
        return kExitBadInput;
    } catch (const std::exception& e) {
        std::cerr << "apsida-cli: " << e.what() << '\n';
        return kExitFailure;
    }
    return kExitFailure;
}
