#include "shadowbench/scene/json_file.h"

#include "shadowbench/scene/diagnostics.h"

#include <fstream>
#include <sstream>

namespace sb {

nlohmann::ordered_json readJsonObjectFile(const std::filesystem::path& path, const char* what) {
  const std::string file = path.string();
  std::ifstream in(path);
  if (!in) throw InputError(file, "", "no such file, or it cannot be read");
  std::stringstream ss;
  ss << in.rdbuf();
  nlohmann::ordered_json j;
  try {
    j = nlohmann::ordered_json::parse(ss.str());
  } catch (const nlohmann::ordered_json::exception& e) {
    throw InputError(file, "", std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object()) throw InputError(file, "", std::string("expected ") + what + " object");
  return j;
}

}  // namespace sb
