#pragma once
// Several files written together so that nothing is ever half-written (io/AtomicFileWriter.h for
// one): each is written whole to a temporary file beside its target and flushed to disk, and
// only when every one has been is each renamed over its target.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "AtomicFileWriter.h"

namespace apsida::io {

class AtomicFileSet {
  public:
    /// Writes content to a temporary file beside path and flushes it to disk. Throws
    /// std::runtime_error naming the file.
    void add(const std::string& path, std::string_view content);
    /// Renames every temporary file over its target; when one rename fails, every target already
    /// replaced gets its old file back (or is removed when it had none) before the error is
    /// thrown: the set lands whole or not at all. Throws std::runtime_error on failure.
    void commit();

  private:
    std::vector<std::unique_ptr<AtomicFileWriter>> files_;  // uncommitted ones discard on exit
};

/// One file, written atomically.
void writeFileAtomically(const std::string& path, std::string_view content);

}  // namespace apsida::io
