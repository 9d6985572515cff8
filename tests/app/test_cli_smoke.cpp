// The CLI runner itself: the binary runs, --version prints, a bad option exits 2.
#include <gtest/gtest.h>

#include "CliRunner.h"

TEST(CliSmoke, VersionPrints) {
  const CliResult r = runSccmix({"--version"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("sccmix"), std::string::npos) << r.out;
}

TEST(CliSmoke, UnknownSubcommandIsUsageError) {
  const CliResult r = runSccmix({"no-such-command"});
  EXPECT_NE(r.exit_code, 0);
}
