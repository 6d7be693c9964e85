// What the CSV tables of the importer share: reading a table line by line (blank lines and
// '#' lines skipped, the first line the header naming the columns), reading a row's fields
// by column name with errors that say file, line and column, and a pose in the table's
// frame turned into the field frame by ImageTableOptions' flips and heading offset.
#pragma once

#include "Platform/Import/ImageTable.h"

#include <functional>
#include <istream>
#include <map>
#include <string>
#include <vector>

namespace tessera
{
/** One line's fields by column name; every error says file, line and column. */
class TableRow
{
public:
  TableRow(const std::string& where, const std::vector<std::string>& fields,
           const std::map<std::string, std::size_t>& index)
      : where(where), fields(fields), index(index)
  {
  }

  bool has(const std::string& column) const { return index.contains(column); }
  const std::string& text(const std::string& column) const { return fields[index.at(column)]; }
  [[noreturn]] void fail(const std::string& column, const std::string& message) const;
  /** A finite number. */
  double number(const std::string& column) const;
  /** A finite number in [low, high] (`unit` in the error). */
  double number(const std::string& column, double low, double high, const std::string& unit) const;

  template <NamedEnum E> E name(const std::string& column) const
  {
    if(const std::optional<E> value = enumFromName<E>(text(column)))
      return *value;
    fail(column, "'" + text(column) + "' is none of " + enumNameList<E>());
  }

private:
  std::string where;
  const std::vector<std::string>& fields;
  const std::map<std::string, std::size_t>& index;
};

/** The column index a table's header gives: its fields and where it is (file:line) for errors. */
using TableHeader =
    std::function<std::map<std::string, std::size_t>(const std::vector<std::string>&, const std::string& where)>;

/**
 * Reads `text` (named `name` in errors): the first line that is neither blank nor a '#'
 * comment goes to `header`, each later one to `row` with its 1-based line number. A line
 * that is not CSV, or has another number of fields than the header, is an error naming it.
 * Returns whether there was a header.
 */
bool readTable(std::istream& text, const std::string& name, const TableHeader& header,
               const std::function<void(const TableRow&, int line)>& row);

/** A pose the table gives (m, m, rad) in the field frame: flipped, then turned, as `options` say. */
Pose2f tablePose(double x, double y, double heading, const ImageTableOptions& options);
} // namespace tessera
