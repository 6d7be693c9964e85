// The apps' command lines: options are taken out by name (`--out FILE`, `--step`), what
// is left are the positional arguments, and anything unknown is an error naming it.
//   CommandLine line(argc, argv);
//   Config config = Config::fromCommandLine(line.arguments());   // --config/--robot/...
//   const std::string out = line.value("--out", "report");
//   const int frames = line.count("--frames", 30);
//   const std::string camera = line.choice("--camera", {"upper", "lower"}, "upper");
//   const std::vector<std::string> files = line.positional(1, 1);   // exactly one
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace tessera
{
class CommandLineError : public std::invalid_argument
{
public:
  using std::invalid_argument::invalid_argument;
};

class CommandLine
{
public:
  CommandLine(int argc, char** argv) : args(argv + 1, argv + argc) {}
  explicit CommandLine(std::vector<std::string> arguments) : args(std::move(arguments)) {}

  /** The arguments not taken yet (to hand to Config::fromCommandLine or ConfigOptions::take, which take their own). */
  std::vector<std::string>& arguments() { return args; }

  /** Takes `--name` if it is there. */
  bool flag(const std::string& name);
  /** Takes `--name VALUE` (the last one wins); nullopt if absent; an error if VALUE is missing. */
  std::optional<std::string> option(const std::string& name);
  std::string value(const std::string& name, const std::string& fallback) { return option(name).value_or(fallback); }
  /** Takes every `--name VALUE`, in order. */
  std::vector<std::string> all(const std::string& name);
  /** Takes `--name NUMBER`; a value that is not a number is an error naming the option. */
  double number(const std::string& name, double fallback);
  /** Takes `--name N` for a whole number N >= least; anything else is an error naming the option.
   */
  int count(const std::string& name, int fallback, int least = 0);
  /** Takes `--name VALUE` for a VALUE among `allowed`; anything else is an error naming the option and them. */
  std::string choice(const std::string& name, const std::vector<std::string>& allowed, const std::string& fallback);
  /** Takes `--name A B C...` with `count` values (e.g. a pose). */
  std::optional<std::vector<double>> numbers(const std::string& name, int count);

  /** What is left, which must be between `least` and `most` arguments, none an option. */
  std::vector<std::string> positional(std::size_t least = 0, std::size_t most = static_cast<std::size_t>(-1));

private:
  std::vector<std::string> args;
};

/** `text` as a number; an error naming `what` (an option, or a positional argument such as FRAME) if it is none. */
double toNumber(const std::string& what, const std::string& text);
/** `text` as a whole number of at least `least`; anything else is an error naming `what`. */
int toCount(const std::string& what, const std::string& text, int least = 0);
} // namespace tessera
