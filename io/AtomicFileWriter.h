#pragma once
// Writing a file all or nothing: the bytes go to a temporary file in the same directory, which is
// flushed to disk and renamed over the target only by commit(). On any failure, and when the
// writer is destroyed without commit(), the temporary file is removed: a reader of the target
// sees the old file or the whole new one, never half of it.

#include <string>
#include <string_view>

namespace apsida::io {

class AtomicFileWriter {
  public:
    /// Creates the temporary file; throws std::runtime_error "PATH: cannot write: why".
    explicit AtomicFileWriter(std::string path);
    ~AtomicFileWriter();
    AtomicFileWriter(const AtomicFileWriter&) = delete;
    AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

    /// Appends bytes (buffered); throws std::runtime_error on a write error.
    void write(std::string_view bytes);
    /// Flushes, syncs and closes the temporary file without renaming it; throws on failure.
    /// A set of files is finished one by one and then committed, so that all land or none.
    void finish();
    /// Finishes (if not yet) and renames the temporary file to the path; throws on failure.
    void commit();

    [[nodiscard]] const std::string& path() const { return path_; }
    [[nodiscard]] const std::string& temporaryPath() const { return tempPath_; }

  private:
    void flushBuffer();
    [[noreturn]] void fail(const std::string& what);
    void discard() noexcept;

    std::string path_;
    std::string tempPath_;
    std::string buffer_;
    int fd_ = -1;
    bool finished_ = false;
    bool committed_ = false;
};

}  // namespace apsida::io
