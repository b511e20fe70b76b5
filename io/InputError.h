#pragma once
// Bad input: what is wrong, in which file and on which line. Its what() reads "FILE:LINE: what",
// or "FILE: what" where no line applies.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>

namespace apsida::io {

class InputError : public std::runtime_error {
  public:
    InputError(std::string file, std::size_t line, const std::string& what);
    InputError(std::string file, const std::string& what) : InputError(std::move(file), 0, what) {}

    [[nodiscard]] const std::string& file() const { return file_; }
    [[nodiscard]] std::size_t line() const { return line_; }  ///< 1-based; 0 where none applies

  private:
    std::string file_;
    std::size_t line_;
};

/// The 1-based line of a byte offset in a text (messages about a JSON file's value).
std::size_t lineOfByte(const std::string& text, std::size_t byte);
/// The line of the first occurrence of "key" (quoted) in a JSON text, else 0.
std::size_t lineOfJsonKey(const std::string& text, const std::string& key);

}  // namespace apsida::io
