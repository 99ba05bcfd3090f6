#pragma once
// The result tables of the commands, each declared once as a list of
// columns (name, unit, meaning, value). The same declaration writes the CSV
// header and rows, the HDF5 `table/` group (one dataset per column with its
// unit and meaning), and the README's output tables (`slosh columns TABLE`
// prints them; a test checks that README.md holds exactly that text).

#include "apps/ResultFiles.hpp"
#include "shipdynamics/ForcedRoll.hpp"
#include "shipdynamics/SeaState.hpp"
#include "shipdynamics/Sweep.hpp"

#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace slosh::app {

/// One column of a table whose rows are built from a Row.
template <class Row>
struct Column {
  std::string name;
  std::string unit;     ///< "" for a dimensionless number, "0/1" for a flag
  std::string meaning;  ///< one line for the README
  std::function<double(const Row&)> value;
  bool integer = false;  ///< printed without a decimal point (counts and flags)
};

template <class Row>
using Table = std::vector<Column<Row>>;

/// sweep.csv (and compare's per-scene sweep.csv): one row per frequency.
const Table<SweepPoint>& sweep_table();

/// forced.csv: one row per frequency (before the per-cycle sensor statistics columns).
struct ForcedRow {
  const ForcedRollResult* result = nullptr;
  double amplitude = 0.0;  ///< rad, the prescribed roll amplitude
  double wall_s = 0.0;
};
const Table<ForcedRow>& forced_table();

/// compare.csv: one row per frequency (index into every scene's sweep), the
/// columns repeated per scene label; the amplitude is sweep.csv's.
struct CompareRow {
  std::size_t i = 0;
  const std::vector<std::vector<SweepPoint>>* all = nullptr;  ///< [scene][frequency]
};
Table<CompareRow> compare_table(const std::vector<std::string>& labels);

/// seastate.csv: one row per seed, then the row `seed = all` (index -1)
/// over every seed (README "Roll in irregular seas").
struct SeaStateRow {
  const SeaStateResult* result = nullptr;
  int index = -1;  ///< the seed's slot; -1: every seed
};
const Table<SeaStateRow>& seastate_table();

/// seastate_compare.csv (slosh compare of seastate scenes): one row per
/// scene, its pooled roll std and the reduction against the first scene.
struct SeaStateCompareRow {
  int index = 0;  ///< the scene's position on the command line
  const SeaStateResult* result = nullptr;
  const SeaStateResult* first = nullptr;
};
const Table<SeaStateCompareRow>& seastate_compare_table();
/// The pooled roll std of every seed, sqrt(mean of the per-seed variances) (rad).
double pooled_roll_std(const SeaStateResult& r);

/// The CSV of a table (atomic write).
template <class Row>
CsvTable csv_of(const Table<Row>& table, const std::vector<Row>& rows) {
  CsvTable csv;
  for (const auto& c : table) csv.header.push_back(c.name);
  for (const Row& r : rows) {
    std::vector<std::string> cells;
    for (const auto& c : table) {
      const double v = c.value(r);
      cells.push_back(c.integer && std::isfinite(v) ? std::to_string(static_cast<long long>(v)) : num(v));
    }
    csv.add(cells);
  }
  return csv;
}

/// The table as datasets of group `where` (one per column, with `unit` and `meaning`).
template <class Row>
void write_table(H5Writer& w, hid_t where, const Table<Row>& table, const std::vector<Row>& rows) {
  for (const auto& c : table) {
    std::vector<double> v;
    for (const Row& r : rows) v.push_back(c.value(r));
    w.dataset(where, c.name, v, c.unit, c.meaning);
  }
}

/// The README's markdown table of a result table (`| column | unit | meaning |`).
template <class Row>
std::string markdown_of(const Table<Row>& table) {
  std::string s = "| column | unit | meaning |\n|---|---|---|\n";
  for (const auto& c : table)
    s += "| `" + c.name + "` | " + (c.unit.empty() ? "-" : c.unit) + " | " + c.meaning + " |\n";
  return s;
}

/// Names of the tables `slosh columns` knows, and their markdown.
std::vector<std::string> table_names();
std::string table_markdown(const std::string& name);

}  // namespace slosh::app
