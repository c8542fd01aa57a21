#pragma once
// The content hash the file watcher compares to decide whether a file really
// changed. Saving without an edit, `touch`, or a chmod produce file-system
// events but the same bytes; comparing hashes (not timestamps) is what keeps
// those from triggering a recompile.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace ps::live {

// 64-bit FNV-1a of the bytes. Not cryptographic: it only has to tell one
// version of a shader from the next, and FNV-1a has published test vectors,
// so the tests can pin it down. Shader files are kilobytes; speed is no issue.
std::uint64_t contentHash(std::string_view bytes);

// "fnv1a64:" and the 16 lowercase hex digits of contentHash: how an image's
// scene record and a preset write a file's hash.
std::string contentHashText(std::string_view bytes);
// contentHashText of a file's bytes; empty when it cannot be read.
std::string fileHashText(const std::filesystem::path& file);

}  // namespace ps::live
