#pragma once
// Checks of an OpenEXR file made before OpenEXR opens it, for what OpenEXR 3.1 would allocate on the
// file's word alone (docs/reliability.md).
#include <filesystem>

namespace sb {

// Throws InputError (file, "header", message) when an attribute of a header claims more bytes than
// the file has left: OpenEXR allocates an attribute of an unknown type at its declared size, up to
// 2 GiB, before it finds the file too short.
void checkExrHeader(const std::filesystem::path& file);

}  // namespace sb
