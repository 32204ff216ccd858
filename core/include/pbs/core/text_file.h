// Writing a whole text file so that a reader never sees half of it. Not for logs (recorder.h
// streams those) nor for reading (json.h's ReadTextFile).
#pragma once

#include <string>

namespace pbs {

/// Writes `text` to `path` through a temp file beside it (PATH.pbs-save.tmp) and a rename, so that
/// a reader sees the old contents or the new, never a part; the temp file is removed on failure,
/// which throws pbs::Error "PATH: cannot write: REASON".
void WriteTextFileAtomically(const std::string& path, const std::string& text);

}  // namespace pbs
