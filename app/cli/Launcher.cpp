// apsida-cli's program file: a launcher that links neither Qt nor any library of ours (issue 17:
// `apsida-cli --version` ≤ 10 ms of CPU, below the cost of mapping Qt6Core alone). It answers
// `--version` itself; everything else is the command line of the module libapsida_cli.so
// (app/cli/main.cpp, entry apsida_cli_main), loaded with its Qt Core from lib/apsida beside the
// program (../lib/apsida from bin/) or, in the build tree, from where the build put it. The module
// loads the passport module (libapsida_passport.so) in turn when a passport is asked for.
// The same process runs the command: exit codes, standard streams and signals are the module's.

#include <dlfcn.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "run/Version.h"

namespace {

using Entry = int (*)(int, char**);

constexpr const char* kModule = "libapsida_cli.so";
constexpr int kExitFailure = 1;  // cli.md: any failure other than bad input or usage

/// The directory of the running program file (/proc/self/exe: symlinks resolved); empty if unknown.
/// (run/PassportModule.cpp has its twin; the launcher links no library of ours, so it keeps its
/// own.)
std::string programDirectory() {
    std::vector<char> buffer(4096);
    const ssize_t n = ::readlink("/proc/self/exe", buffer.data(), buffer.size() - 1);
    if (n <= 0)
        return {};
    const std::string path(buffer.data(), static_cast<std::size_t>(n));
    const std::size_t slash = path.rfind('/');
    return slash == std::string::npos ? std::string() : path.substr(0, slash);
}

/// Where the module is looked for, in order: $APSIDA_CLI_MODULE alone when it is set (a test, a
/// relocated install); else the installed layout (bin/../lib/apsida), then the build tree's.
std::vector<std::string> moduleCandidates() {
    if (const char* env = std::getenv("APSIDA_CLI_MODULE"); env != nullptr && *env != '\0')
        return {env};
    std::vector<std::string> out;
    if (const std::string dir = programDirectory(); !dir.empty())
        out.push_back(dir + "/../lib/apsida/" + kModule);
#ifdef APSIDA_CLI_MODULE_BUILD_PATH
    out.emplace_back(APSIDA_CLI_MODULE_BUILD_PATH);
#endif
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc == 2 && std::strcmp(argv[1], "--version") == 0) {
        std::printf("apsida-cli %s\n", apsida::kVersion);
        return std::fflush(stdout) == 0 ? 0 : kExitFailure;
    }
    std::string errors;
    for (const std::string& path : moduleCandidates()) {
        if (::access(path.c_str(), F_OK) != 0)
            continue;
        void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (handle == nullptr) {
            errors += (errors.empty() ? "" : "; ") + std::string(::dlerror());
            continue;
        }
        const auto entry = reinterpret_cast<Entry>(::dlsym(handle, "apsida_cli_main"));
        if (entry == nullptr) {
            errors += (errors.empty() ? "" : "; ") + path + ": no apsida_cli_main";
            continue;
        }
        return entry(argc, argv);
    }
    // Before Qt is loaded there is no translation: an installation fault, worded in English.
    std::fprintf(stderr, "apsida-cli: the program module %s was not found or did not load%s\n",
                 kModule, errors.empty() ? "" : (" (" + errors + ")").c_str());
    return kExitFailure;
}
