#pragma once
// Text from files the user wrote (paths, names, requests, labels) placed in report.md so that
// it reads as the same text in report.html and is never markup there.

#include <string>
#include <string_view>

namespace seekbench::eval {

/// `text` as Markdown inline text: each character CommonMark could read as markup (`\`, `` ` ``,
/// `*`, `_` outside a word, `[`, `]`, `<`, `>`, `&`, `|`, `!`, `#`, `~`) backslash-escaped,
/// control characters as spaces. Safe in a table cell and in a heading.
std::string MarkdownText(std::string_view text);

/// `text` as a Markdown code span, delimited by one backtick more than its longest run of
/// backticks (padded with a space where it starts or ends with one); line breaks as spaces.
std::string MarkdownCode(std::string_view text);

/// A code fence for `text`: three backticks, or one more than the longest run of backticks that
/// opens one of its lines (so no line of it closes the block).
std::string MarkdownFence(std::string_view text);

}  // namespace seekbench::eval
