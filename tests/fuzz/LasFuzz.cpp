// libFuzzer target: any bytes through the raw-log reader, on both LAS paths — parseRawLog on the
// bytes (the whole-file parser) and readLasChunked on a file of them with small pieces (the
// streaming parser). InputError is the expected answer to bad bytes; any other exception, a
// crash or a sanitizer report is a bug. Where the two paths must agree (ASCII without commas,
// the cases where the streaming reader decides nothing from its first piece alone), they must
// agree on accepting the file and on its rows. See docs/FUZZING.md.

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>

#include "io/InputError.h"
#include "io/LasReader.h"
#include "io/RawLogReader.h"

namespace {

std::string tempPath() {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir != nullptr ? dir : "/tmp") + "/apsida-las-fuzz-" +
           std::to_string(::getpid()) + ".las";
}

bool plainAscii(std::string_view bytes) {
    for (char c : bytes) {
        const auto u = static_cast<unsigned char>(c);
        if (u == 0 || u >= 0x80 || c == ',')
            return false;
    }
    return true;
}

bool sameValues(const apsida::io::LasFile& a, const apsida::io::LasFile& b) {
    if (a.curves.size() != b.curves.size())
        return false;
    for (std::size_t k = 0; k < a.curves.size(); ++k) {
        const auto& x = a.curves[k].values;
        const auto& y = b.curves[k].values;
        if (x.size() != y.size())
            return false;
        for (std::size_t i = 0; i < x.size(); ++i) {
            if (!(x[i] == y[i] || (std::isnan(x[i]) && std::isnan(y[i]))))
                return false;
        }
    }
    return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    try {
        (void)apsida::io::parseRawLog(bytes, "fuzz.las");
    } catch (const apsida::io::InputError&) {
    }

    // The streaming path, pieces of 1..64 bytes chosen by the input itself.
    static const std::string path = tempPath();
    if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
        std::fwrite(data, 1, size, f);
        std::fclose(f);
    }
    const std::size_t chunk = size == 0 ? 1 : 1 + data[size - 1] % 64;
    std::optional<apsida::io::LasFile> whole;
    std::optional<apsida::io::LasFile> streamed;
    try {
        whole = apsida::io::parseLas(bytes, path);
    } catch (const apsida::io::InputError&) {
    }
    try {
        streamed = apsida::io::readLasChunked(path, {}, chunk, chunk);
    } catch (const apsida::io::InputError&) {
    }
    if (plainAscii(bytes)) {
        if (whole.has_value() != streamed.has_value()) {
            std::fprintf(
                stderr, "whole-file and streamed reads disagree: %s\n",
                whole ? "only the whole-file read succeeded" : "only the streamed read succeeded");
            std::abort();
        }
        if (whole && !sameValues(*whole, *streamed)) {
            std::fprintf(stderr, "whole-file and streamed reads give different values\n");
            std::abort();
        }
    }
    return 0;
}
