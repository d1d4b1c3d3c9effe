#include "io/csv_text.hpp"

#include <algorithm>
#include <map>

#include "core/text.hpp"
#include "terramob/core/error.hpp"
#include "terramob/io/column_names.hpp"

namespace terramob {
namespace {

[[noreturn]] void ThrowCsvError(const std::string& file, long line, std::size_t column,
                                const std::string& problem) {
  throw InputError(FileLinePrefix(file, line) + "column " + std::to_string(column) + ": " +
                   problem +
                   ": expected a field in double quotes (\"\" for a quote inside it) followed by "
                   "a comma or the end of the line");
}

// Reads a quoted field starting at text[*pos] == '"'; leaves *pos after the
// closing quote.
std::string ReadQuotedField(const std::string& text, std::size_t* pos, const std::string& file,
                            long line, std::size_t column) {
  std::string field;
  std::size_t i = *pos + 1;
  while (true) {
    if (i >= text.size()) ThrowCsvError(file, line, column, "unterminated quoted field");
    if (text[i] == '"') {
      if (i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        i += 2;
        continue;
      }
      *pos = i + 1;
      return field;
    }
    field += text[i++];
  }
}

}  // namespace

std::vector<std::string> SplitCsvLine(const std::string& text, const std::string& file, long line) {
  std::vector<std::string> fields;
  fields.reserve(static_cast<std::size_t>(std::count(text.begin(), text.end(), ',')) + 1);
  std::size_t pos = 0;
  while (true) {
    const std::size_t column = fields.size() + 1;
    if (pos < text.size() && text[pos] == '"') {
      fields.push_back(ReadQuotedField(text, &pos, file, line, column));
      if (pos < text.size() && text[pos] != ',') {
        ThrowCsvError(file, line, column, "text after the closing quote");
      }
    } else {
      const std::size_t end = std::min(text.find(',', pos), text.size());
      const auto first = text.begin() + static_cast<std::ptrdiff_t>(pos);
      const auto last = text.begin() + static_cast<std::ptrdiff_t>(end);
      if (std::find(first, last, '"') != last) {
        ThrowCsvError(file, line, column,
                      "a '\"' inside an unquoted field '" + text.substr(pos, end - pos) + "'");
      }
      // The field as TrimBlanks gives it, copied once.
      std::size_t begin = pos, stop = end;
      while (begin < stop && IsBlank(text[begin])) ++begin;
      while (stop > begin && IsBlank(text[stop - 1])) --stop;
      fields.emplace_back(text, begin, stop - begin);
      pos = end;
    }
    if (pos >= text.size()) return fields;
    ++pos;  // the comma
  }
}

std::string QuoteCsvField(const std::string& field) {
  std::string quoted;
  AppendQuotedCsvField(field, &quoted);
  return quoted;
}

void AppendQuotedCsvField(const std::string& field, std::string* text) {
  // Plain: no comma, quote or line break, and nothing TrimBlanks would cut.
  // One comparison loop: find_first_of tests each character against the
  // set with a search of its own, 4-5 times the work on the batch's rows.
  bool plain = !HasEdgeBlanks(field);
  for (std::size_t k = 0; plain && k < field.size(); ++k) {
    const char ch = field[k];
    plain = !(ch == ',' || ch == '"' || ch == '\r' || ch == '\n');
  }
  if (plain) {
    *text += field;
    return;
  }
  *text += '"';
  for (const char ch : field) {
    if (ch == '"') *text += '"';
    *text += ch;
  }
  *text += '"';
}

void CheckHeaderColumns(const std::vector<std::string>& names,
                        const std::function<bool(const std::string&)>& known,
                        const std::vector<std::string>& required, const std::string& known_expected,
                        const std::string& required_expected, const std::string& file, long line) {
  std::map<std::string, std::string> seen;  // literature name -> the name as written
  for (const std::string& name : names) {
    const std::string canonical = CanonicalColumnName(name);
    if (!known(canonical)) {
      throw InputError(FileLinePrefix(file, line) + "unknown column '" + name + "': expected " +
                       known_expected);
    }
    const auto [it, inserted] = seen.emplace(canonical, name);
    if (!inserted) {
      const std::string spelt =
          it->second == name ? "" : " (as '" + it->second + "' and '" + name + "')";
      throw InputError(FileLinePrefix(file, line) + "column '" + canonical + "' appears twice" +
                       spelt + ": expected each column once");
    }
  }
  for (const std::string& column : required) {
    if (!seen.count(column)) {
      throw InputError(FileLinePrefix(file, line) + "missing column '" + column + "': expected " +
                       required_expected);
    }
  }
}

std::map<std::string, std::size_t> IndexHeaderLine(const std::string& text,
                                                   const std::vector<std::string>& columns,
                                                   const std::vector<std::string>& required,
                                                   const std::string& known_expected,
                                                   const std::string& required_expected,
                                                   const std::string& file, long line) {
  const std::vector<std::string> names = SplitCsvLine(text, file, line);
  CheckHeaderColumns(
      names,
      [&](const std::string& name) {
        return std::find(columns.begin(), columns.end(), name) != columns.end();
      },
      required, known_expected, required_expected, file, line);
  std::map<std::string, std::size_t> index;
  for (std::size_t k = 0; k < names.size(); ++k) index.emplace(CanonicalColumnName(names[k]), k);
  return index;
}

}  // namespace terramob
