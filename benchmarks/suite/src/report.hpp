#pragma once
// report.html: the suite's summary as one self-contained web page.

#include <functional>
#include <string>

namespace footfall::bench {

/// The summary's Markdown (summary_markdown: headings, paragraphs, tables,
/// images, `code` and **bold**) as one HTML page with inline CSS, so its
/// numbers are summary.md's. Every image the summary links, by a plain file
/// name ending in .png, is read with `read_image` and embedded as a
/// `data:image/png;base64,` URI: the page needs no other file and no network.
/// @throws Error for a link that is not a plain .png file name, or what
/// `read_image` throws.
std::string report_html(const std::string& suite_name, const std::string& summary_md,
                        const std::function<std::string(const std::string& file)>& read_image);

}  // namespace footfall::bench
