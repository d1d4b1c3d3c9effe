#pragma once
/// Text helpers shared by every CSV reader (terrain database, units, points,
/// ranges, uncertainty, bevameter and measurement files). The dialect: one
/// header line, fields separated by commas, a field may be enclosed in double
/// quotes to hold commas (with "" for a quote inside it); fields cannot span
/// lines; spaces around unquoted fields are ignored.

#include <string>
#include <vector>

namespace terramob {

/// `text` without leading and trailing spaces, tabs, carriage returns and newlines.
std::string TrimBlanks(const std::string& text);

/// True when `text` holds only spaces, tabs and carriage returns.
bool IsBlankLine(const std::string& text);

/// "FILE:LINE: ", the prefix of a message about one line of a file.
std::string FileLinePrefix(const std::string& file, long line);

/// Splits one CSV line into fields (dialect above). Throws InputError naming
/// `file`, `line` and the column number for an unterminated quoted field, a
/// quote inside an unquoted field, or text after a closing quote.
std::vector<std::string> SplitCsvLine(const std::string& text, const std::string& file, long line);

/// `field` as a CSV field: unchanged, or in double quotes (quotes doubled)
/// when it holds a comma, a quote, leading/trailing spaces or a line break.
/// SplitCsvLine reads it back unchanged.
std::string QuoteCsvField(const std::string& field);

}  // namespace terramob
