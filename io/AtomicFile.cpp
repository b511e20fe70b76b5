#include "AtomicFile.h"

namespace apsida::io {

void AtomicFileSet::add(const std::string& path, std::string_view content) {
    auto file = std::make_unique<AtomicFileWriter>(path);
    file->write(content);
    file->finish();
    files_.push_back(std::move(file));
}

void AtomicFileSet::commit() {
    for (auto& file : files_)
        file->commit();
    files_.clear();
}

void writeFileAtomically(const std::string& path, std::string_view content) {
    AtomicFileWriter file(path);
    file.write(content);
    file.commit();
}

}  // namespace apsida::io
