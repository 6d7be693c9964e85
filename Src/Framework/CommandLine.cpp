#include "Framework/CommandLine.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

namespace tessera
{
double toNumber(const std::string& what, const std::string& text)
{
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if(text.empty() || *end != '\0' || !std::isfinite(value))
    throw CommandLineError(what + " wants a number, not '" + text + "'");
  return value;
}

int toCount(const std::string& what, const std::string& text, int least)
{
  const double value = toNumber(what, text);
  if(value != std::floor(value) || value < least || value > 1e9)
    throw CommandLineError(what + " wants a whole number of at least " + std::to_string(least) + ", not '" + text +
                           "'");
  return static_cast<int>(value);
}

bool CommandLine::flag(const std::string& name)
{
  const auto it = std::find(args.begin(), args.end(), name);
  if(it == args.end())
    return false;
  args.erase(it);
  return true;
}

std::optional<std::string> CommandLine::option(const std::string& name)
{
  std::vector<std::string> values = all(name);
  if(values.empty())
    return std::nullopt;
  return values.back();
}

std::vector<std::string> CommandLine::all(const std::string& name)
{
  std::vector<std::string> values;
  for(std::size_t i = 0; i < args.size();)
    if(args[i] == name)
    {
      if(i + 1 >= args.size())
        throw CommandLineError(name + " needs a value");
      values.push_back(args[i + 1]);
      args.erase(args.begin() + static_cast<long>(i), args.begin() + static_cast<long>(i) + 2);
    }
    else
      ++i;
  return values;
}

double CommandLine::number(const std::string& name, double fallback)
{
  const std::optional<std::string> text = option(name);
  return text ? toNumber(name, *text) : fallback;
}

int CommandLine::count(const std::string& name, int fallback, int least)
{
  const std::optional<std::string> text = option(name);
  return text ? toCount(name, *text, least) : fallback;
}

std::string CommandLine::choice(const std::string& name, const std::vector<std::string>& allowed,
                                const std::string& fallback)
{
  const std::string value = option(name).value_or(fallback);
  if(std::find(allowed.begin(), allowed.end(), value) != allowed.end())
    return value;
  std::string names;
  for(const std::string& a : allowed)
    names += (names.empty() ? "" : ", ") + a;
  throw CommandLineError(name + " wants one of " + names + ", not '" + value + "'");
}

std::optional<std::vector<double>> CommandLine::numbers(const std::string& name, int count)
{
  const auto it = std::find(args.begin(), args.end(), name);
  if(it == args.end())
    return std::nullopt;
  const std::size_t at = static_cast<std::size_t>(it - args.begin());
  if(at + static_cast<std::size_t>(count) >= args.size())
    throw CommandLineError(name + " needs " + std::to_string(count) + " numbers");
  std::vector<double> values;
  for(int k = 1; k <= count; ++k)
    values.push_back(toNumber(name, args[at + static_cast<std::size_t>(k)]));
  args.erase(it, it + count + 1);
  return values;
}

std::vector<std::string> CommandLine::positional(std::size_t least, std::size_t most)
{
  for(const std::string& arg : args)
    if(arg.size() > 1 && arg[0] == '-' && !(std::isdigit(static_cast<unsigned char>(arg[1])) || arg[1] == '.'))
      throw CommandLineError("unknown option '" + arg + "' (see --help)");
  if(args.size() < least || args.size() > most)
    throw CommandLineError(args.size() < least ? "missing arguments (see --help)"
                                               : "too many arguments: '" + args.back() + "' (see --help)");
  return args;
}
} // namespace tessera
