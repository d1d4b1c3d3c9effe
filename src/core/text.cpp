#include "core/text.hpp"

namespace terramob {

std::string TrimBlanks(const std::string& text) {
  const std::size_t begin = text.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos) return "";
  const std::size_t end = text.find_last_not_of(" \t\r\n");
  return text.substr(begin, end - begin + 1);
}

bool HasEdgeBlanks(const std::string& text) {
  return !text.empty() && (IsBlank(text.front()) || IsBlank(text.back()));
}

const std::string& TrimBlanks(const std::string& text, std::string* scratch) {
  if (!HasEdgeBlanks(text)) return text;
  *scratch = TrimBlanks(text);
  return *scratch;
}

bool IsBlankLine(const std::string& text) {
  return text.find_first_not_of(" \t\r") == std::string::npos;
}

}  // namespace terramob
