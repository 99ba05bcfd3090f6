#pragma once
// Cell-linked-list neighbour search (sph.md): square cells of the kernel's
// support on a fixed grid covering the tank plus one support of margin (for
// ghosts and wall particles). build() is a stable counting sort, O(N), so
// the neighbour order -- and with it every sum -- is the same whatever the
// number of threads. Cells are numbered row by row (index = cz * ny + cy), so
// the three cells (cy-1..cy+1, cz) of a row are one contiguous range.

#include "solver/Types.hpp"

#include <cstddef>
#include <vector>

namespace slosh::sph {

class CellList {
 public:
  /// Grid covering [y0, y1] x [z0, z1] with cells of side `cell` (m).
  void configure(Real y0, Real y1, Real z0, Real z1, Real cell);

  /// Sorts n particles by cell; order()[k] is the k-th particle in cell order.
  void build(const Real* y, const Real* z, std::size_t n);

  int cell_y(Real y) const;
  int cell_z(Real z) const;
  int cells_y() const { return ny_; }
  int cells_z() const { return nz_; }
  int cell_of(Real y, Real z) const { return cell_z(z) * ny_ + cell_y(y); }

  const std::vector<std::size_t>& order() const { return order_; }
  /// First sorted index of the cells (cy0..cy1, cz): [begin, end).
  std::size_t row_begin(int cy0, int cz) const { return start_[static_cast<std::size_t>(cz * ny_ + cy0)]; }
  std::size_t row_end(int cy1, int cz) const { return start_[static_cast<std::size_t>(cz * ny_ + cy1 + 1)]; }

 private:
  Real y0_ = 0, z0_ = 0, inv_cell_ = 1;
  int ny_ = 1, nz_ = 1;
  std::vector<std::size_t> start_;  // size ncells + 1
  std::vector<int> cell_;           // cell of each particle
  std::vector<std::size_t> order_;
  std::vector<std::size_t> fill_;   // scratch of build()
};

}  // namespace slosh::sph
