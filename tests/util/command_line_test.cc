#include "libmatch/util/command_line.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "libmatch/util/error.h"

namespace libmatch {
namespace {

// argv as the programs receive it: argv[0] is the program name.
struct Argv {
  explicit Argv(std::vector<std::string> args) : strings(std::move(args)) {
    strings.insert(strings.begin(), "program");
    for (std::string& s : strings) pointers.push_back(s.data());
  }
  int argc() const { return static_cast<int>(pointers.size()); }
  std::vector<std::string> strings;
  std::vector<char*> pointers;
};

TEST(CommandLine, TakesOptionsAndTheirValuesInOrder) {
  Argv argv({"--output", "dir", "--verbose", "mesh.off", "--threads", "2", "--scale", "0.5"});
  std::vector<std::string> seen;
  int threads = 0;
  double scale = 0;
  for (CommandLine args(argv.argc(), argv.pointers.data()); args.Next();) {
    if (args.Is("--output"))
      seen.push_back("output=" + args.Value());
    else if (args.Is("--threads"))
      threads = args.IntValue(1, 8);
    else if (args.Is("--scale"))
      scale = args.NumberValue(0, 1);
    else
      seen.push_back(args.arg());
  }
  EXPECT_EQ(seen, (std::vector<std::string>{"output=dir", "--verbose", "mesh.off"}));
  EXPECT_EQ(threads, 2);
  EXPECT_EQ(scale, 0.5);
}

TEST(CommandLine, MissingValueNamesTheOption) {
  Argv argv({"--output"});
  CommandLine args(argv.argc(), argv.pointers.data());
  ASSERT_TRUE(args.Next());
  try {
    args.Value();
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "option --output needs a value");
  }
  EXPECT_FALSE(args.Next());
}

TEST(CommandLine, MalformedOrOutOfRangeValuesNameTheOption) {
  for (const std::vector<std::string>& bad :
       {std::vector<std::string>{"--threads", "2x"}, {"--threads", "9"}, {"--threads"}}) {
    Argv argv(bad);
    CommandLine args(argv.argc(), argv.pointers.data());
    ASSERT_TRUE(args.Next());
    try {
      args.IntValue(1, 8);
      FAIL() << "accepted " << bad.back();
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--threads"), std::string::npos) << e.what();
    }
  }
  Argv argv({"--scale", "nan"});
  CommandLine args(argv.argc(), argv.pointers.data());
  ASSERT_TRUE(args.Next());
  EXPECT_THROW(args.NumberValue(), InputError);
}

TEST(CommandLine, AnOptionMayTakeSeveralValues) {
  Argv argv({"--gt-vts", "a.vts", "b.vts", "--gt-vts", "c.vts"});
  CommandLine args(argv.argc(), argv.pointers.data());
  ASSERT_TRUE(args.Next());
  EXPECT_EQ(args.Value(), "a.vts");
  EXPECT_EQ(args.Value(), "b.vts");
  EXPECT_EQ(args.arg(), "--gt-vts");
  ASSERT_TRUE(args.Next());
  EXPECT_EQ(args.Value(), "c.vts");
  try {
    args.Value();
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "option --gt-vts needs a value");
  }
}

}  // namespace
}  // namespace libmatch
