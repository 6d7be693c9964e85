#include "Framework/App.h"
#include "Framework/ConfigError.h"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace tessera;

namespace
{
const std::string usage = "usage: myapp [--frames N]\n";

struct Outcome
{
  int status = -1;
  std::string out, err;
  bool bodyRan = false;
};

/** runApp as `/opt/bin/myapp args...` with `body`, its standard output and error caught. */
Outcome run(std::vector<std::string> args, const std::function<int(CommandLine&)>& body)
{
  args.insert(args.begin(), "/opt/bin/myapp");
  std::vector<char*> argv;
  for(std::string& arg : args)
    argv.push_back(arg.data());
  Outcome result;
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  result.status = runApp(static_cast<int>(argv.size()), argv.data(), usage,
                         [&](CommandLine& line)
                         {
                           result.bodyRan = true;
                           return body(line);
                         });
  result.out = testing::internal::GetCapturedStdout();
  result.err = testing::internal::GetCapturedStderr();
  return result;
}

int takeFrames(CommandLine& line)
{
  line.count("--frames", 1);
  line.positional(0, 0);
  return exitSuccess;
}
} // namespace

TEST(App, HelpPrintsTheUsageOnStandardOutputAndRunsNothing)
{
  for(const char* help : {"--help", "-h"})
  {
    const Outcome r = run({"--frames", "3", help}, takeFrames);
    EXPECT_EQ(r.status, 0);
    EXPECT_EQ(r.out, usage);
    EXPECT_EQ(r.err, "");
    EXPECT_FALSE(r.bodyRan);
  }
}

TEST(App, VersionPrintsTheAppAndTheRevision)
{
  ASSERT_NE(std::string(codeRevision()), "");
  const Outcome r = run({"--version"}, takeFrames);
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, std::string("myapp ") + codeRevision() + "\n");
  EXPECT_FALSE(r.bodyRan);
}

TEST(App, TheBodysStatusIsTheExitStatus)
{
  EXPECT_EQ(run({"--frames", "3"}, takeFrames).status, exitSuccess);
  const Outcome differ = run({}, [](CommandLine&) { return static_cast<int>(exitOutputsDiffer); });
  EXPECT_EQ(differ.status, 1);
  EXPECT_EQ(differ.err, "");
}

TEST(App, AnErrorExitsTwoWithTheMessageAfterTheAppsName)
{
  const Outcome unknown = run({"--bogus"}, takeFrames);
  EXPECT_EQ(unknown.status, 2);
  EXPECT_EQ(unknown.out, "");
  EXPECT_EQ(unknown.err, "myapp: unknown option '--bogus' (see --help)\n");
  EXPECT_EQ(run({"--frames", "ten"}, takeFrames).err, "myapp: --frames wants a number, not 'ten'\n");

  const Outcome config = run({}, [](CommandLine&) -> int { throw ConfigError("a.json:3: unknown key 'x'"); });
  EXPECT_EQ(config.status, 2);
  EXPECT_EQ(config.err, "myapp: a.json:3: unknown key 'x'\n");
  EXPECT_EQ(run({}, [](CommandLine&) -> int { throw std::runtime_error("x.log: cannot be read"); }).status, 2);
}
