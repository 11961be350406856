#pragma once
// Reading a whole JSON file, or an InputError naming it: missing, unreadable, not JSON, or not an
// object at the top. `what` names the expected object in the message ("a report", "a baseline").
#include <nlohmann/json.hpp>

#include <filesystem>

namespace sb {

nlohmann::ordered_json readJsonObjectFile(const std::filesystem::path& file, const char* what);

}  // namespace sb
