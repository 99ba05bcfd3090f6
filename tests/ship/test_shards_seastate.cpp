// slosh seastate --shard K/N and a sea-state slosh compare --shard K/N,
// joined by slosh merge (issue 15 item 4): the seeds (seastate) and scene x
// seed (compare) of shards 1/3, 2/3 and 3/3 merged give the serial run's
// seastate.csv, seastate.h5 and seastate_compare.csv bit for bit (but each
// seed's wall_s); a missing shard or a shard of other options is refused,
// nothing written.

#include "ship/test_shards_support.hpp"

#include <catch2/catch.hpp>

using namespace slosh::test;

namespace {

/// The ballast barge and the case-1 multimodal tank in a small JONSWAP sea
/// near the roll resonance, 4 s records after the 10 s ramp.
struct SeaRuns {
  std::string dir = temp_dir("tshards-seastate"), exe = SLOSH_EXE;
  std::string ballast = dir + "/ballast.yaml", case1 = dir + "/case1.yaml";
  std::string seastate_args = ballast + " --seeds 4";  // 4 seeds: shards of 2, 1 and 1
  std::string compare_args = ballast + " " + case1 + " --labels ballast,mm";  // 2 x 2 seeds: 2, 1 and 1 tasks
  int serial_rc = -1, compare_rc = -1;
  std::vector<int> shard_rc, compare_shard_rc;
  SeaRuns() {
    const std::string ship = data("ships/reference_barge.yaml");
    const std::string sea = "seastate: {spectrum: jonswap, hs: 0.004, tp: 1.0, gamma: 3.3, duration: 4, seeds: 2}\n";
    std::ofstream(ballast) << "ship: " << ship << "\n" << sea;
    std::ofstream(case1) << "ship: " << ship << "\n" << sea
                         << "tank: {model: multimodal, breadth: 0.1665, length: 1.0, depth: 0.056, height: 0.098, "
                            "modes: 11, damping: {viscosity: 4.0e-5}}\n";
    serial_rc = exit_code(exe + " seastate " + seastate_args + " --out " + dir + "/serial > /dev/null 2>&1");
    compare_rc = exit_code(exe + " compare " + compare_args + " --out " + dir + "/cserial > /dev/null 2>&1");
    for (int k = 1; k <= 3; ++k) {
      const std::string s = " --shard " + std::to_string(k) + "/3 --out ";
      shard_rc.push_back(exit_code(exe + " seastate " + seastate_args + s + shard(k) + " > /dev/null 2>&1"));
      compare_shard_rc.push_back(exit_code(exe + " compare " + compare_args + s + cshard(k) + " > /dev/null 2>&1"));
    }
  }
  std::string shard(int k) const { return dir + "/s" + std::to_string(k); }
  std::string cshard(int k) const { return dir + "/c" + std::to_string(k); }
  int merge(const std::string& dirs, const std::string& out, const std::string& err) const {
    return exit_code(exe + " merge " + dirs + " --out " + out + " > /dev/null 2> " + err);
  }
};

const SeaRuns& sea_runs() {
  static const SeaRuns r;
  return r;
}

}  // namespace

TEST_CASE("Seastate shards 1/3 2/3 3/3 merged give the serial seastate files bit for bit", "[shards][seastate]") {
  const SeaRuns& r = sea_runs();
  REQUIRE(r.serial_rc == 0);
  REQUIRE(r.shard_rc == std::vector<int>{0, 0, 0});
  CHECK(file_exists(r.shard(1) + "/seastate.shard"));
  CHECK_FALSE(file_exists(r.shard(1) + "/seastate.csv"));  // a shard writes its record alone
  CHECK_FALSE(file_exists(r.shard(1) + "/seastate.h5"));
  const std::string out = r.dir + "/merged";
  REQUIRE(r.merge(r.shard(3) + " " + r.shard(1) + " " + r.shard(2), out, r.dir + "/merge.err") == 0);
  const std::string serial = read_text(r.dir + "/serial/seastate.csv");
  REQUIRE(serial.find("\nall,") != std::string::npos);
  REQUIRE(serial.find("\n3,") != std::string::npos);  // the 4 seeds, from 0
  CHECK(read_text(out + "/seastate.csv") == serial);  // no wall time in it
  const std::string serial_h5 = h5_without_wall(r.dir + "/serial/seastate.h5");
  REQUIRE(serial_h5.find("seed_003") != std::string::npos);
  REQUIRE(serial_h5.find("roll_spectrum") != std::string::npos);
  CHECK(h5_without_wall(out + "/seastate.h5") == serial_h5);
  // The comparison can fail: the seeds' records differ from one another.
  std::istringstream rows(read_text(out + "/seastate.csv"));
  std::vector<std::string> stats;  // each row without its seed
  for (std::string line; std::getline(rows, line);)
    if (!line.empty() && line[0] != '#') stats.push_back(line.substr(line.find(',')));
  REQUIRE(stats.size() == 6);  // header, 4 seeds, all
  CHECK(stats[1] != stats[2]);
}

