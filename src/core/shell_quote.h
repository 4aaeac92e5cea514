// Words of a command a user can paste into a shell.
#pragma once

#include <cctype>
#include <string>

namespace swarmsense {

// `word` as is when it is plain (letters, digits, / . _ - + = : , @ %), else in single quotes.
inline std::string ShellQuote(const std::string& word) {
  bool plain = !word.empty();
  for (char c : word)
    plain = plain && (std::isalnum(static_cast<unsigned char>(c)) ||
                      std::string("/._-+=:,@%").find(c) != std::string::npos);
  if (plain) return word;
  std::string quoted = "'";
  for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace swarmsense
