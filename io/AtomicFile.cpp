#include "AtomicFile.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace apsida::io {

namespace fs = std::filesystem;

void AtomicFileSet::add(const std::string& path, std::string_view content) {
    auto file = std::make_unique<AtomicFileWriter>(path);
    file->write(content);
    file->finish();
    files_.push_back(std::move(file));
}

void AtomicFileSet::commit() {
    // Each target's old file (if any) is moved aside before the new one is renamed over it, so
    // that a rename failing half-way puts every target back as it was: all land or none.
    struct Landed {
        std::string target;
        std::string backup;  // the old file, moved aside; empty when there was none
    };
    std::vector<Landed> landed;
    const auto rollBack = [&landed] {
        for (auto it = landed.rbegin(); it != landed.rend(); ++it) {
            std::error_code ec;
            if (it->backup.empty())
                fs::remove(it->target, ec);
            else
                fs::rename(it->backup, it->target, ec);
        }
    };
    for (auto& file : files_) {
        Landed l{file->path(), {}};
        std::error_code ec;
        if (fs::is_regular_file(l.target, ec)) {
            l.backup = file->temporaryPath() + ".old";
            fs::rename(l.target, l.backup, ec);
            if (ec) {
                rollBack();
                files_.clear();
                throw std::runtime_error(l.target + ": cannot write: " + ec.message());
            }
        }
        try {
            file->commit();
        } catch (...) {
            if (!l.backup.empty())
                fs::rename(l.backup, l.target, ec);
            rollBack();
            files_.clear();
            throw;
        }
        landed.push_back(std::move(l));
    }
    for (const Landed& l : landed) {
        std::error_code ec;
        if (!l.backup.empty())
            fs::remove(l.backup, ec);
    }
    files_.clear();
}

void writeFileAtomically(const std::string& path, std::string_view content) {
    AtomicFileWriter file(path);
    file.write(content);
    file.commit();
}

}  // namespace apsida::io
