#include "footfall/error.hpp"

namespace footfall::detail {

std::string_view next_name(std::string_view& names) {
  int depth = 0;
  std::size_t i = 0;
  for (; i < names.size(); ++i) {
    const char c = names[i];
    if (c == '(' || c == '[' || c == '{' || c == '<') ++depth;
    if (c == ')' || c == ']' || c == '}' || c == '>') --depth;
    if (c == ',' && depth == 0) break;
  }
  std::string_view name = names.substr(0, i);
  names.remove_prefix(i < names.size() ? i + 1 : i);
  while (!names.empty() && names.front() == ' ') names.remove_prefix(1);
  return name;
}

}  // namespace footfall::detail
