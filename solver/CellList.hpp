#pragma once
// Cell-linked-list neighbour search (docs/sph.md "Performance and determinism"): square cells of the kernel's
// support / `cells_per_support` on a fixed grid covering the tank plus a
// margin (for ghosts and wall particles); a particle's neighbours lie in the
// (2 reach + 1)^2 cells around its own (reach = cells_per_support). Smaller
// cells than the support test fewer candidates (25 h^2 against 36 h^2 of
// area for a 2h kernel with two cells per support). build() is a stable counting sort, O(N), so
// the neighbour order -- and with it every sum -- is the same whatever the
// number of threads. Cells are numbered line by line: rows (index = cz * ny + cy)
// or columns (index = cy * nz + cz), so the three cells of a line around a
// particle's are one contiguous range. The pair loop cuts the lines into
// bands for its threads (ForceLoop.hpp): columns give a wide, shallow liquid
// many bands, rows a deep one (docs/sph.md "Performance and determinism").

#include "solver/Types.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace slosh::sph {

/// How the cells are numbered: row by row (horizontal lines) or column by column (vertical lines).
enum class CellOrder { Rows, Columns };

class CellList {
 public:
  /// Grid covering [y0, y1] x [z0, z1] for neighbours within `support` (m).
  void configure(Real y0, Real y1, Real z0, Real z1, Real support, int cells_per_support = 2,
                 CellOrder order = CellOrder::Rows);

  /// Sorts n particles by cell; order()[k] is the k-th particle in cell order.
  void build(const Real* y, const Real* z, std::size_t n);

  // Particles outside the grid are put in its edge cells; they are outside the
  // tank and the solver's state check reports them after the step. Inline:
  // called for every particle in every evaluation.
  int cell_y(Real y) const {
    const int c = static_cast<int>(std::floor((y - y0_) * inv_cell_));
    return std::min(std::max(c, 0), ny_ - 1);
  }
  int cell_z(Real z) const {
    const int c = static_cast<int>(std::floor((z - z0_) * inv_cell_));
    return std::min(std::max(c, 0), nz_ - 1);
  }
  CellOrder cell_order() const { return columns_ ? CellOrder::Columns : CellOrder::Rows; }
  int reach() const { return reach_; }
  /// Lines (rows or columns), and cells along each.
  int lines() const { return columns_ ? ny_ : nz_; }
  int line_cells() const { return columns_ ? nz_ : ny_; }
  /// The line of a point, and its cell along the line.
  int line_of(Real y, Real z) const { return columns_ ? cell_y(y) : cell_z(z); }
  int along_of(Real y, Real z) const { return columns_ ? cell_z(z) : cell_y(y); }
  int cell_of(Real y, Real z) const { return line_of(y, z) * line_cells() + along_of(y, z); }

  /// The cell ranges holding every neighbour of a point: lines l0..l1, cells c0..c1 along each.
  void stencil(Real y, Real z, int& c0, int& c1, int& l0, int& l1) const {
    const int l = line_of(y, z), c = along_of(y, z), nl = lines(), nc = line_cells();
    c0 = c - reach_ < 0 ? 0 : c - reach_;
    c1 = c + reach_ > nc - 1 ? nc - 1 : c + reach_;
    l0 = l - reach_ < 0 ? 0 : l - reach_;
    l1 = l + reach_ > nl - 1 ? nl - 1 : l + reach_;
  }
  const std::vector<std::size_t>& order() const { return order_; }
  /// Sorted indices of the cells c0..c1 of line l: [line_begin(c0, l), line_end(c1, l)).
  std::size_t line_begin(int c0, int l) const { return start_[static_cast<std::size_t>(l * line_cells() + c0)]; }
  std::size_t line_end(int c1, int l) const { return start_[static_cast<std::size_t>(l * line_cells() + c1 + 1)]; }
  /// visit(k) for every sorted index k in the stencil of (y, z), line by line
  /// in cell order: every neighbour within the support, and some beyond it
  /// (the caller tests the distance).
  template <class Visit>
  void for_each_near(Real y, Real z, Visit&& visit) const {
    int c0, c1, l0, l1;
    stencil(y, z, c0, c1, l0, l1);
    for (int l = l0; l <= l1; ++l)
      for (std::size_t k = line_begin(c0, l), e = line_end(c1, l); k < e; ++k) visit(k);
  }

 private:
  Real y0_ = 0, z0_ = 0, inv_cell_ = 1;
  int ny_ = 1, nz_ = 1, reach_ = 1;
  bool columns_ = false;
  std::vector<std::size_t> start_;  // size ncells + 1
  std::vector<int> cell_;           // cell of each particle
  std::vector<std::size_t> order_;
  std::vector<std::size_t> fill_;   // scratch of build()
};

}  // namespace slosh::sph
