#include "pbs/core/json.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <type_traits>

#include "pbs/core/error.h"
#include "pbs/core/text_file.h"

namespace pbs {

namespace {

// Builds the document from nlohmann's SAX events (the parser itself is iterative), refusing
// what the DOM parser would take silently: a key twice in one object (the last would win), and
// nesting or sizes beyond the limits.
template <class J>
class StrictBuilder {
 public:
  using number_integer_t = typename J::number_integer_t;
  using number_unsigned_t = typename J::number_unsigned_t;
  using number_float_t = typename J::number_float_t;
  using string_t = typename J::string_t;
  using binary_t = typename J::binary_t;

  StrictBuilder(J& root, const JsonLimits& limits) : root_(root), limits_(limits) {}

  bool null() { return Put(J(nullptr)) != nullptr; }
  bool boolean(bool v) { return Put(J(v)) != nullptr; }
  bool number_integer(number_integer_t v) { return Put(J(v)) != nullptr; }
  bool number_unsigned(number_unsigned_t v) { return Put(J(v)) != nullptr; }
  bool number_float(number_float_t v, const string_t&) { return Put(J(v)) != nullptr; }
  bool string(string_t& v) { return Put(J(std::move(v))) != nullptr; }
  bool binary(binary_t& v) { return Put(J::binary(std::move(v))) != nullptr; }

  bool start_object(std::size_t) { return Open(J::object()); }
  bool start_array(std::size_t) { return Open(J::array()); }
  bool end_object() { return Close(); }
  bool end_array() { return Close(); }

  bool key(string_t& k) {
    Level& top = stack_.back();
    auto& object = top.value->template get_ref<typename J::object_t&>();
    // Small objects are searched; large ones get a set, so a hostile object of many keys costs
    // n log n, not n squared.
    bool seen = false;
    if (top.keys) {
      seen = !top.keys->insert(k).second;
    } else {
      for (const auto& kv : object)
        if (kv.first == k) seen = true;
      if (!seen && object.size() >= 32) {
        top.keys = std::make_unique<std::set<std::string>>();
        for (const auto& kv : object) top.keys->insert(kv.first);
        top.keys->insert(k);
      }
    }
    top.key = k;
    if (seen) {
      error_.kind = JsonParseError::Kind::kDuplicateKey;
      error_.pointer = Pointer();
      error_.message = "duplicate key '" + top.key + "' (a key may appear once in an object)";
      failed_ = true;
      return false;
    }
    return true;
  }

  bool parse_error(std::size_t position, const std::string& token,
                   const nlohmann::json::exception& e) {
    failed_ = true;
    error_.byte = position;
    std::string why = e.what();
    if (e.id == 406) {  // number overflow: the lexer read it, strtod made it infinite
      error_.kind = JsonParseError::Kind::kNumber;
      error_.message = "number " + token +
                       " is out of range (a double holds magnitudes up to "
                       "about 1.8e308)";
    } else {
      // nlohmann's text is "[json.exception.parse_error.101] parse error at line 1, column 2:
      // syntax error while parsing value - invalid literal; last read: 'x'"; keep the reason.
      if (auto pos = why.find("syntax error while parsing "); pos != std::string::npos)
        why = why.substr(pos + std::strlen("syntax error while "));
      else if (auto colon = why.find(": "); colon != std::string::npos)
        why = why.substr(colon + 2);
      error_.message = why;
    }
    return false;
  }

  bool failed() const { return failed_; }
  JsonParseError& error() { return error_; }

 private:
  struct Level {
    J* value;
    std::string key;                              // the object's current key
    std::unique_ptr<std::set<std::string>> keys;  // every key so far, once the object is large
  };

