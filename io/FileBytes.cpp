#include "FileBytes.h"

#include <sys/types.h>

#include <filesystem>
#include <limits>
#include <system_error>

#include "InputError.h"

namespace apsida::io {

InputFile::InputFile(const std::string& path) : path_(path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw InputError(path, "is a directory, not a file");
    file_.reset(std::fopen(path.c_str(), "rb"));
    if (!file_)
        throw InputError(path, "cannot open the file");
}

std::size_t InputFile::readInto(std::string& buffer, std::size_t n) {
    const std::size_t old = buffer.size();
    buffer.resize(old + n);
    const std::size_t got = std::fread(buffer.data() + old, 1, n, file_.get());
    buffer.resize(old + got);
    if (got < n && std::ferror(file_.get()))
        throw InputError(path_, "cannot read the file");
    return got;
}

void InputFile::seek(std::uint64_t offset) {
    if (offset > static_cast<std::uint64_t>(std::numeric_limits<off_t>::max()) ||
        ::fseeko(file_.get(), static_cast<off_t>(offset), SEEK_SET) != 0)
        throw InputError(path_, "cannot read the file");
}

std::optional<std::uintmax_t> InputFile::size() const {
    std::error_code ec;
    const std::uintmax_t bytes = std::filesystem::file_size(path_, ec);
    if (ec)
        return std::nullopt;
    return bytes;
}

std::string readFileBytes(const std::string& path) {
    InputFile file(path);
    std::string bytes;
    if (const auto size = file.size())
        bytes.reserve(static_cast<std::size_t>(*size));
    constexpr std::size_t kChunk = std::size_t{1} << 16;
    while (file.readInto(bytes, kChunk) == kChunk) {
    }
    return bytes;
}

}  // namespace apsida::io
