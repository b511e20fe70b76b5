#pragma once
// The one place that opens and reads an input file, for every reader: the LAS reader streams an
// InputFile, the others (CSV tables, project files, error-model JSON) take readFileBytes. A
// directory, a file that cannot be opened or one that cannot be read give the same message
// everywhere: "FILE: is a directory, not a file", "FILE: cannot open the file", "FILE: cannot read
// the file" (InputError).

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

namespace apsida::io {

/// A file open for reading (binary), closed with the object.
class InputFile {
  public:
    /// Throws InputError when path is a directory or cannot be opened.
    explicit InputFile(const std::string& path);

    /// Appends up to n bytes of the file to buffer; the number appended, fewer than n only at the
    /// end of the file. Throws InputError when the file cannot be read.
    std::size_t readInto(std::string& buffer, std::size_t n);

    /// The next read starts at offset [bytes from the file's start]. Throws InputError when the
    /// file cannot be positioned.
    void seek(std::uint64_t offset);

    /// The size of the file [bytes] when the file system tells it.
    [[nodiscard]] std::optional<std::uintmax_t> size() const;
    [[nodiscard]] const std::string& path() const { return path_; }

  private:
    struct Closer {
        void operator()(std::FILE* f) const { std::fclose(f); }
    };
    std::string path_;
    std::unique_ptr<std::FILE, Closer> file_;
};

/// The whole of the file as bytes (an InputFile read to its end).
std::string readFileBytes(const std::string& path);

}  // namespace apsida::io
