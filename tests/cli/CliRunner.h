#pragma once
// Runs apsida-cli as a child process (posix_spawn), its standard output and error redirected to
// temporary files, and returns what it printed and how it ended.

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

/// Splits text into lines at '\n' (a final newline ends the last line, it does not start one).
std::vector<std::string> splitLines(const std::string& text);

/// Splits one CSV line at commas (the CLI writes no quoted fields).
std::vector<std::string> splitFields(const std::string& line);

}  // namespace apsida::cli::test
