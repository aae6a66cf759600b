#pragma once
// Output files appear whole or not at all: written under a temporary name in the same folder,
// flushed, then renamed over the final name (rename is atomic on POSIX file systems).
#include <filesystem>
#include <functional>
#include <string>

namespace fibresph::io {

// Calls write(temporary_path), then renames it to path; removes the temporary on failure.
void write_atomically(const std::filesystem::path& path, const std::function<void(const std::filesystem::path&)>& write);

// Writes text to path atomically.
void write_text_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace fibresph::io
