// Strict JSON reading for every file PBS loads (manifests, configs, trees, situations, network
// presets). Errors name the file, the line and column where the parser knows them, the JSON
// pointer and what was expected, with a near-miss suggestion for unknown keys.
// Not for writing JSON: use nlohmann's dump() directly.
#pragma once

#include <nlohmann/json.hpp>

#include <set>
#include <string>
#include <vector>

namespace pbs {

/// Key order is kept so files written back (tuned weights) read as they were written.
using Json = nlohmann::ordered_json;

/// Parses `text`; on a syntax error throws pbs::Error "FILE:LINE:COL: not valid JSON: WHY".
Json ParseJson(const std::string& text, const std::string& file);
/// Reads and parses a file; a missing file is "FILE: cannot open: REASON".
Json LoadJsonFile(const std::string& path);
/// Whole contents of a file, or throws pbs::Error naming it.
std::string ReadTextFile(const std::string& path);

/// "object", "array", "string", "number", "boolean" or "null".
std::string JsonTypeName(const Json& value);
/// Appends a key to a JSON pointer, escaping '~' and '/'.
std::string JoinPointer(const std::string& pointer, const std::string& key);
/// Appends an array index to a JSON pointer.
std::string JoinPointer(const std::string& pointer, std::size_t index);
/// Throws pbs::Error "FILE: POINTER: MESSAGE" (the pointer is "/" for the document itself).
[[noreturn]] void JsonFail(const std::string& file, const std::string& pointer,
                           const std::string& message);

/// Reads one JSON object strictly: every key read is marked, Finish() refuses the rest.
///
/// @code
///   JsonObject o(json, "plugin.json", "");
///   std::string name = o.String("name");
///   double r = o.Number("radius_m", 3.0, 0.0, 20.0);
///   o.Finish();  // "plugin.json: /radus_m: unknown key 'radus_m' (did you mean 'radius_m'?) ..."
/// @endcode
class JsonObject {
 public:
  JsonObject(const Json& value, std::string file, std::string pointer);

  bool Has(const std::string& key) const;
  /// The value of a key, or null when absent (and marks it read).
  const Json* Find(const std::string& key) const;
  /// The value of a required key.
  const Json& Get(const std::string& key) const;

  double Number(const std::string& key) const;
  double Number(const std::string& key, double fallback) const;
  double Number(const std::string& key, double fallback, double min, double max) const;
  int Integer(const std::string& key, int fallback, int min, int max) const;
  int Integer(const std::string& key) const;
  bool Bool(const std::string& key, bool fallback) const;
  std::string String(const std::string& key) const;
  std::string String(const std::string& key, const std::string& fallback) const;
  /// The nested object at `key` (required).
  JsonObject Object(const std::string& key) const;
  /// Marks keys as read without reading them.
  void Allow(const std::string& key) const { used_.insert(key); }

  /// Throws on the first key never read, with a suggestion and the keys expected.
  void Finish() const;
  /// Keys this object has, in file order.
  std::vector<std::string> Keys() const;

  std::string PointerTo(const std::string& key) const { return JoinPointer(pointer_, key); }
  [[noreturn]] void Fail(const std::string& key, const std::string& message) const;
  const std::string& file() const { return file_; }
  const std::string& pointer() const { return pointer_; }
  const Json& json() const { return *value_; }

 private:
  double CheckedNumber(const std::string& key, const Json& v) const;

  const Json* value_;
  std::string file_;
  std::string pointer_;
  mutable std::set<std::string> used_;
  mutable std::vector<std::string> known_;  // every key asked for, for suggestions
};

/// Checks that `value` is a number (not a boolean) and returns it; fails with "expected a number".
double ExpectNumber(const Json& value, const std::string& file, const std::string& pointer);
/// Formats a number as a person writes it: 5, 0.25, 1e-06.
std::string FormatNumber(double value);

}  // namespace pbs
