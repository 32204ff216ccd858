// Reading situations (the input of `pbs eval`, SPEC.md "Command line") from a file's text: one
// JSON document, pretty-printed or not, or JSON Lines (one situation per line).
// Not for turning a situation into a World: that is world_json.h.
#pragma once

#include <functional>
#include <string>

#include "pbs/core/json.h"

namespace pbs {

/// Calls `each(json, label)` for every situation in `text`, in order. The whole text is tried as
/// one document first; otherwise, when its first non-blank line is a JSON value of its own, each
/// non-blank line is one situation. `label` is what errors about that situation should name:
/// `file` for a single document, "file:LINE" for a line. A syntax error throws pbs::Error
/// "FILE:LINE:COL: not valid JSON: ...", on the line where it is; empty input is an error too.
void ForEachSituation(
    const std::string& text, const std::string& file,
    const std::function<void(const Json& situation, const std::string& label)>& each);

}  // namespace pbs
