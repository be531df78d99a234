#pragma once
/// report.html: report.md rendered by cmark-gfm (GitHub's CommonMark with tables), every
/// image it references embedded as a data: URI, so the one file shows everything offline.

#include <string>

namespace seekbench::eval {

/// Reads `<out_dir>/report.md`, writes `<out_dir>/report.html` atomically.
/// @throws std::runtime_error when a file cannot be read or written.
void WriteHtmlReport(const std::string& out_dir);

/// `bytes` in base64 (RFC 4648, with padding).
std::string Base64(const std::string& bytes);

}  // namespace seekbench::eval