TEST_CASE("Sea-state compare shards 1/3 2/3 3/3 merged give the serial compare files bit for bit", "[shards][seastate]") {
  const SeaRuns& r = sea_runs();
  REQUIRE(r.compare_rc == 0);
  REQUIRE(r.compare_shard_rc == std::vector<int>{0, 0, 0});
  CHECK(file_exists(r.cshard(2) + "/compare.shard"));
  CHECK_FALSE(file_exists(r.cshard(2) + "/seastate_compare.csv"));
  const std::string out = r.dir + "/cmerged";
  REQUIRE(r.merge(r.cshard(2) + " " + r.cshard(3) + " " + r.cshard(1), out, r.dir + "/cmerge.err") == 0);
  const std::string serial = read_text(r.dir + "/cserial/seastate_compare.csv");
  REQUIRE(serial.find("mm") != std::string::npos);
  CHECK(read_text(out + "/seastate_compare.csv") == serial);
  for (const char* l : {"ballast", "mm"}) {
    INFO(l);
    const std::string one = r.dir + "/cserial/" + l;
    REQUIRE(file_exists(one + "/seastate.csv"));
    CHECK(read_text(out + "/" + l + "/seastate.csv") == read_text(one + "/seastate.csv"));
    CHECK(h5_without_wall(out + "/" + l + "/seastate.h5") == h5_without_wall(one + "/seastate.h5"));
  }
  // The comparison can fail: the tank changes the roll.
  CHECK(read_text(out + "/mm/seastate.csv") != read_text(out + "/ballast/seastate.csv"));
}

TEST_CASE("A missing seastate shard or one of other options is refused", "[shards][seastate]") {
  const SeaRuns& r = sea_runs();
  REQUIRE(r.shard_rc == std::vector<int>{0, 0, 0});
  REQUIRE(r.compare_shard_rc == std::vector<int>{0, 0, 0});
  const std::string out = r.dir + "/short", err = r.dir + "/short.err";
  CHECK(r.merge(r.shard(1) + " " + r.shard(3), out, err) == 3);
  CHECK(read_text(err).find("missing shards") != std::string::npos);
  CHECK(read_text(err).find("shard 2/3: tasks 1") != std::string::npos);
  CHECK_FALSE(file_exists(out + "/seastate.csv"));
  CHECK(r.merge(r.cshard(2) + " " + r.cshard(3), out, err) == 3);
  CHECK(read_text(err).find("shard 1/3: tasks 0, 3") != std::string::npos);
  CHECK_FALSE(file_exists(out + "/seastate_compare.csv"));
  // A shard given twice; a shard of the same scene in another sea (--hs).
  CHECK(r.merge(r.shard(1) + " " + r.shard(2) + " " + r.shard(2) + " " + r.shard(3), out, err) == 3);
  CHECK(read_text(err).find("given twice") != std::string::npos);
  const std::string other = r.dir + "/other2";
  REQUIRE(exit_code(r.exe + " seastate " + r.seastate_args + " --hs 0.005 --shard 2/3 --out " + other +
                    " > /dev/null 2>&1") == 0);
  CHECK(r.merge(r.shard(1) + " " + other + " " + r.shard(3), out, err) == 3);
  CHECK(read_text(err).find("the command line differs") != std::string::npos);
  CHECK_FALSE(file_exists(out + "/seastate.csv"));
  CHECK_FALSE(file_exists(out + "/seastate.h5"));
}
