// The `match` program's error handling: messages name the file and key, exit codes are distinct.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "libmatch/util/error.h"
#include "test_support.h"

namespace libmatch {
namespace {

testing::ProgramResult RunMatchProgram(const std::string& args) {
  return testing::RunProgram("match", args);
}

std::string Write(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

TEST(MatchApp, HelpDocumentsTheConfiguration) {
  const testing::ProgramResult r = RunMatchProgram("--help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* field :
       {"schedule.beta", "energy.alpha", "initial_map.method", "--resume", "Exit codes"})
    EXPECT_NE(r.output.find(field), std::string::npos) << field;
}

TEST(MatchApp, ConfigErrorsExitWithBadInput) {
  const std::string dir = testing::MakeTempDir("match_app");
  const std::string spot = std::string(LIBMATCH_SOURCE_DIR) + "/data/example/spot.obj";
  const std::string unknown = Write(
      dir + "/unknown.yaml", "source: " + spot + "\ntarget: " + spot + "\nenergy: {alfa: 1}\n");
  testing::ProgramResult r = RunMatchProgram("--config " + unknown);
  EXPECT_EQ(r.exit_code, kExitBadInput);
  EXPECT_NE(r.output.find("unknown.yaml:3: unknown key 'energy.alfa'"), std::string::npos)
      << r.output;

  const std::string type =
      Write(dir + "/type.yaml", "source: " + spot + "\ntarget: " + spot + "\nthreads: two\n");
  r = RunMatchProgram("--config " + type);
  EXPECT_EQ(r.exit_code, kExitBadInput);
  EXPECT_NE(r.output.find("type.yaml:3: threads must be an integer in [0, 1024], got 'two'"),
            std::string::npos)
      << r.output;

  const std::string missing =
      Write(dir + "/missing.yaml", "source: nothere.off\ntarget: " + spot + "\n");
  r = RunMatchProgram("--config " + missing + " --output " + dir + "/out");
  EXPECT_EQ(r.exit_code, kExitBadInput);
  EXPECT_NE(r.output.find("nothere.off: cannot open file"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out/map.txt"));

  r = RunMatchProgram("--bogus");
  EXPECT_EQ(r.exit_code, kExitBadInput);
  r = RunMatchProgram("");
  EXPECT_EQ(r.exit_code, kExitBadInput);
  EXPECT_NE(r.output.find("--config FILE is required"), std::string::npos);
}

}  // namespace
}  // namespace libmatch
