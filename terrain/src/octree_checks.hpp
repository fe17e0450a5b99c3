#pragma once
// Checks of an octree file's bytes before OctoMap reads them (private to
// footfall::terrain; octree_checks.cpp, which needs no OctoMap header).

#include <cstddef>
#include <map>
#include <string>
#include <string_view>

namespace footfall::terrain::detail {

/// Refuses a resolution outside [kMinResolutionM, kMaxResolutionM] before
/// OctoMap builds anything from it: a tiny one makes sampling take days, a
/// huge one overflows the bounds. @throws Error naming `path`.
void check_resolution(const std::string& path, double res);

/// The header lines `key value` (before the `data` line), read from `bytes`;
/// `pos` ends just after the `data` line. @throws Error when the header has
/// no `data` line or the first line is not `first`.
[[nodiscard]] std::map<std::string, std::string> read_header(const std::string& path,
                                                             const std::string& bytes,
                                                             std::string_view first,
                                                             std::size_t& pos, const char* kind);

/// The resolution a header declares. @throws Error when it is missing, not a
/// number or outside the supported range.
double header_resolution(const std::string& path, const std::map<std::string, std::string>& header);

/// Checks a full (.ot) file's structure before OctoMap reads it. OctoMap's
/// reader recurses once per child bit and does not check the stream: a
/// truncated or garbled file makes it read uninitialised child bits and
/// recurse until the stack overflows (found by the ASan run). Here the node
/// stream is walked without recursion: every node is a 4-byte log-odds value
/// and a child-bit byte, no deeper than the tree's 16 levels, and the count
/// must match the header's `size`. @throws Error naming `path`.
void check_full_octree(const std::string& path, const std::string& bytes);

/// Checks a binary (.bt) file's node stream from `pos` before OctoMap reads
/// it, as check_full_octree does for .ot: every node is two bytes of 2-bit
/// child codes (11 = a child with children, read next, depth-first). OctoMap
/// does not notice a stream cut by a byte or two. @throws Error naming `path`.
void check_binary_octree(const std::string& path, const std::string& bytes, std::size_t pos);

}  // namespace footfall::terrain::detail
