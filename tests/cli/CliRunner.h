#pragma once
// Runs apsida-cli as a child process (posix_spawn), its standard output and error redirected to
// temporary files, and returns what it printed and how it ended.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace apsida::cli::test {

struct CliRun {
    int exitCode = -1;    ///< the exit status; 128 + signal when killed by one
    bool exited = false;  ///< ended by exit(), not by a signal or the timeout
    bool timedOut = false;
    std::string out;  ///< standard output
    std::string err;  ///< standard error
};

/// Runs APSIDA_CLI with args (stdin from /dev/null) and waits at most timeoutSeconds.
CliRun runCli(const std::vector<std::string>& args, int timeoutSeconds = 60);

/// runCli with the dynamic loader's trace of what it maps (LD_DEBUG=files) on standard error.
CliRun tracedRun(const std::vector<std::string>& args);

/// A fresh, empty path in the temp directory: "apsida-<prefix>-<name>-<pid>" (not created).
std::filesystem::path scratchPath(const std::string& prefix, const std::string& name);

/// Splits text into lines at '\n' (a final newline ends the last line, it does not start one).
std::vector<std::string> splitLines(const std::string& text);

/// Splits one CSV line at commas; fields in double quotes may hold commas and doubled quotes.
std::vector<std::string> splitFields(const std::string& line);

/// The rows of a CSV text (one header row; '#' lines skipped) as column → field maps; the key
/// "#fields" holds the row's number of fields.
std::vector<std::map<std::string, std::string>> readCsvRows(const std::string& text);

/// The whole file, or an empty string when it cannot be read.
std::string readText(const std::string& path);

}  // namespace apsida::cli::test
