#include "eval/report/markdown.h"

#include <algorithm>
#include <cctype>

namespace seekbench::eval {
namespace {

bool Alnum(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; }

// The longest run of backticks in `text`; with `line_start`, only runs that open a line (after
// up to three spaces, as CommonMark's fences may be indented).
std::size_t LongestBacktickRun(std::string_view text, bool line_start) {
  std::size_t longest = 0;
  std::size_t i = 0;
  while (i < text.size()) {
    std::size_t begin = i;
    if (line_start) {
      while (i < text.size() && text[i] == ' ' && i - begin < 3) ++i;
    }
    std::size_t run = 0;
    while (i < text.size() && text[i] == '`') ++run, ++i;
    longest = std::max(longest, run);
    if (line_start) {
      while (i < text.size() && text[i] != '\n') ++i;
      ++i;
    } else if (run == 0) {
      ++i;
    }
  }
  return longest;
}

}  // namespace

std::string MarkdownText(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      out += ' ';
      continue;
    }
    bool escape = false;
    switch (c) {
      case '\\':
      case '`':
      case '*':
      case '[':
      case ']':
      case '<':
      case '>':
      case '&':
      case '|':
      case '!':
      case '#':
      case '~':
        escape = true;
        break;
      case '_':  // inside a word (thesis_ch8_deliver) it is no emphasis
        escape = i == 0 || i + 1 == text.size() || !Alnum(text[i - 1]) || !Alnum(text[i + 1]);
        break;
      default:
        break;
    }
    if (escape) out += '\\';
    out += c;
  }
  return out;
}

std::string MarkdownCode(std::string_view text) {
  std::string body(text);
  std::replace_if(
      body.begin(), body.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
  const std::string ticks(LongestBacktickRun(body, false) + 1, '`');
  const bool pad = !body.empty() && (body.front() == '`' || body.back() == '`');
  return ticks + (pad ? " " : "") + body + (pad ? " " : "") + ticks;
}

std::string MarkdownFence(std::string_view text) {
  return std::string(std::max<std::size_t>(3, LongestBacktickRun(text, true) + 1), '`');
}

}  // namespace seekbench::eval
