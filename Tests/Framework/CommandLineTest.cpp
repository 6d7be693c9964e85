#include "Framework/CommandLine.h"

#include <gtest/gtest.h>

using namespace tessera;

TEST(CommandLine, TakesOptionsAndLeavesPositionals)
{
  CommandLine line(std::vector<std::string>{"a.log", "--out", "x", "--step", "--feed", "A", "--feed", "B", "--frames",
                                            "12", "--pose", "1", "-2.5", "0.5", "b.log"});
  EXPECT_TRUE(line.flag("--step"));
  EXPECT_FALSE(line.flag("--step"));
  EXPECT_EQ(line.value("--out", "default"), "x");
  EXPECT_EQ(line.value("--missing", "default"), "default");
  EXPECT_EQ(line.all("--feed"), (std::vector<std::string>{"A", "B"}));
  EXPECT_EQ(line.count("--frames", 1), 12);
  EXPECT_EQ(line.numbers("--pose", 3), (std::vector<double>{1, -2.5, 0.5}));
  EXPECT_EQ(line.choice("--camera", {"upper", "lower"}, "upper"), "upper");
  EXPECT_EQ(line.positional(2, 2), (std::vector<std::string>{"a.log", "b.log"}));
}

TEST(CommandLine, ErrorsNameTheOption)
{
  auto message = [](std::vector<std::string> args, auto take)
  {
    CommandLine line(std::move(args));
    try
    {
      take(line);
    }
    catch(const CommandLineError& e)
    {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(message({"--out"}, [](CommandLine& l) { l.option("--out"); }), "--out needs a value");
  EXPECT_EQ(message({"--frames", "ten"}, [](CommandLine& l) { l.number("--frames", 0); }),
            "--frames wants a number, not 'ten'");
  EXPECT_EQ(message({"--frames", "nan"}, [](CommandLine& l) { l.number("--frames", 0); }),
            "--frames wants a number, not 'nan'");
  EXPECT_EQ(message({"--jobs", "1.5"}, [](CommandLine& l) { l.count("--jobs", 1, 1); }),
            "--jobs wants a whole number of at least 1, not '1.5'");
  EXPECT_EQ(message({"--jobs", "0"}, [](CommandLine& l) { l.count("--jobs", 1, 1); }),
            "--jobs wants a whole number of at least 1, not '0'");
  EXPECT_EQ(message({"--camera", "both"},
                    [](CommandLine& l) {
                      l.choice("--camera", {"upper", "lower"}, "upper");
                    }),
            "--camera wants one of upper, lower, not 'both'");
  EXPECT_EQ(message({"--pose", "1", "2"}, [](CommandLine& l) { l.numbers("--pose", 3); }), "--pose needs 3 numbers");
  EXPECT_EQ(message({"x", "--bogus"}, [](CommandLine& l) { l.positional(); }), "unknown option '--bogus' (see --help)");
  EXPECT_EQ(message({}, [](CommandLine& l) { l.positional(1); }), "missing arguments (see --help)");
  EXPECT_EQ(message({"a", "b"}, [](CommandLine& l) { l.positional(1, 1); }), "too many arguments: 'b' (see --help)");
  // A negative number is a value, not an option.
  EXPECT_EQ(message({"-1.5"}, [](CommandLine& l) { l.positional(); }), "");
}

TEST(CommandLine, PositionalValuesAreCheckedByName)
{
  EXPECT_EQ(toCount("FRAME", "12"), 12);
  EXPECT_DOUBLE_EQ(toNumber("X", "-0.25"), -0.25);
  auto message = [](auto convert)
  {
    try
    {
      convert();
    }
    catch(const CommandLineError& e)
    {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(message([] { toCount("FRAME", "abc"); }), "FRAME wants a number, not 'abc'");
  EXPECT_EQ(message([] { toCount("FRAME", "-1"); }), "FRAME wants a whole number of at least 0, not '-1'");
  EXPECT_EQ(message([] { toCount("LAST", "2.5", 1); }), "LAST wants a whole number of at least 1, not '2.5'");
}
