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

// "TARGET: POINTER: cannot save the parameters: expected an object, got array".
[[noreturn]] void NotAnObject(const std::string& target, const std::string& pointer,
                              const Json& j) {
  JsonFail(target, pointer,
           "cannot save the parameters: expected an object, got " + JsonTypeName(j));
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
  if (IsShippedFile(target))  // whether or not the file is there yet
    throw Error(target +
                ": cannot save the parameters: it is a shipped file (save to the user's "
                "own config, DefaultParamsSavePath)");
  std::error_code ec;
  // A link is followed: the file it names is the one written, and the link stays.
  std::string file = target;
  if (fs::is_symlink(fs::symlink_status(target, ec))) {
    file = fs::weakly_canonical(target, ec).string();
    if (ec) throw Error(target + ": cannot save the parameters: " + ec.message());
  }
  ec.clear();
  const bool exists = fs::exists(file, ec);
  Json doc = Json::object();
  std::string old_text;
  if (exists) {
    old_text = ReadTextFile(file);    // throws naming the file
    doc = ParseJson(old_text, file);  // "FILE:LINE:COL: ..." for a file that is not JSON
    if (!doc.is_object()) NotAnObject(target, "", doc);
  }
  Json& plugins = doc["plugins"];
  if (plugins.is_null()) plugins = Json::object();
  if (!plugins.is_object()) NotAnObject(target, "/plugins", plugins);
  const std::string pointer = JoinPointer("/plugins", map);
  Json& entry = plugins[map];
  if (entry.is_null()) entry = Json::object();
  if (!entry.is_object()) NotAnObject(target, pointer, entry);
  for (const SavedParam& p : values) {
    const bool whole = p.kind != SavedParam::Kind::kNumber;
    if (!std::isfinite(p.value) || (whole && std::abs(p.value) > 9.0e15))
      JsonFail(target, JoinPointer(pointer, p.name),
               "cannot save the parameters: " + FormatNumber(p.value) + " is not " +
                   (whole ? "a whole number a config can hold" : "a finite number"));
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
  // The old file goes to a new .bak beside the one there may be; only once the file itself is
  // written does it replace that .bak. A save that fails leaves both files as they were.
  const std::string bak = file + ".bak", bak_new = file + ".bak.new";
  try {
    const fs::path folder = fs::path(file).parent_path();
    if (!folder.empty()) fs::create_directories(folder, ec);
    if (ec) throw Error(folder.string() + ": cannot create the folder: " + ec.message());
    if (exists) WriteTextFileAtomically(bak_new, old_text);
    try {
      WriteTextFileAtomically(file, doc.dump(2) + "\n");
    } catch (const Error&) {
      fs::remove(bak_new, ec);
      throw;
    }
  } catch (const Error& e) {
    throw Error(target + ": cannot save the parameters: " + e.what());
  }
  if (exists) {
    fs::rename(bak_new, bak, ec);
    if (ec)
      throw Error(target + ": saved the parameters, but the old file could not be kept as " + bak +
                  ": " + ec.message() + " (it is " + bak_new + ")");
    r.backup = bak;
  }
  return r;
}

}  // namespace pbs