  J* Put(J&& v) {
    if (++values_ > limits_.max_values) {
      error_.kind = JsonParseError::Kind::kTooLarge;
      error_.message = "more than " + std::to_string(limits_.max_values) +
                       " values (the limit for a document PBS reads)";
      failed_ = true;
      return nullptr;
    }
    if (stack_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    Level& top = stack_.back();
    if (top.value->is_array()) {
      auto& array = top.value->template get_ref<typename J::array_t&>();
      array.push_back(std::move(v));
      return &array.back();
    }
    auto& object = top.value->template get_ref<typename J::object_t&>();
    // Keys are known to be new (key() refused repeats): append without the map's own search.
    if constexpr (std::is_same_v<J, Json>) {
      auto& items = static_cast<typename J::object_t::Container&>(object);
      items.emplace_back(top.key, std::move(v));
      return &items.back().second;
    } else {
      return &object.emplace(top.key, std::move(v)).first->second;
    }
  }

  bool Open(J&& v) {
    if (static_cast<int>(stack_.size()) >= limits_.max_depth) {
      error_.kind = JsonParseError::Kind::kDepth;
      error_.message = "arrays and objects nested deeper than " +
                       std::to_string(limits_.max_depth) +
                       " levels (the limit for a document "
                       "PBS reads)";
      failed_ = true;
      return false;
    }
    J* p = Put(std::move(v));
    if (!p) return false;
    stack_.push_back(Level{p, {}, nullptr});
    return true;
  }

  bool Close() {
    stack_.pop_back();
    return true;
  }

  std::string Pointer() const {
    // Each level's child is its newest element (an array's last, an object's current key).
    std::string p;
    for (const Level& l : stack_)
      p = l.value->is_array() ? JoinPointer(p, l.value->size() - 1) : JoinPointer(p, l.key);
    return p;
  }

  J& root_;
  JsonLimits limits_;
  std::vector<Level> stack_;
  std::size_t values_ = 0;
  bool failed_ = false;
  JsonParseError error_;
};

// Where the document first goes deeper than `depth`: the offset of that bracket.
std::size_t OffsetDeeperThan(std::string_view text, int depth) {
  int d = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++d > depth) return i;
    } else if (c == ']' || c == '}') {
      --d;
    }
  }
  return text.size();
}

// The first character of the token ending at `pos` (nlohmann points at its last character),
// where a person looks.
std::size_t TokenStart(std::string_view text, std::size_t pos) {
  pos = std::min(pos, text.size());
  if (pos < text.size() && text[pos] == '"' && pos > 0) {
    std::size_t q = pos - 1;
    while (q > 0 && !(text[q] == '"' && text[q - 1] != '\\')) --q;
    return q;
  }
  auto word = [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '-' || ch == '+';
  };
  while (pos > 0 && pos < text.size() && word(text[pos]) && word(text[pos - 1])) --pos;
  return pos;
}

template <class J>
bool TryParse(std::string_view text, J& out, JsonParseError* error, const JsonLimits& limits) {
  J root;
  StrictBuilder<J> builder(root, limits);
  const bool ok = J::sax_parse(text.begin(), text.end(), &builder) && !builder.failed();
  if (ok) {
    out = std::move(root);
    return true;
  }
  if (!error) return false;
  JsonParseError& e = builder.error();
  switch (e.kind) {
    case JsonParseError::Kind::kSyntax:
    case JsonParseError::Kind::kNumber:
      // e.byte is 1-based, at the last character the parser read.
      e.byte = TokenStart(text, e.byte == 0 ? 0 : e.byte - 1);
      break;
    case JsonParseError::Kind::kDepth:
      e.byte = OffsetDeeperThan(text, limits.max_depth);
      break;
    case JsonParseError::Kind::kDuplicateKey:
    case JsonParseError::Kind::kTooLarge:
      e.byte = 0;
      break;
  }
  e.line = 1;
  e.column = 1;
  for (std::size_t i = 0; i < e.byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++e.line;
      e.column = 1;
    } else {
      ++e.column;
    }
  }
  *error = std::move(e);
  return false;
}

}  // namespace

std::string JsonParseError::Describe(const std::string& file) const {
  switch (kind) {
    case Kind::kDuplicateKey:
      return file + ": " + pointer + ": " + message;
    case Kind::kTooLarge:
      return file + ": " + message;
    case Kind::kDepth:
      return file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + message;
    case Kind::kSyntax:
    case Kind::kNumber:
      break;
  }
  return file + ":" + std::to_string(line) + ":" + std::to_string(column) +
         ": not valid JSON: " + message;
}

