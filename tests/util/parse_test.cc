// Strict number and choice parsing (util/parse.h): whole tokens, range checks, never a wrap.
#include "libmatch/util/parse.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "libmatch/util/atomic_file.h"
#include "test_support.h"

namespace libmatch {
namespace {

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Parse, IntegersAreWholeTokensInRangeAndNeverWrap) {
  EXPECT_EQ(ParseInt("42", "--n"), 42);
  EXPECT_EQ(ParseInt("-7", "--n", -10, 10), -7);
  EXPECT_EQ(ParseInteger("9223372036854775807", "--n"), 9223372036854775807LL);
  // 99999999999 as an int once wrapped to 1215752191; now it is out of range.
  EXPECT_NE(ErrorOf([] {
              ParseInt("99999999999", "--fmap-size");
            }).find("--fmap-size: expected an integer"),
            std::string::npos);
  for (const char* bad : {"", " ", "1x", "1.5", "0x10", "1e3", "9223372036854775808", "--1", "nan"})
    EXPECT_THROW(ParseInteger(bad, "--n"), InputError) << "'" << bad << "'";
  EXPECT_THROW(ParseInt("0", "--n", 1), InputError);
  EXPECT_THROW(ParseInt("11", "--n", 1, 10), InputError);
  long long v = 0;
  EXPECT_FALSE(TryParseInteger("99999999999999999999", &v));
  EXPECT_TRUE(TryParseInteger("-3", &v));
  EXPECT_EQ(v, -3);
}

TEST(Parse, OptionNumbersAreFiniteAndInRange) {
  EXPECT_DOUBLE_EQ(ParseNumber("1e-3", "--w"), 1e-3);
  EXPECT_DOUBLE_EQ(ParseNumber("-45.5", "--azimuth", -360, 360), -45.5);
  for (const char* bad : {"1e999", "-1e999", "nan", "inf", "", "1,5", "1.0.0", "2 "})
    EXPECT_THROW(ParseNumber(bad, "--azimuth"), InputError) << "'" << bad << "'";
  EXPECT_NE(ErrorOf([] { ParseNumber("400", "--azimuth", -360, 360); }).find("outside"),
            std::string::npos);
  double d = 0;
  EXPECT_TRUE(TryParseDouble("nan", &d));  // the readers decide about non-finite values themselves
  EXPECT_FALSE(TryParseDouble("1.5abc", &d));
}

TEST(Parse, IntegerListsCheckEveryItem) {
  EXPECT_EQ(ParseIntList("0,5,9", "--landmark-lines", 0, 100), (std::vector<int>{0, 5, 9}));
  for (const char* bad : {"", "1,,2", "1,", "a", "1,-1", "1,99999999999"})
    EXPECT_THROW(ParseIntList(bad, "--landmark-lines", 0, 1 << 30), InputError)
        << "'" << bad << "'";
}

enum class Colour { kRed, kGreen };

TEST(Parse, ChoicesComeFromOneTable) {
  const std::vector<Choice<Colour>> table = {{"red", Colour::kRed}, {"green", Colour::kGreen}};
  EXPECT_EQ(ParseChoice("green", "--colour", table), Colour::kGreen);
  EXPECT_STREQ(ChoiceName(Colour::kRed, table), "red");
  EXPECT_EQ(ChoiceList(table), "red | green");
  EXPECT_NE(ErrorOf([&] {
              ParseChoice("blue", "--colour", table);
            }).find("--colour: must be one of red, green"),
            std::string::npos);
}

TEST(AtomicFile, CheckWritableRefusesDirectoriesAndMissingFolders) {
  const std::string dir = testing::MakeTempDir("writable");
  EXPECT_NO_THROW(CheckWritable(dir + "/ok.txt"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/ok.txt"));
  EXPECT_NE(ErrorOf([&] { CheckWritable(dir); }).find("is a directory"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { CheckWritable(dir + "/no/such/x.txt"); }).find("does not exist"),
            std::string::npos);
  EXPECT_THROW(CheckWritable(""), InputError);
  // A failed write (the target is a directory) leaves no temporary behind.
  std::filesystem::create_directories(dir + "/target");
  EXPECT_THROW(WriteFileAtomically(dir + "/target", [](std::ostream& out) { out << "x"; }),
               InputError);
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}

}  // namespace
}  // namespace libmatch
