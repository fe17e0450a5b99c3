// report.html: summary.md rendered as HTML (the subset of Markdown the summary
// writes), its pictures embedded as data URIs.

#include "report.hpp"

#include <algorithm>
#include <cctype>
#include <sstream>
#include <string_view>
#include <vector>

#include "footfall/error.hpp"
#include "footfall/io/markup.hpp"

namespace footfall::bench {

namespace {

constexpr std::string_view kStyle =
    "body{font-family:sans-serif;margin:2em auto;max-width:1200px;padding:0 1em;color:#222;"
    "line-height:1.4}"
    "table{border-collapse:collapse;margin:1em 0;font-variant-numeric:tabular-nums}"
    "th,td{border:1px solid #ccc;padding:3px 8px;text-align:left}"
    "th{background:#f0f0f0}tbody tr:nth-child(even){background:#fafafa}"
    "figure{margin:1.5em 0}img{max-width:100%;height:auto;border:1px solid #ddd}"
    "figcaption{color:#555;font-size:90%}code{background:#f3f3f3;padding:0 3px}";

/// Escaped text with `code` and **bold** as elements.
std::string inline_html(std::string_view s) {
  std::string out;
  bool code = false, bold = false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '`') {
      out += code ? "</code>" : "<code>";
      code = !code;
    } else if (!code && s.substr(i, 2) == "**") {
      out += bold ? "</strong>" : "<strong>";
      bold = !bold;
      ++i;
    } else {
      out += io::markup_escaped(s.substr(i, 1));
    }
  }
  if (code) out += "</code>";
  if (bold) out += "</strong>";
  return out;
}

std::string base64(std::string_view bytes) {
  static constexpr char kDigits[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 3; ++k)
      v = (v << 8U) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0U);
    for (std::size_t k = 0; k < 4; ++k) out += k <= n ? kDigits[(v >> (18 - 6 * k)) & 0x3FU] : '=';
  }
  return out;
}

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> cells_of(std::string_view line) {
  line = trimmed(line);
  if (line.starts_with('|')) line.remove_prefix(1);
  if (line.ends_with('|')) line.remove_suffix(1);
  std::vector<std::string_view> v;
  for (std::size_t start = 0;;) {
    const std::size_t bar = line.find('|', start);
    v.push_back(trimmed(line.substr(start, bar == std::string_view::npos ? bar : bar - start)));
    if (bar == std::string_view::npos) return v;
    start = bar + 1;
  }
}

bool is_separator_row(std::string_view line) {
  return std::all_of(line.begin(), line.end(),
                     [](char c) { return c == '|' || c == '-' || c == ':' || c == ' '; });
}

bool is_plain_png_name(std::string_view name) {
  return name.ends_with(".png") && name.size() > 4 && name.find("..") == std::string_view::npos &&
         std::all_of(name.begin(), name.end(), [](char c) {
           return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
         });
}

std::vector<std::string_view> lines_of(std::string_view text) {
  std::vector<std::string_view> lines;
  while (!text.empty()) {
    const std::size_t nl = text.find('\n');
    lines.push_back(text.substr(0, nl));
    text = nl == std::string_view::npos ? std::string_view() : text.substr(nl + 1);
  }
  return lines;
}

/// "# heading" … "###### heading".
void write_heading(std::ostringstream& o, std::string_view line) {
  const std::size_t level = std::min<std::size_t>(6, line.find_first_not_of('#'));
  o << "<h" << level << ">" << inline_html(trimmed(line.substr(level))) << "</h" << level << ">\n";
}

bool is_image_line(std::string_view line) {
  return line.starts_with("![") && line.ends_with(')') && line.find("](") != std::string::npos;
}

/// "![alt](file.png)": the image, embedded.
void write_image(std::ostringstream& o, std::string_view line,
                 const std::function<std::string(const std::string& file)>& read_image) {
  const std::size_t mid = line.find("](");
  const std::string_view alt = line.substr(2, mid - 2);
  const std::string file(line.substr(mid + 2, line.size() - mid - 3));
  if (!is_plain_png_name(file))
    throw Error("report.html: the summary links '" + file +
                "', which is not a plain .png file name of the folder");
  o << "<figure><img alt=\"" << io::markup_escaped(alt) << "\" src=\"data:image/png;base64,"
    << base64(read_image(file)) << "\"><figcaption>" << io::markup_escaped(file)
    << "</figcaption></figure>\n";
}

/// The table whose header is lines[i]; returns the index of its last line.
std::size_t write_table(std::ostringstream& o, const std::vector<std::string_view>& lines,
                        std::size_t i) {
  o << "<table>\n<thead><tr>";
  for (std::string_view cell : cells_of(trimmed(lines[i])))
    o << "<th>" << inline_html(cell) << "</th>";
  o << "</tr></thead>\n<tbody>\n";
  for (; i + 1 < lines.size() && trimmed(lines[i + 1]).starts_with('|'); ++i) {
    const std::string_view row = trimmed(lines[i + 1]);
    if (is_separator_row(row)) continue;
    o << "<tr>";
    for (std::string_view cell : cells_of(row)) o << "<td>" << inline_html(cell) << "</td>";
    o << "</tr>\n";
  }
  o << "</tbody>\n</table>\n";
  return i;
}

}  // namespace

std::string report_html(const std::string& suite_name, const std::string& summary_md,
                        const std::function<std::string(const std::string& file)>& read_image) {
  const std::vector<std::string_view> lines = lines_of(summary_md);
  std::ostringstream o;
  o << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
    << "<title>footfall suite " << io::markup_escaped(suite_name) << "</title>\n<style>" << kStyle
    << "</style>\n</head>\n<body>\n";
  std::vector<std::string_view> paragraph;
  const auto flush = [&] {
    if (paragraph.empty()) return;
    o << "<p>";
    for (std::size_t k = 0; k < paragraph.size(); ++k)
      o << (k ? " " : "") << inline_html(trimmed(paragraph[k]));
    o << "</p>\n";
    paragraph.clear();
  };
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string_view line = trimmed(lines[i]);
    const bool block =
        line.empty() || line.starts_with('#') || is_image_line(line) || line.starts_with('|');
    if (!block) {
      paragraph.push_back(line);
      continue;
    }
    flush();
    if (line.starts_with('#'))
      write_heading(o, line);
    else if (is_image_line(line))
      write_image(o, line, read_image);
    else if (line.starts_with('|'))
      i = write_table(o, lines, i);
  }
  flush();
  o << "</body>\n</html>\n";
  return o.str();
}

}  // namespace footfall::bench
