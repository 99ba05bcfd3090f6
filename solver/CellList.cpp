#include "solver/CellList.hpp"

#include <algorithm>
#include <cmath>

namespace slosh::sph {

void CellList::configure(Real y0, Real y1, Real z0, Real z1, Real support, int cells_per_support, CellOrder order) {
  const Real cell = support / cells_per_support;
  reach_ = cells_per_support;
  columns_ = order == CellOrder::Columns;
  y0_ = y0;
  z0_ = z0;
  inv_cell_ = 1.0 / cell;
  ny_ = std::max(1, static_cast<int>(std::ceil((y1 - y0) * inv_cell_)));
  nz_ = std::max(1, static_cast<int>(std::ceil((z1 - z0) * inv_cell_)));
  start_.assign(static_cast<std::size_t>(ny_ * nz_) + 1, 0);
}

void CellList::build(const Real* y, const Real* z, std::size_t n) {
  cell_.resize(n);
  order_.resize(n);
  std::fill(start_.begin(), start_.end(), 0);
  for (std::size_t i = 0; i < n; ++i) {
    cell_[i] = cell_of(y[i], z[i]);
    ++start_[static_cast<std::size_t>(cell_[i]) + 1];
  }
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  // Stable placement: `fill` walks each cell from its start.
  std::vector<std::size_t>& fill = fill_;
  fill.assign(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) order_[fill[static_cast<std::size_t>(cell_[i])]++] = i;
}

}  // namespace slosh::sph