bool TryParseJson(std::string_view text, Json& out, JsonParseError* error,
                  const JsonLimits& limits) {
  return TryParse(text, out, error, limits);
}

bool TryParseJson(std::string_view text, nlohmann::json& out, JsonParseError* error,
                  const JsonLimits& limits) {
  return TryParse(text, out, error, limits);
}

std::string ReadStream(std::istream& in, const std::string& name, std::size_t max_bytes) {
  std::string out;
  char buf[1 << 16];
  while (in) {
    in.read(buf, sizeof buf);
    const auto got = static_cast<std::size_t>(in.gcount());
    if (out.size() + got > max_bytes)
      throw Error(name + ": more than " + std::to_string(max_bytes >> 20) +
                  " MiB; refusing to read further (the limit for a file PBS reads)");
    out.append(buf, got);
  }
  if (in.bad()) throw Error(name + ": cannot read: " + std::strerror(errno));
  return out;
}

void WriteTextFileAtomically(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  const fs::path temp = path + ".pbs-save.tmp";
  std::error_code ec;
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out) {
      fs::remove(temp, ec);
      throw Error(path + ": cannot write: cannot write " + temp.string());
    }
  }
  fs::rename(temp, path, ec);
  if (ec) {
    const std::string why = ec.message();
    fs::remove(temp, ec);
    throw Error(path + ": cannot write: " + why);
  }
}

std::string ReadTextFile(const std::string& path, std::size_t max_bytes) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw Error(path + ": is a folder, expected a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open: " + std::strerror(errno));
  return ReadStream(in, path, max_bytes);
}

Json ParseJson(std::string_view text, const std::string& file, const JsonLimits& limits) {
  Json out;
  JsonParseError e;
  if (!TryParseJson(text, out, &e, limits)) throw Error(e.Describe(file));
  return out;
}

Json LoadJsonFile(const std::string& path) {
  return ParseJson(ReadTextFile(path), path);
}

std::string JsonTypeName(const Json& v) {
  if (v.is_object()) return "object";
  if (v.is_array()) return "array";
  if (v.is_string()) return "string";
  if (v.is_boolean()) return "boolean";
  if (v.is_number()) return "number";
  return "null";
}

std::string JoinPointer(const std::string& pointer, const std::string& key) {
  std::string escaped;
  for (char c : key) {
    if (c == '~')
      escaped += "~0";
    else if (c == '/')
      escaped += "~1";
    else
      escaped += c;
  }
  return pointer + "/" + escaped;
}

std::string JoinPointer(const std::string& pointer, std::size_t index) {
  return pointer + "/" + std::to_string(index);
}

void JsonFail(const std::string& file, const std::string& pointer, const std::string& message) {
  throw Error(file + ": " + (pointer.empty() ? std::string("/") : pointer) + ": " + message);
}

std::string FormatNumber(double value) {
  std::ostringstream s;
  s.precision(6);
  s << value;
  return s.str();
}

double ExpectNumber(const Json& v, const std::string& file, const std::string& pointer) {
  if (!v.is_number()) JsonFail(file, pointer, "expected a number, got " + JsonTypeName(v));
  const double d = v.get<double>();
  if (!std::isfinite(d)) JsonFail(file, pointer, "expected a finite number");
  return d;
}

JsonObject::JsonObject(const Json& value, std::string file, std::string pointer)
    : value_(&value), file_(std::move(file)), pointer_(std::move(pointer)) {
  if (!value.is_object())
    JsonFail(file_, pointer_, "expected an object, got " + JsonTypeName(value));
}

bool JsonObject::Has(const std::string& key) const {
  known_.push_back(key);
  return value_->contains(key);
}

const Json* JsonObject::Find(const std::string& key) const {
  known_.push_back(key);
  auto it = value_->find(key);
  if (it == value_->end()) return nullptr;
  used_.insert(key);
  return &*it;
}

