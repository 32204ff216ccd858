#include "pbs/core/situation_stream.h"

#include "pbs/core/error.h"

namespace pbs {
namespace {

bool Blank(const std::string& line) {
  return line.find_first_not_of(" \t\r") == std::string::npos;
}

}  // namespace

void ForEachSituation(const std::string& text, const std::string& file,
                      const std::function<void(const Json&, const std::string&)>& each) {
  Json whole = Json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (!whole.is_discarded()) {
    each(whole, file);
    return;
  }
  std::vector<std::string> lines;
  for (std::size_t start = 0; start <= text.size();) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  std::size_t first = 0;
  while (first < lines.size() && Blank(lines[first])) ++first;
  if (first == lines.size()) throw Error(file + ": no situation (the input is empty)");
  if (Json::parse(lines[first], nullptr, false).is_discarded()) {
    ParseJson(text, file);  // one document with a syntax error: report it where it is
  }
  for (std::size_t i = first; i < lines.size(); ++i) {
    if (Blank(lines[i])) continue;
    Json doc = Json::parse(lines[i], nullptr, false);
    // Re-parse with the line's offset so the error names the line and column in the file.
    if (doc.is_discarded()) ParseJson(std::string(i, '\n') + lines[i], file);
    each(doc, file + ":" + std::to_string(i + 1));
  }
}

}  // namespace pbs
