// slosh compare --shard K/N and slosh forced --shard K/N, joined by slosh
// merge (issue 15 item 4): the tasks (compare: scene x frequency; forced:
// the frequencies) of shards 1/3, 2/3 and 3/3 merged give the serial run's
// files bit for bit (but wall_s); a missing shard or another run's shard is
// refused, nothing written.

#include "ship/test_shards_support.hpp"

#include <catch2/catch.hpp>

using namespace slosh::test;

namespace {

/// Ballast against the case-1 multimodal tank at 4 frequencies: 8 tasks (3, 3 and 2 per shard).
std::string compare_args() {
  return data("scenes/barge_ballast.yaml") + " " + data("scenes/barge_case1_multimodal.yaml") +
         " --labels ballast,mm --omega 5.37,6.14,6.52,7.29";
}

/// The case-1 multimodal tank alone on the rig at 5 frequencies, 8 periods each.
std::string forced_args() {
  return data("scenes/barge_case1_multimodal.yaml") + " --omega 5,8,11,12,13 --amplitude-deg 1 --periods 8";
}

/// Three case-1 tank depths (the shallowest refused by its model: a failed candidate travels too).
std::string design_args() {
  return data("scenes/barge_case1_multimodal.yaml") + " --fill-depths 0.04,0.056,0.07 --omega 5.76,6.14,6.52 --confirm off";
}

struct Runs {
  std::string dir, exe = SLOSH_EXE, command, args;
  int serial_rc = -1;
  std::vector<int> shard_rc;
  Runs(const std::string& cmd, const std::string& a) : dir(temp_dir("tshards-" + cmd)), command(cmd), args(a) {
    serial_rc = exit_code(exe + " " + cmd + " " + args + " --out " + dir + "/serial > /dev/null 2>&1");
    for (int k = 1; k <= 3; ++k)
      shard_rc.push_back(exit_code(exe + " " + cmd + " " + args + " --shard " + std::to_string(k) + "/3 --out " +
                                   shard(k) + " > /dev/null 2>&1"));
  }
  std::string shard(int k) const { return dir + "/s" + std::to_string(k); }
  int merge(const std::string& dirs, const std::string& out, const std::string& err) const {
    return exit_code(exe + " merge " + dirs + " --out " + out + " > /dev/null 2> " + err);
  }
};

const Runs& compare_runs() {
  static const Runs r("compare", compare_args());
  return r;
}

const Runs& design_runs() {
  static const Runs r("design", design_args());
  return r;
}

const Runs& forced_runs() {
  static const Runs r("forced", forced_args());
  return r;
}

}  // namespace

TEST_CASE("Compare shards 1/3 2/3 3/3 merged give the serial compare files bit for bit", "[shards]") {
  const Runs& r = compare_runs();
  REQUIRE(r.serial_rc == 0);
  REQUIRE(r.shard_rc == std::vector<int>{0, 0, 0});
  CHECK(file_exists(r.shard(2) + "/compare.shard"));
  CHECK_FALSE(file_exists(r.shard(2) + "/compare.csv"));  // a shard writes its record alone
  const std::string out = r.dir + "/merged";
  REQUIRE(r.merge(r.shard(2) + " " + r.shard(3) + " " + r.shard(1), out, r.dir + "/merge.err") == 0);
  const std::string serial = csv_without_wall(r.dir + "/serial/compare.csv");
  REQUIRE(serial.find("mm_reduction") != std::string::npos);
  CHECK(read_text(out + "/compare.csv") == read_text(r.dir + "/serial/compare.csv"));  // no wall time in it
  for (const char* l : {"ballast", "mm"}) {
    INFO(l);
    const std::string one = r.dir + "/serial/" + l + "/sweep.csv";
    REQUIRE(file_exists(one));
    CHECK(csv_without_wall(out + "/" + l + "/sweep.csv") == csv_without_wall(one));
  }
  // The comparison can fail: the two scenes' tables differ.
  CHECK(csv_without_wall(out + "/mm/sweep.csv") != csv_without_wall(out + "/ballast/sweep.csv"));
}

