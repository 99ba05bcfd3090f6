// Particle snapshots: the HDF5 file holds every snapshot with the particle
// state of its time, and the XDMF file lists them as a temporal collection.

#include "SphTestSupport.hpp"
#include "solver/SphTank.hpp"

#include <catch2/catch.hpp>
#include <hdf5.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace slosh::sph;

TEST_CASE("SPH particle snapshots hold the particle state at each snapshot time", "[sph][snapshots]") {
  const std::string base = "sph_snapshot_test";
  std::vector<double> z_last;
  {
    SphTank tank(sphtest::settings_from_yaml(
        "tank: {breadth: 0.2, length: 1.0, height: 0.2, depth: 0.05,\n"
        "  sph: {particles: 200, integrator: symplectic, snapshots: {file: " + base + ", interval: 0.02}}}\n"));
    slosh::RollMotion a;
    for (int k = 1; k <= 5; ++k) {  // coupling times 0.01 .. 0.05 s: snapshots at 0, 0.02, 0.04 s
      slosh::RollMotion b;
      b.t = 0.01 * k;
      b.phi = 0.01 * b.t;
      b.phi_dot = 0.01;
      tank.advance(a, b);
      a = b;
      if (k == 4) z_last = tank.system().fluid().z;
    }
  }
  const hid_t f = H5Fopen((base + ".h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(f >= 0);
  hsize_t groups = 0;
  H5Gget_num_objs(f, &groups);
  CHECK(groups == 3);
  const hid_t ds = H5Dopen2(f, "/step_2/position", H5P_DEFAULT);
  REQUIRE(ds >= 0);
  std::vector<double> xyz(3 * z_last.size());
  REQUIRE(H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, xyz.data()) >= 0);
  H5Dclose(ds);
  H5Fclose(f);
  bool same = true;
  for (std::size_t i = 0; i < z_last.size(); ++i) same = same && xyz[3 * i + 2] == z_last[i];
  CHECK(same);
  std::ifstream x(base + ".xmf");
  std::stringstream text;
  text << x.rdbuf();
  CHECK(text.str().find("CollectionType=\"Temporal\"") != std::string::npos);
  CHECK(text.str().find("<Time Value=\"0.04\"/>") != std::string::npos);
  std::remove((base + ".h5").c_str());
  std::remove((base + ".xmf").c_str());
}
