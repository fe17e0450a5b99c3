#pragma once
/// @file
/// runs.csv's column table, for footfall's own writers that follow it: the
/// CSV header, writer and reader (runs_csv.cpp), the OMPL log's per-run
/// properties (ompl_log.cpp) and Python's rows (bindings/python). A new
/// column is one row of the table in runs_csv.cpp. Not installed.

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "footfall/bench/suite.hpp"

namespace footfall::bench {

/// What a column holds.
enum class ColumnType : std::uint8_t {
  kCount,  ///< a non-negative integer
  kReal,   ///< a number; NaN (an empty field) where there is none
  kFlag,   ///< 0 or 1
  kText,   ///< free text (a name from the suite)
  kName,   ///< one name of an enum's name table (`Column::names`)
};

/// A column's value in a row, by its type: kCount → uint64, kReal → double,
/// kFlag → bool, kText and kName → string.
using ColumnValue = std::variant<std::uint64_t, double, bool, std::string>;

/// How a column appears among the OMPL log's properties for each run; an
/// empty name: not at all (the planner's name carries it, or OMPL has no use).
struct OmplProperty {
  std::string_view name;
  /// INTEGER, REAL, VARCHAR(n) or ENUM. An ENUM's values are the column's
  /// `names` when it has them, else the rows' values in order of first
  /// appearance; the run's entry is its value's index.
  std::string_view type;
};

struct Column {
  std::string_view name;
  ColumnType type;
  /// The row's field.
  ColumnValue (*get)(const RunRow&);
  /// The field as runs.csv writes it.
  std::string (*write)(const RunRow&);
  /// The field from runs.csv's text; `where` names the line and column in errors.
  void (*read)(RunRow&, const std::string& text, const std::string& where);
  /// kName: the enum's names, in enum order.
  std::span<const std::string_view> (*names)(){nullptr};
  bool timing{false};
  OmplProperty ompl{};
};

/// The columns of runs.csv, in order.
std::span<const Column> run_columns();

/// One per-run property of the OMPL log: its name, OMPL type, an ENUM's
/// values and the run's entry.
struct OmplRunProperty {
  std::string name;
  std::string type;
  std::vector<std::string> enum_values;
  std::function<std::string(const RunRow&)> value;
};
/// The OMPL log's per-run properties: runs.csv's columns that have one, in
/// column order, then OMPL's "solved".
std::vector<OmplRunProperty> ompl_run_properties(const std::vector<RunRow>& rows);

}  // namespace footfall::bench
