#include "pbs/core/json.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "pbs/core/error.h"

namespace pbs {

std::string ReadTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open: " + std::strerror(errno));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Json ParseJson(const std::string& text, const std::string& file) {
  try {
    return Json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is 1-based and points at the last character the parser read, the end of the token
    // it could not use; report the token's first character, where a person looks.
    std::size_t pos = std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
    if (pos < text.size() && text[pos] == '"' && pos > 0) {
      std::size_t q = pos - 1;
      while (q > 0 && !(text[q] == '"' && text[q - 1] != '\\')) --q;
      pos = q;
    } else {
      auto word = [](char ch) {
        return std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '-' || ch == '+';
      };
      while (pos > 0 && pos < text.size() && word(text[pos]) && word(text[pos - 1])) --pos;
    }
    std::size_t line = 1, col = 1;
    for (std::size_t i = 0; i < pos; ++i) {
      if (text[i] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
    // nlohmann's text is "[json.exception.parse_error.101] parse error at line 1, column 2:
    // syntax error while parsing value - invalid literal; last read: 'x'"; keep the reason.
    std::string why = e.what();
    if (auto pos = why.find("syntax error while parsing "); pos != std::string::npos)
      why = why.substr(pos + std::strlen("syntax error while "));
    else if (auto colon = why.find(": "); colon != std::string::npos)
      why = why.substr(colon + 2);
    throw Error(file + ":" + std::to_string(line) + ":" + std::to_string(col) +
                ": not valid JSON: " + why);
  }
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
  return static_cast<int>(v.get<double>());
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