const Json& JsonObject::Get(const std::string& key) const {
  const Json* v = Find(key);
  if (!v) {
    // A required key that is missing is most often misspelt: name the key that was written.
    std::vector<std::string> unread;
    for (auto it = value_->begin(); it != value_->end(); ++it)
      if (!used_.count(it.key())) unread.push_back(it.key());
    const std::string typo = NearMiss(key, unread);
    if (!typo.empty()) Fail(typo, "unknown key '" + typo + "' (did you mean '" + key + "'?)");
    JsonFail(file_, pointer_, "missing required key '" + key + "'");
  }
  return *v;
}

void JsonObject::Fail(const std::string& key, const std::string& message) const {
  JsonFail(file_, PointerTo(key), message);
}

double JsonObject::CheckedNumber(const std::string& key, const Json& v) const {
  return ExpectNumber(v, file_, PointerTo(key));
}

double JsonObject::Number(const std::string& key) const {
  return CheckedNumber(key, Get(key));
}

double JsonObject::Number(const std::string& key, double fallback) const {
  const Json* v = Find(key);
  return v ? CheckedNumber(key, *v) : fallback;
}

double JsonObject::Number(const std::string& key, double fallback, double min, double max) const {
  const double d = Number(key, fallback);
  if (d < min || d > max)
    Fail(key, FormatNumber(d) + " is out of range [" + FormatNumber(min) + ", " +
                  FormatNumber(max) + "]");
  return d;
}

int JsonObject::Integer(const std::string& key) const {
  const Json& v = Get(key);
  if (!v.is_number_integer() && !(v.is_number() && std::floor(v.get<double>()) == v.get<double>()))
    Fail(key, "expected an integer, got " +
                  (v.is_number() ? FormatNumber(v.get<double>()) : JsonTypeName(v)));
  // Converting a double beyond int's range is undefined: refuse it before the cast.
  const double d = v.get<double>();
  if (!(d >= std::numeric_limits<int>::min() && d <= std::numeric_limits<int>::max()))
    Fail(key, v.dump() + " is out of range of an integer");
  return static_cast<int>(d);
}

int JsonObject::Integer(const std::string& key, int fallback, int min, int max) const {
  if (!Has(key)) return fallback;
  const int i = Integer(key);
  if (i < min || i > max)
    Fail(key, std::to_string(i) + " is out of range [" + std::to_string(min) + ", " +
                  std::to_string(max) + "]");
  return i;
}

bool JsonObject::Bool(const std::string& key, bool fallback) const {
  const Json* v = Find(key);
  if (!v) return fallback;
  if (!v->is_boolean()) Fail(key, "expected true or false, got " + JsonTypeName(*v));
  return v->get<bool>();
}

std::string JsonObject::String(const std::string& key) const {
  const Json& v = Get(key);
  if (!v.is_string()) Fail(key, "expected a string, got " + JsonTypeName(v));
  return v.get<std::string>();
}

std::string JsonObject::String(const std::string& key, const std::string& fallback) const {
  if (!Has(key)) return fallback;
  return String(key);
}

JsonObject JsonObject::Object(const std::string& key) const {
  return JsonObject(Get(key), file_, PointerTo(key));
}

std::vector<std::string> JsonObject::Keys() const {
  std::vector<std::string> keys;
  for (auto it = value_->begin(); it != value_->end(); ++it) keys.push_back(it.key());
  return keys;
}

void JsonObject::Finish() const {
  std::vector<std::string> known(known_.begin(), known_.end());
  std::sort(known.begin(), known.end());
  known.erase(std::unique(known.begin(), known.end()), known.end());
  for (auto it = value_->begin(); it != value_->end(); ++it) {
    if (used_.count(it.key())) continue;
    std::string expected;
    for (const auto& k : known) expected += (expected.empty() ? "" : ", ") + k;
    Fail(it.key(), "unknown key '" + it.key() + "'" + DidYouMean(it.key(), known) +
                       (expected.empty() ? "" : "; expected one of: " + expected));
  }
}

}  // namespace pbs
