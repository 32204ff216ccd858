// The status bar when logging stopped (a full disk): the window says so, in red, and goes on.
#include <gtest/gtest.h>

#include "pbs/gui/source.h"
#include "pbs/gui/widgets.h"

namespace pbs::gui {
namespace {

TEST(GuiStatusLine, ALogThatStoppedIsShownAsAnAlert) {
  StatusLine line;
  Frame f;
  f.log_path = "match.pbslog";
  line.Update(f);
  EXPECT_TRUE(line.text().contains("log match.pbslog")) << line.text().toStdString();
  f.log_error =
      "match.pbslog: cannot write the log: No space left on device (logging stopped at "
      "record 812)";
  line.Update(f);
  EXPECT_TRUE(
      line.text().contains("LOG STOPPED (the match goes on): match.pbslog: cannot write "
                           "the log: No space left on device"))
      << line.text().toStdString();
}

}  // namespace
}  // namespace pbs::gui
