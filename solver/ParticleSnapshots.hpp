#pragma once
// Particle snapshots readable by ParaView without plug-ins: one HDF5 file
// (written with the HDF5 C library) holding /step_<k>/{position, velocity,
// density, pressure}, and an XDMF file beside it with a temporal collection
// of polyvertex grids. The XDMF file is rewritten after every snapshot, so a
// run that stops early keeps a readable record of what it wrote.

#include "solver/SphSystem.hpp"

#include <string>
#include <vector>

namespace slosh::sph {

class ParticleSnapshots {
 public:
  /// Creates `<base>.h5` and `<base>.xmf` (throws std::runtime_error naming the file).
  explicit ParticleSnapshots(std::string base);
  ~ParticleSnapshots();
  ParticleSnapshots(const ParticleSnapshots&) = delete;
  ParticleSnapshots& operator=(const ParticleSnapshots&) = delete;

  /// Writes the fluid particles of `s` at its current time (tank frame, x = 0).
  void write(const SphSystem& s);
  int count() const { return static_cast<int>(times_.size()); }

 private:
  void write_xdmf() const;
  std::string base_, h5_name_;
  long long file_ = -1;  // hid_t
  std::vector<double> times_;
  std::vector<std::size_t> sizes_;
  std::vector<double> buf_;
};

}  // namespace slosh::sph
