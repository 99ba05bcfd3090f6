// The result files of `slosh run`: every history channel with its unit, the
// resolved scene (defaults included) and the solver statistics, in HDF5; the
// same history in CSV.

#include <catch2/catch.hpp>

#include "TestShips.hpp"

#include <hdf5.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <string>

namespace {

std::string string_attribute(hid_t obj, const char* name) {
  const hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
  REQUIRE(a >= 0);
  const hid_t t = H5Aget_type(a);
  std::string s(H5Tget_size(t), '\0');
  H5Aread(a, t, s.data());
  H5Tclose(t);
  H5Aclose(a);
  return s.c_str();
}

}  // namespace

TEST_CASE("RunWritesHistoriesWithUnitsAndTheResolvedScene", "[cli][output]") {
  const std::string d = slosh::test::temp_dir("out");
  const std::string cmd = std::string(SLOSH_EXE) + " run " + slosh::test::data("scenes/barge_ballast.yaml") +
                          " --omega 6.14 --out " + d + " >/dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 0);

  const hid_t f = H5Fopen((d + "/run.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(f >= 0);
  const std::string scene = string_attribute(f, "scene");
  CHECK_THAT(scene, Catch::Contains("steepness: 0.00735") && Catch::Contains("rtol: 1e-09") &&
                        Catch::Contains("model: none"));  // defaults are recorded too
  const std::pair<const char*, const char*> channels[] = {
      {"t", "s"}, {"phi", "rad"}, {"phi_dot", "rad/s"}, {"phi_ddot", "rad/s^2"}, {"M_add", "N m"},
      {"M_rest", "N m"}, {"M_damp_linear", "N m"}, {"M_damp_quadratic", "N m"}, {"M_wave", "N m"}, {"M_fl", "N m"}};
  hsize_t rows = 0;
  for (const auto& [name, unit] : channels) {
    const hid_t ds = H5Dopen2(f, (std::string("history/") + name).c_str(), H5P_DEFAULT);
    REQUIRE(ds >= 0);
    CHECK(string_attribute(ds, "unit") == unit);
    const hid_t sp = H5Dget_space(ds);
    H5Sget_simple_extent_dims(sp, &rows, nullptr);
    H5Sclose(sp);
    H5Dclose(ds);
  }
  CHECK(rows == 30 * 64 + 1);  // 30 periods, 64 samples each, and t = 0
  long long steps = 0;
  const hid_t a = H5Aopen(f, "solver_steps", H5P_DEFAULT);
  H5Aread(a, H5T_NATIVE_LLONG, &steps);
  H5Aclose(a);
  CHECK(steps > 1000);
  H5Fclose(f);

  std::ifstream csv(d + "/run.csv");
  std::string units, header;
  std::getline(csv, units);
  std::getline(csv, header);
  CHECK_THAT(units, Catch::Contains("phi [rad]"));
  CHECK(header.rfind("t,phi,phi_dot,phi_ddot,M_add,M_rest,M_damp_linear,M_damp_quadratic,M_wave,M_fl", 0) == 0);
}
