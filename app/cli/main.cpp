// apsida-cli: the batch face of the core (shared/spec/cli.md). Exit codes: 0 success, 2 bad input
// or usage (one line on stderr), 1 any other failure.

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <string>

#include "BenchCommand.h"
#include "app/Version.h"
#include "core/RateSolver.h"
#include "io/InputError.h"

namespace {
constexpr int kExitBadInput = 2;
constexpr int kExitFailure = 1;
}  // namespace

int main(int argc, char** argv) {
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
    } catch (const apsida::io::InputError& e) {
        std::cerr << e.what() << '\n';
        return kExitBadInput;
    } catch (const std::exception& e) {
        std::cerr << "apsida-cli: " << e.what() << '\n';
        return kExitFailure;
    }
    return kExitFailure;
}
