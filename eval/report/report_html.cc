#include "eval/report/report_html.h"

#include <cmark-gfm-core-extensions.h>
#include <cmark-gfm.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "core/atomic_file.h"

namespace seekbench::eval {
namespace {

std::string Slurp(const std::string& path) {
  std::ifstream is(path, std::ios::binary);
  if (!is) throw std::runtime_error("cannot read " + path);
  std::stringstream ss;
  ss << is.rdbuf();
  return ss.str();
}

// GitHub-flavoured Markdown (tables, strikethrough, autolinks) to HTML.
std::string MarkdownToHtml(const std::string& markdown) {
  cmark_gfm_core_extensions_ensure_registered();
  const int options = CMARK_OPT_DEFAULT;
  std::unique_ptr<cmark_parser, decltype(&cmark_parser_free)> parser(cmark_parser_new(options),
                                                                     cmark_parser_free);
  cmark_llist* extensions = nullptr;
  for (const char* name : {"table", "strikethrough", "autolink"}) {
    if (cmark_syntax_extension* ext = cmark_find_syntax_extension(name)) {
      cmark_parser_attach_syntax_extension(parser.get(), ext);
    }
  }
  extensions = cmark_parser_get_syntax_extensions(parser.get());
  cmark_parser_feed(parser.get(), markdown.data(), markdown.size());
  std::unique_ptr<cmark_node, decltype(&cmark_node_free)> doc(cmark_parser_finish(parser.get()),
                                                              cmark_node_free);
  char* html = cmark_render_html(doc.get(), options, extensions);
  std::string out(html);
  free(html);
  return out;
}

// Replaces each <img src="relative.png"> by the file's bytes as a data: URI, and each
// <img src="relative.mp4" ...> by a <video> element holding the file the same way.
std::string EmbedImages(const std::string& html, const std::string& dir) {
  std::string out;
  std::size_t at = 0;
  const std::string key = "<img src=\"";
  while (true) {
    const std::size_t start = html.find(key, at);
    if (start == std::string::npos) break;
    const std::size_t src = start + key.size();
    const std::size_t end = html.find('"', src);
    if (end == std::string::npos) break;
    const std::string path = html.substr(src, end - src);
    const std::string file = dir + "/" + path;
    const bool local =
        path.find("://") == std::string::npos && std::filesystem::is_regular_file(file);
    const bool video = path.size() > 4 && path.compare(path.size() - 4, 4, ".mp4") == 0;
    const std::size_t tag_end = html.find('>', end);
    if (local && video && tag_end != std::string::npos) {
      out.append(html, at, start - at);
      out += "<video controls preload=\"metadata\" src=\"data:video/mp4;base64," +
             Base64(Slurp(file)) + "\"></video>";
      at = tag_end + 1;
      continue;
    }
    out.append(html, at, src - at);
    out += local ? "data:image/png;base64," + Base64(Slurp(file)) : path;
    at = end;
  }
  out.append(html, at, std::string::npos);
  return out;
}

constexpr const char* kStyle = R"css(
body { font-family: system-ui, sans-serif; max-width: 1100px; margin: 2em auto; padding: 0 1em;
       color: #222; line-height: 1.45; }
table { border-collapse: collapse; margin: 1em 0; font-size: 0.9em; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.6em; }
th { background: #f2f2f2; }
tr:nth-child(even) td { background: #fafafa; }
img, video { max-width: 100%; border: 1px solid #ddd; margin: 0.4em 0; }
pre { background: #f6f6f6; padding: 0.6em; overflow-x: auto; font-size: 0.8em; max-height: 24em; }
code { font-size: 0.92em; }
h1, h2 { border-bottom: 1px solid #ddd; padding-bottom: 0.2em; }
)css";

}  // namespace

std::string Base64(const std::string& bytes) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16 |
                       static_cast<unsigned char>(bytes[i + 1]) << 8 |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += kAlphabet[v >> 18 & 63];
    out += kAlphabet[v >> 12 & 63];
    out += kAlphabet[v >> 6 & 63];
    out += kAlphabet[v & 63];
  }
  if (i < bytes.size()) {
    const bool two = i + 1 < bytes.size();
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16 |
                       (two ? static_cast<unsigned char>(bytes[i + 1]) << 8 : 0);
    out += kAlphabet[v >> 18 & 63];
    out += kAlphabet[v >> 12 & 63];
    out += two ? kAlphabet[v >> 6 & 63] : '=';
    out += '=';
  }
  return out;
}

void WriteHtmlReport(const std::string& out_dir) {
  const std::string markdown = Slurp(out_dir + "/report.md");
  std::string title = "seekbench report";
  if (markdown.rfind("# ", 0) == 0) title = markdown.substr(2, markdown.find('\n') - 2);
  const std::string body = EmbedImages(MarkdownToHtml(markdown), out_dir);
  std::ostringstream os;
  os << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>";
  for (char c : title) os << (c == '<' ? "&lt;" : c == '&' ? "&amp;" : std::string(1, c));
  os << "</title>\n<style>" << kStyle << "</style>\n</head>\n<body>\n"
     << body << "</body>\n</html>\n";
  WriteFileAtomically(out_dir + "/report.html", os.str());
}

}  // namespace seekbench::eval
