#pragma once
// Reading and writing the files a run leaves behind. Readers throw an InputError naming the file;
// writers replace a file atomically (a temporary beside it, then a rename), so a reader, a crashed run
// or a concurrent shard never sees half a report, baseline or frame.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <string_view>

namespace sb {

// The whole JSON file, or an InputError: missing, unreadable, not JSON, or not an object at the top.
// `what` names the expected object in the message ("a report", "a baseline").
nlohmann::ordered_json readJsonObjectFile(const std::filesystem::path& file, const char* what);
// The same of a text already read (an upload), `name` naming it in the message.
nlohmann::ordered_json parseJsonObject(const std::string& text, const std::string& name, const char* what);

// Writes `text` to `file` atomically; throws std::runtime_error naming the file when it cannot.
void writeFileAtomically(const std::filesystem::path& file, std::string_view text);

// For writers that take a path (OpenEXR): `write` writes the temporary path it is given, which then
// replaces `file`. The temporary is removed if `write` throws.
void writeFileAtomically(const std::filesystem::path& file, const std::function<void(const std::filesystem::path&)>& write);

}  // namespace sb
