#pragma once
/// Text helpers shared by the readers and the model's column parsers.

#include <string>

namespace terramob {

/// A blank of TrimBlanks: a space, a tab, a carriage return or a newline.
inline bool IsBlank(char ch) { return ch == ' ' || ch == '\t' || ch == '\r' || ch == '\n'; }

/// `text` without leading and trailing spaces, tabs, carriage returns and newlines.
std::string TrimBlanks(const std::string& text);

/// True when TrimBlanks(text) != text: `text` starts or ends with a blank
/// (a test that copies nothing, for the readers' per-field paths).
bool HasEdgeBlanks(const std::string& text);

/// TrimBlanks(text) without a copy when there is nothing to cut: `text`
/// itself, or the trimmed copy, kept in `*scratch`.
const std::string& TrimBlanks(const std::string& text, std::string* scratch);

/// True when `text` holds only spaces, tabs and carriage returns.
bool IsBlankLine(const std::string& text);

}  // namespace terramob