TEST_CASE("Forced shards 1/3 2/3 3/3 merged give the serial forced files bit for bit", "[shards]") {
  const Runs& r = forced_runs();
  REQUIRE(r.serial_rc == 0);
  REQUIRE(r.shard_rc == std::vector<int>{0, 0, 0});
  CHECK_FALSE(file_exists(r.shard(1) + "/forced.csv"));
  const std::string out = r.dir + "/merged";
  REQUIRE(r.merge(r.shard(3) + " " + r.shard(1) + " " + r.shard(2), out, r.dir + "/merge.err") == 0);
  const std::string serial_csv = csv_without_wall(r.dir + "/serial/forced.csv");
  CHECK(csv_without_wall(out + "/forced.csv") == serial_csv);
  const std::string serial_h5 = h5_without_wall(r.dir + "/serial/forced.h5");
  REQUIRE(serial_h5.find("omega_04") != std::string::npos);
  CHECK(h5_without_wall(out + "/forced.h5") == serial_h5);
}

TEST_CASE("Design shards 1/3 2/3 3/3 merged give the serial design files bit for bit", "[shards]") {
  const Runs& r = design_runs();
  REQUIRE(r.serial_rc == 0);
  REQUIRE(r.shard_rc == std::vector<int>{0, 0, 0});
  CHECK_FALSE(file_exists(r.shard(1) + "/design.csv"));
  const std::string out = r.dir + "/merged";
  REQUIRE(r.merge(r.shard(2) + " " + r.shard(1) + " " + r.shard(3), out, r.dir + "/merge.err") == 0);
  const std::string serial = read_text(r.dir + "/serial/design.csv");
  REQUIRE(serial.find("\n0.07,") != std::string::npos);
  CHECK(read_text(out + "/design.csv") == serial);  // no wall time in it
  const std::string serial_h5 = h5_without_wall(r.dir + "/serial/design.h5");
  REQUIRE(serial_h5.find("candidate_02") != std::string::npos);
  CHECK(h5_without_wall(out + "/design.h5") == serial_h5);
}

TEST_CASE("A missing compare or forced shard or one of another run is refused", "[shards]") {
  const Runs& c = compare_runs();
  const Runs& f = forced_runs();
  REQUIRE(c.shard_rc == std::vector<int>{0, 0, 0});
  REQUIRE(f.shard_rc == std::vector<int>{0, 0, 0});
  const std::string out = c.dir + "/short", err = c.dir + "/short.err";
  CHECK(c.merge(c.shard(1) + " " + c.shard(3), out, err) == 3);
  CHECK(read_text(err).find("missing shards") != std::string::npos);
  CHECK(read_text(err).find("shard 2/3: tasks 1, 4, 7") != std::string::npos);
  CHECK_FALSE(file_exists(out + "/compare.csv"));
  CHECK(f.merge(f.shard(1) + " " + f.shard(2), out, err) == 3);
  CHECK(read_text(err).find("shard 3/3: tasks 2") != std::string::npos);
  CHECK_FALSE(file_exists(out + "/forced.csv"));
  // A forced shard among compare shards; a shard of the same scene with other options.
  CHECK(c.merge(c.shard(1) + " " + f.shard(2) + " " + c.shard(3), out, err) == 3);
  CHECK(read_text(err).find("the command differs") != std::string::npos);
  const std::string other = f.dir + "/other2";
  REQUIRE(exit_code(f.exe + " forced " + data("scenes/barge_case1_multimodal.yaml") +
                    " --omega 5,8,11,12,13 --amplitude-deg 2 --periods 8 --shard 2/3 --out " + other +
                    " > /dev/null 2>&1") == 0);
  CHECK(f.merge(f.shard(1) + " " + other + " " + f.shard(3), out, err) == 3);
  CHECK(read_text(err).find("the command line differs") != std::string::npos);
  CHECK_FALSE(file_exists(out + "/forced.csv"));
}
