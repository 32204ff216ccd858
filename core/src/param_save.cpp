#include "pbs/core/param_save.h"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <system_error>

#include "pbs/core/error.h"
#include "pbs/core/json.h"
#include "pbs/core/text_file.h"
#include "pbs/core/tree_edit.h"

namespace pbs {

namespace fs = std::filesystem;

namespace {

const char* KindOf(const Json& j) {
  if (j.is_array()) return "an array";
  if (j.is_string()) return "a string";
  if (j.is_number()) return "a number";
  if (j.is_boolean()) return "a boolean";
  if (j.is_null()) return "null";
  return "an object";
}

// "TARGET: POINTER: cannot save the parameters: expected an object, got an array".
void NotAnObject(const std::string& target, const std::string& pointer, const Json& j) {
  throw Error(target + ": " + (pointer.empty() ? "the top level" : pointer) +
              ": cannot save the parameters: expected an object, got " + KindOf(j));
}

}  // namespace

std::string DefaultParamsSavePath(const std::string& config_file) {
  if (!config_file.empty() && !IsShippedFile(config_file)) return config_file;
  const std::string name =
      config_file.empty() ? "strategy.json" : fs::path(config_file).filename().string();
  return (fs::path(UserConfigFolder()) / "config" / name).string();
}

ParamsSaveResult SaveMapParams(const std::string& target, const std::string& map,
                               const std::vector<SavedParam>& values) {
  ParamsSaveResult r;
  r.path = target;
  std::error_code ec;
  const bool exists = fs::exists(target, ec);
  if (exists && IsShippedFile(target))
    throw Error(target +
                ": cannot save the parameters: it is a shipped file (save to the user's "
                "own config, DefaultParamsSavePath)");
  Json doc = Json::object();
  std::string old_text;
  if (exists) {
    old_text = ReadTextFile(target);  // throws naming the file
    doc = LoadJsonFile(target);       // "TARGET:LINE:COL: ..." for a file that is not JSON
    if (!doc.is_object()) NotAnObject(target, "", doc);
  }
  Json& plugins = doc["plugins"];
  if (plugins.is_null()) plugins = Json::object();
  if (!plugins.is_object()) NotAnObject(target, "/plugins", plugins);
  Json& entry = plugins[map];
  if (entry.is_null()) entry = Json::object();
  if (!entry.is_object()) NotAnObject(target, "/plugins/" + map, entry);
  for (const SavedParam& p : values) {
    switch (p.kind) {
      case SavedParam::Kind::kBoolean:
        entry[p.name] = p.value != 0;
        break;
      case SavedParam::Kind::kInteger:
        entry[p.name] = static_cast<std::int64_t>(std::llround(p.value));
        break;
      case SavedParam::Kind::kNumber:
        entry[p.name] = p.value;
        break;
    }
  }
  try {
    const fs::path folder = fs::path(target).parent_path();
    if (!folder.empty()) fs::create_directories(folder, ec);
    if (ec) throw Error(folder.string() + ": cannot create the folder: " + ec.message());
    if (exists) {
      r.backup = target + ".bak";
      WriteTextFileAtomically(r.backup, old_text);
    }
    WriteTextFileAtomically(target, doc.dump(2) + "\n");
  } catch (const Error& e) {
    throw Error(target + ": cannot save the parameters: " + e.what());
  }
  return r;
}

}  // namespace pbs
