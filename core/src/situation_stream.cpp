#include "pbs/core/situation_stream.h"

#include "pbs/core/error.h"

namespace pbs {
namespace {

bool Blank(std::string_view line) {
  return line.find_first_not_of(" \t\r") == std::string_view::npos;
}

// The line's error with the line number of the file, not of the line alone.
[[noreturn]] void FailOnLine(JsonParseError e, std::size_t line_index, const std::string& file) {
  if (e.kind == JsonParseError::Kind::kDuplicateKey || e.kind == JsonParseError::Kind::kTooLarge)
    throw Error(e.Describe(file + ":" + std::to_string(line_index + 1)));
  e.line += line_index;
  throw Error(e.Describe(file));
}

}  // namespace

void ForEachSituation(const std::string& text, const std::string& file,
                      const std::function<void(const Json&, const std::string&)>& each) {
  std::vector<std::string_view> lines;
  const std::string_view all(text);
  for (std::size_t start = 0; start <= all.size();) {
    std::size_t end = all.find('\n', start);
    if (end == std::string_view::npos) end = all.size();
    lines.push_back(all.substr(start, end - start));
    start = end + 1;
  }
  std::size_t first = 0;
  while (first < lines.size() && Blank(lines[first])) ++first;
  if (first == lines.size()) throw Error(file + ": no situation (the input is empty)");
  // JSON Lines when the first non-blank line is a value of its own (a pretty-printed document's
  // first line never is); its problems, if any, are then that line's.
  Json doc;
  JsonParseError e;
  const bool line_ok = TryParseJson(lines[first], doc, &e);
  if (!line_ok && e.kind == JsonParseError::Kind::kSyntax) {
    each(ParseJson(text, file), file);  // one document, or its error where it is
    return;
  }
  bool more = false;
  for (std::size_t i = first + 1; i < lines.size() && !more; ++i) more = !Blank(lines[i]);
  if (!more) {
    if (!line_ok) FailOnLine(e, first, file);
    each(doc, file);
    return;
  }
  for (std::size_t i = first; i < lines.size(); ++i) {
    if (Blank(lines[i])) continue;
    if (!TryParseJson(lines[i], doc, &e)) FailOnLine(e, i, file);
    each(doc, file + ":" + std::to_string(i + 1));
  }
}

}  // namespace pbs
