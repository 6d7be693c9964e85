// The apps' one command-line convention, kept here rather than in every main:
//   --help (or -h)  prints the usage on standard output and exits 0;
//   --version       prints the code revision the build was made from and exits 0;
//   exit status 0: done, 1: the outputs differ from what was expected (a replay against
//   regression expectations), 2: an error (a bad option or value, an unreadable or malformed
//   input, anything else the app could not do), with the message on standard error.
// So a script tells a regression (1) from a run that went wrong (2).
//   int play(CommandLine& line)
//   {
//     const int frames = line.count("--frames", 30);
//     const std::string log = line.positional(1, 1).front();
//     ...
//     return exitSuccess;
//   }
//   int main(int argc, char** argv) { return runApp(argc, argv, usage, play); }
#pragma once

#include "Framework/CommandLine.h"

#include <functional>
#include <string>

namespace tessera
{
/** What an app's exit status says. */
enum ExitStatus : int
{
  exitSuccess = 0,
  exitOutputsDiffer = 1,
  exitError = 2,
};

/** `git describe` of the sources the build was made from, or "unknown" (not built from a git checkout). */
const char* codeRevision();

/**
 * Answers --help and --version, else runs `body` on the rest of the command line and returns
 * its exit status; an exception from it ends the app with exitError and its message, after the
 * app's name, on standard error.
 */
int runApp(int argc, char** argv, const std::string& usage, const std::function<int(CommandLine&)>& body);
} // namespace tessera
