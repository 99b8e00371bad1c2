// A structural check of an OpenEXR file's headers before OpenImageIO reads them. OpenEXR 3.1
// (Debian 12) allocates whatever an attribute's size field claims: a corrupt 368-byte file made
// it allocate 1.8 GB (found by fuzz/obj_texture_fuzzer). Every attribute must fit in the bytes
// the file has, and the header must end before the file does.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace cgw {

// nullopt when the file is not OpenEXR (no magic number) or its headers are well formed;
// otherwise what is wrong, for an error message.
std::optional<std::string> openexr_header_problem(const std::filesystem::path& path);

}  // namespace cgw
