// The user's files are never overwritten by the workbench's outputs. Every reader notes the
// files it reads (scene, OBJ, texture image, bench JSON); every writer asks before it opens a
// file for writing, and a path naming an input — compared as canonical paths, so "./s.json",
// "dir/../s.json" and a symbolic link to it are the same file — is refused with a UsageError
// (exit 2) before a byte is written.
#pragma once

#include <filesystem>
#include <fstream>

namespace cgw {

// Records `path` as an input of this process (thread-safe; a path that does not exist is
// ignored, since nothing can overwrite it).
void note_input_file(const std::filesystem::path& path);

// Throws UsageError when `output` is a file noted as an input.
void check_output_path(const std::filesystem::path& output);

// check_output_path, then the file opened for writing (the caller checks the stream).
std::ofstream open_output_file(const std::filesystem::path& output);

}  // namespace cgw
