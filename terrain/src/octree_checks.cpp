// Checks of an octree file's bytes before OctoMap reads them.

#include "octree_checks.hpp"

#include <cstdlib>
#include <sstream>
#include <utility>
#include <vector>

#include "footfall/error.hpp"
#include "footfall/terrain/terrain.hpp"

namespace footfall::terrain::detail {

namespace {

constexpr int kMaxDepth = 16;  // OcTree's tree_depth

[[noreturn]] void bad_full(const std::string& path, const std::string& what) {
  throw Error("octree file " + quote_name(path) + ": " + what);
}

/// A full (.ot) file's header: checks its first line and id; returns its
/// node count (`size`) and leaves `pos` just after the `data` line.
long long full_header_size(const std::string& path, const std::string& bytes, std::size_t& pos) {
  const auto next_line = [&]() -> std::string_view {
    const std::size_t end = bytes.find('\n', pos);
    if (end == std::string::npos)
      bad_full(path, "not a readable octree (.ot): the header has no 'data' line");
    std::string_view line(bytes.data() + pos, end - pos);
    pos = end + 1;
    return line;
  };
  if (next_line().rfind("# Octomap OcTree file", 0) != 0)
    bad_full(path, "not a readable octree (.ot): wrong first line");
  std::string id;
  long long size = -1;
  for (std::string_view line = next_line(); line != "data"; line = next_line()) {
    if (line.rfind("id ", 0) == 0) id = std::string(line.substr(3));
    if (line.rfind("size ", 0) == 0) {
      const std::string value(line.substr(5));
      char* end = nullptr;
      size = std::strtoll(value.c_str(), &end, 10);
      if (end == value.c_str() || *end != '\0' || size < 0)
        bad_full(path, "not a readable octree (.ot): bad size");
    }
  }
  if (id != "OcTree")
    bad_full(path, "holds a " + (id.empty() ? std::string("tree without an id") : printable(id)) +
                       ", not an occupancy OcTree");
  return size;
}

/// A node stack for walking a tree's stream depth-first without recursion:
/// each entry is (depth, children still to visit, one bit each).
class NodeWalk {
 public:
  /// Records a node at the current depth with these children; false for a
  /// leaf at the deepest level that claims children.
  [[nodiscard]] bool visit(unsigned children) {
    if (children != 0) {
      if (depth_ >= kMaxDepth) return false;
      stack_.emplace_back(depth_, children);
    }
    return true;
  }
  /// Moves to the next child still to visit; false when the tree is done.
  [[nodiscard]] bool next() {
    while (!stack_.empty() && stack_.back().second == 0) stack_.pop_back();
    if (stack_.empty()) return false;
    unsigned& rest = stack_.back().second;
    rest &= rest - 1;  // that child is visited next
    depth_ = stack_.back().first + 1;
    return true;
  }

 private:
  std::vector<std::pair<int, unsigned>> stack_;
  int depth_{0};
};

}  // namespace

void check_full_octree(const std::string& path, const std::string& bytes) {
  std::size_t pos = 0;
  const long long size = full_header_size(path, bytes, pos);
  constexpr std::size_t kNodeBytes = sizeof(float) + 1;
  long long nodes = 0;
  NodeWalk walk;
  do {
    if (bytes.size() - pos < kNodeBytes)
      bad_full(path, "truncated or damaged octree data (.ot): the node stream ends early");
    const auto children = static_cast<unsigned char>(bytes[pos + sizeof(float)]);
    pos += kNodeBytes;
    if (++nodes > size)
      bad_full(path, "truncated or damaged octree data (.ot): more nodes than 'size'");
    if (!walk.visit(children))
      bad_full(path, "truncated or damaged octree data (.ot): a leaf with children");
  } while (walk.next());
  if (nodes != size)
    bad_full(path, "truncated or damaged octree data (.ot): " + std::to_string(nodes) +
                       " nodes, the header says " + std::to_string(size));
}

void check_resolution(const std::string& path, double res) {
  if (res >= kMinResolutionM && res <= kMaxResolutionM) return;
  std::ostringstream m;
  m << "octree file " << quote_name(path) << ": resolution " << res
    << " m is outside the supported " << kMinResolutionM << ".." << kMaxResolutionM << " m";
  throw Error(m.str());
}

std::map<std::string, std::string> read_header(const std::string& path, const std::string& bytes,
                                               std::string_view first, std::size_t& pos,
                                               const char* kind) {
  const auto bad = [&](const std::string& what) {
    throw Error("octree file " + quote_name(path) + ": not a readable " + kind + ": " + what);
  };
  std::map<std::string, std::string> fields;
  pos = 0;
  for (int line_no = 0;; ++line_no) {
    const std::size_t end = bytes.find('\n', pos);
    if (end == std::string::npos) bad("bad header, truncated or damaged data");
    std::string_view line(bytes.data() + pos, end - pos);
    pos = end + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line_no == 0 && line.rfind(first, 0) != 0) bad("bad header, wrong first line");
    if (line == "data") return fields;
    const std::size_t space = line.find(' ');
    if (!line.starts_with('#') && space != std::string_view::npos)
      fields[std::string(line.substr(0, space))] = std::string(line.substr(space + 1));
  }
}

double header_resolution(const std::string& path,
                         const std::map<std::string, std::string>& header) {
  const auto it = header.find("res");
  if (it == header.end())
    throw Error("octree file " + quote_name(path) + ": the header has no 'res'");
  char* end = nullptr;
  const double res = std::strtod(it->second.c_str(), &end);
  if (end == it->second.c_str() || *end != '\0')
    throw Error("octree file " + quote_name(path) + ": resolution " + quote_name(it->second) +
                " is not a number");
  check_resolution(path, res);
  return res;
}

void check_binary_octree(const std::string& path, const std::string& bytes, std::size_t pos) {
  const auto bad = [&](const std::string& what) {
    throw Error("octree file " + quote_name(path) +
                ": not a readable binary octree (.bt): truncated or damaged data (" + what + ")");
  };
  NodeWalk walk;
  do {
    if (bytes.size() - pos < 2) bad("the node stream ends early");
    const auto lo = static_cast<unsigned char>(bytes[pos]);
    const auto hi = static_cast<unsigned char>(bytes[pos + 1]);
    pos += 2;
    unsigned inner = 0;  // the children that have children
    for (unsigned i = 0; i < 4; ++i) {
      if (((lo >> (2 * i)) & 3U) == 3U) inner |= 1U << i;
      if (((hi >> (2 * i)) & 3U) == 3U) inner |= 1U << (i + 4);
    }
    if (!walk.visit(inner)) bad("a leaf with children");
  } while (walk.next());
}

}  // namespace footfall::terrain::detail
