// The built-in page template, built from page/plan_page.html with three.js
// inlined (make_page.mjs), is assembled into the library as it is: the
// assembler's .incbin reads the file named by FOOTFALL_VIEWER_PAGE (a string
// literal the build defines; the object depends on the file).
#include <cstddef>

#include "footfall/viewer/plan_page.hpp"

extern "C" {
extern const char footfall_viewer_page_begin[];
extern const char footfall_viewer_page_end[];
}

asm(".section .rodata\n"
    ".global footfall_viewer_page_begin\n"
    ".global footfall_viewer_page_end\n"
    ".hidden footfall_viewer_page_begin\n"
    ".hidden footfall_viewer_page_end\n"
    "footfall_viewer_page_begin:\n"
    ".incbin \"" FOOTFALL_VIEWER_PAGE
    "\"\n"
    "footfall_viewer_page_end:\n"
    ".previous\n");

namespace footfall::viewer {

std::string_view builtin_page_template() {
  return {footfall_viewer_page_begin,
          static_cast<std::size_t>(footfall_viewer_page_end - footfall_viewer_page_begin)};
}

}  // namespace footfall::viewer
