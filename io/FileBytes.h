#pragma once
// The whole of a file as bytes, for every reader: one place that says why a file cannot be read.

#include <string>

namespace apsida::io {

/// Throws InputError "FILE: what" when path is a directory, cannot be opened or cannot be read.
std::string readFileBytes(const std::string& path);

}  // namespace apsida::io
