#include "InputError.h"

namespace apsida::io {

namespace {
std::string compose(const std::string& file, std::size_t line, const std::string& what) {
    return line > 0 ? file + ":" + std::to_string(line) + ": " + what : file + ": " + what;
}
}  // namespace

InputError::InputError(std::string file, std::size_t line, const std::string& what)
    : std::runtime_error(compose(file, line, what)), file_(std::move(file)), line_(line) {}

std::size_t lineOfByte(const std::string& text, std::size_t byte) {
    std::size_t line = 1;
    for (std::size_t i = 0; i < byte && i < text.size(); ++i)
        line += text[i] == '\n' ? 1 : 0;
    return line;
}

std::size_t lineOfJsonKey(const std::string& text, const std::string& key) {
    const auto at = text.find("\"" + key + "\"");
    return at == std::string::npos ? 0 : lineOfByte(text, at);
}

}  // namespace apsida::io
