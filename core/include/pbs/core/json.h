// Strict JSON reading for every file PBS loads (manifests, configs, trees, situations, network
// presets, a log's header and decision records, RefBox messages). Errors name the file, the line
// and column where the parser knows them, the JSON pointer and what was expected, with a
// near-miss suggestion for unknown keys. Parsing is bounded (depth, values, file size) and
// refuses duplicate keys and numbers beyond a double, so hostile input is an error, not a crash.
// Not for writing JSON: use nlohmann's dump() directly.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <iosfwd>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace pbs {

/// Key order is kept so files written back (tuned weights) read as they were written.
using Json = nlohmann::ordered_json;

/// What a document read from outside may hold. nlohmann::json copies, compares and prints
/// recursively, so a deeper document would exhaust the stack; more values would exhaust memory.
struct JsonLimits {
  int max_depth = 128;                ///< arrays and objects inside each other
  std::size_t max_values = 1u << 22;  ///< values of every kind in the document
};

/// The most a JSON file (config, tree, manifest, situation, ...) may weigh when read.
inline constexpr std::size_t kMaxJsonFileBytes = 16u << 20;

/// Why a text was refused, and where.
struct JsonParseError {
  enum class Kind : std::uint8_t { kSyntax, kNumber, kDepth, kDuplicateKey, kTooLarge };
  Kind kind = Kind::kSyntax;
  std::size_t byte = 0;  ///< 0-based offset of the problem (unknown for kDuplicateKey: 0)
  std::size_t line = 1, column = 1;
  std::string pointer;  ///< JSON pointer of a duplicate key ("" otherwise)
  std::string message;  ///< "duplicate key 'x'", "syntax error ...", without the place
  /// The one line PBS prints: "FILE:LINE:COL: not valid JSON: WHY" (the place), or for a
  /// duplicate key "FILE: POINTER: duplicate key 'x' ...".
  std::string Describe(const std::string& file) const;
};

/// Parses `text` strictly: RFC 8259 JSON, every key once per object, numbers a double can hold,
/// within `limits`. Returns false (and fills `error` when given) instead of throwing.
bool TryParseJson(std::string_view text, Json& out, JsonParseError* error = nullptr,
                  const JsonLimits& limits = {});
/// The same into nlohmann::json (keys sorted), for comparing documents.
bool TryParseJson(std::string_view text, nlohmann::json& out, JsonParseError* error = nullptr,
                  const JsonLimits& limits = {});

/// Parses `text` strictly (TryParseJson); throws pbs::Error with JsonParseError::Describe(file):
/// "FILE:LINE:COL: not valid JSON: WHY".
Json ParseJson(std::string_view text, const std::string& file, const JsonLimits& limits = {});
/// Reads and parses a file; a missing file is "FILE: cannot open: REASON".
Json LoadJsonFile(const std::string& path);
/// Whole contents of a file, or throws pbs::Error naming it: it cannot be opened, it is a
/// folder, or it holds more than `max_bytes` (what is read is bounded, so /dev/zero is refused).
std::string ReadTextFile(const std::string& path, std::size_t max_bytes = kMaxJsonFileBytes);
/// Everything `in` holds up to `max_bytes`; more is an error naming `name`.
std::string ReadStream(std::istream& in, const std::string& name,
                       std::size_t max_bytes = kMaxJsonFileBytes);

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
