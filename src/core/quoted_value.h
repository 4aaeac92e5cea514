// User text inside an error message, kept short and on one line.
//
// A value from a file or the command line can be megabytes long or hold line breaks; a message
// shows at most its first kMaxQuotedChars bytes (cut at a character boundary, then "..."), with
// control characters as '?'. E.g. QuotedValue("many") is 'many'.
#pragma once

#include <cstddef>
#include <string>

namespace swarmsense {

inline constexpr size_t kMaxQuotedChars = 80;  // bytes of user text shown in a message

// `text` cut to kMaxQuotedChars bytes (+ "...") with control characters as '?', unquoted.
inline std::string CappedText(const std::string& text) {
  // cut at a UTF-8 character boundary, never inside a multi-byte character
  size_t keep = text.size();
  if (keep > kMaxQuotedChars) {
    keep = kMaxQuotedChars;
    while (keep > 0 && (static_cast<unsigned char>(text[keep]) & 0xC0) == 0x80) --keep;
  }
  // one line: no tabs, line breaks or other control characters
  std::string shown = text.substr(0, keep);
  for (char& c : shown)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F) c = '?';
  return keep < text.size() ? shown + "..." : shown;
}

// `text` as CappedText shows it, in single quotes (built by appending: GCC 12 warns falsely
// on "'" + ...).
inline std::string QuotedValue(const std::string& text) {
  return std::string(1, '\'').append(CappedText(text)).append(1, '\'');
}

}  // namespace swarmsense
