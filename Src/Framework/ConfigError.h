// The exception types for bad configuration. A ConfigError's message names the file, the
// line or the key, and the modules or representations involved. A ValueError is a bad
// value at a key of a JSON document, raised where the file is not known (in from_json or
// a struct's validate()); whoever loads the file turns it into a ConfigError naming it.
#pragma once

#include <stdexcept>
#include <string>

namespace tessera
{
class ConfigError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

class ValueError : public std::invalid_argument
{
public:
  /** `key` is the path to the value ("" for the document itself), `problem` what is wrong with it. */
  ValueError(std::string key, std::string problem)
      : std::invalid_argument(key.empty() ? problem : "key '" + key + "': " + problem), key_(std::move(key)),
        problem_(std::move(problem))
  {
  }

  /** The same problem seen from one level further out: `outer` is the key this value lies under. */
  ValueError within(const std::string& outer) const
  {
    const bool index = !key_.empty() && key_.front() == '[';
    return ValueError(key_.empty() ? outer : outer + (index ? "" : ".") + key_, problem_);
  }

  const std::string& key() const { return key_; }
  const std::string& problem() const { return problem_; }

private:
  std::string key_, problem_;
};
} // namespace tessera
