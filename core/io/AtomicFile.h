#pragma once
// Writing user files so that a crash or a full disk never leaves a
// half-written file under the real name: data goes to a temporary sibling,
// is flushed, then renamed over the destination.

#include "util/Status.h"

#include <filesystem>
#include <string>
#include <vector>

namespace ib {

// Writes bytes to `path` atomically. On failure the previous file at `path`
// (if any) is untouched and the temporary file is removed.
Status writeFileAtomic(const std::filesystem::path &path, const std::vector<unsigned char> &bytes);
Status writeFileAtomic(const std::filesystem::path &path, const std::string &bytes);

// Reads a whole file; fails with a message naming the file.
Result<std::vector<unsigned char>> readFileBytes(const std::filesystem::path &path);

// Name of the temporary sibling used while writing `path`.
std::filesystem::path temporarySiblingFor(const std::filesystem::path &path);

} // namespace ib
