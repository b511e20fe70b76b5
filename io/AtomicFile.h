#pragma once
// Writing files so that nothing is ever half-written: each file is written in full to a temporary
// file beside its target, flushed to disk, and renamed over the target only when every file of
// the set has been written. Whatever fails, the targets are either the old or the new files.

#include <string>
#include <string_view>
#include <vector>

namespace apsida::io {

class AtomicFileSet {
  public:
    AtomicFileSet() = default;
    AtomicFileSet(const AtomicFileSet&) = delete;
    AtomicFileSet& operator=(const AtomicFileSet&) = delete;
    /// Removes the temporary files of a set that was not committed.
    ~AtomicFileSet();

    /// Writes content to a temporary file beside path. Throws std::runtime_error naming the file.
    void add(const std::string& path, std::string_view content);
    /// Renames every temporary file over its target. Throws std::runtime_error on failure.
    void commit();

  private:
    struct Staged {
        std::string target;
        std::string temporary;
    };
    std::vector<Staged> staged_;
};

/// One file, written atomically as above.
void writeFileAtomically(const std::string& path, std::string_view content);

}  // namespace apsida::io
