#include "InputError.h"

namespace apsida::io {

namespace {
std::string compose(const std::string& file, std::size_t line, const std::string& what) {
    return line > 0 ? file + ":" + std::to_string(line) + ": " + what : file + ": " + what;
}
}  // namespace

InputError::InputError(std::string file, std::size_t line, const std::string& what)
    : std::runtime_error(compose(file, line, what)), file_(std::move(file)), line_(line) {}

}  // namespace apsida::io
