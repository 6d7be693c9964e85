#include "Libs/Text/CsvLine.h"

#include <stdexcept>

namespace tessera
{
namespace
{
bool isSpace(char c)
{
  return c == ' ' || c == '\t';
}

std::string trimmed(const std::string& text)
{
  std::size_t begin = 0, end = text.size();
  while(begin < end && isSpace(text[begin]))
    ++begin;
  while(end > begin && isSpace(text[end - 1]))
    --end;
  return text.substr(begin, end - begin);
}
} // namespace

std::vector<std::string> splitCsvLine(std::string_view line)
{
  if(!line.empty() && line.back() == '\r')
    line.remove_suffix(1);
  std::vector<std::string> fields;
  std::size_t i = 0;
  while(true)
  {
    while(i < line.size() && isSpace(line[i]))
      ++i;
    std::string field;
    if(i < line.size() && line[i] == '"')
    {
      const std::size_t opened = i++;
      while(true)
      {
        if(i >= line.size())
          throw std::invalid_argument("the quote at character " + std::to_string(opened + 1) + " is never closed");
        if(line[i] == '"' && i + 1 < line.size() && line[i + 1] == '"')
          field += '"', i += 2;
        else if(line[i] == '"')
          break;
        else
          field += line[i++];
      }
      ++i; // the closing quote
      while(i < line.size() && isSpace(line[i]))
        ++i;
      if(i < line.size() && line[i] != ',')
        throw std::invalid_argument("text after the closing quote at character " + std::to_string(i + 1));
    }
    else
    {
      const std::size_t comma = line.find(',', i);
      field =
          trimmed(std::string(line.substr(i, comma == std::string_view::npos ? std::string_view::npos : comma - i)));
      if(field.find('"') != std::string::npos)
        throw std::invalid_argument("a quote inside an unquoted field at character " +
                                    std::to_string(line.find('"', i) + 1));
      i = comma == std::string_view::npos ? line.size() : comma;
    }
    fields.push_back(std::move(field));
    if(i >= line.size())
      return fields;
    ++i; // the comma
  }
}

std::string csvField(const std::string& field)
{
  const bool plain = field.find_first_of(",\"") == std::string::npos && trimmed(field) == field;
  if(plain)
    return field;
  std::string quoted = "\"";
  for(const char c : field)
    quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}
} // namespace tessera
