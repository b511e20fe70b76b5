#include "FileBytes.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "InputError.h"

namespace apsida::io {

std::string readFileBytes(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        throw InputError(path, "is a directory, not a file");
    }
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError(path, "cannot open the file");
    std::ostringstream bytes;
    bytes << in.rdbuf();
    if (in.bad())
        throw InputError(path, "cannot read the file");
    return bytes.str();
}

}  // namespace apsida::io
