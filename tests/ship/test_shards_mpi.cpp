// mpirun -n 3 slosh sweep (issue 15; built only when CMake found MPI): the
// task farm's files are the serial sweep's bit for bit, and a rank killed
// part-way is reported by rank 0 with the frequencies that never came back.

#include "ship/test_shards_support.hpp"

#include <dirent.h>
#include <signal.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include <chrono>
#include <thread>

using namespace slosh::test;

namespace {

// CI runs as root on 2 cores: allowed as root, more ranks than cores.
std::string mpirun(int ranks) {
  return std::string(SLOSH_MPIEXEC) + " --allow-run-as-root --oversubscribe -n " + std::to_string(ranks) + " ";
}

/// The process whose parent is `parent` and whose environment says MPI rank `rank`; 0 if none.
pid_t child_with_rank(pid_t parent, int rank) {
  DIR* d = opendir("/proc");
  if (!d) return 0;
  pid_t found = 0;
  const std::string want = "OMPI_COMM_WORLD_RANK=" + std::to_string(rank);
  while (dirent* e = readdir(d)) {
    const pid_t pid = static_cast<pid_t>(std::atol(e->d_name));
    if (pid <= 0) continue;
    const std::string stat = read_text("/proc/" + std::to_string(pid) + "/stat");
    const auto close = stat.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream rest(stat.substr(close + 2));
    char state;
    long ppid = 0;
    rest >> state >> ppid;
    if (ppid != parent) continue;
    const std::string env = read_text("/proc/" + std::to_string(pid) + "/environ");
    std::istringstream vars(env);
    for (std::string v; std::getline(vars, v, '\0');)
      if (v == want) found = pid;
  }
  closedir(d);
  return found;
}

}  // namespace

TEST_CASE("mpirun -n 3 slosh sweep gives the serial sweep files bit for bit", "[mpi]") {
  const std::string dir = temp_dir("mpi");
  const std::string exe = SLOSH_EXE;
  REQUIRE(exit_code(exe + " sweep " + shard_sweep_args() + " --out " + dir + "/serial > /dev/null 2>&1") == 0);
  const std::string err = dir + "/mpi.err";
  REQUIRE(exit_code(mpirun(3) + exe + " sweep " + shard_sweep_args() + " --out " + dir + "/mpi > /dev/null 2> " + err) ==
          0);
  CHECK(read_text(err).find("MPI task farm, 3 ranks") != std::string::npos);
  CHECK(csv_without_wall(dir + "/mpi/sweep.csv") == csv_without_wall(dir + "/serial/sweep.csv"));
  const std::string serial_h5 = h5_without_wall(dir + "/serial/sweep.h5");
  REQUIRE(serial_h5.find("omega_06") != std::string::npos);
  CHECK(h5_without_wall(dir + "/mpi/sweep.h5") == serial_h5);
}

TEST_CASE("A killed MPI rank is reported with the frequencies rank 0 never received", "[mpi]") {
  const std::string dir = temp_dir("mpi-kill");
  const std::string exe = SLOSH_EXE;
  // Six frequencies of several seconds each (4000 periods marched by the
  // study's protocol, about 3 s on an idle core; shooting would take a
  // fraction of that): rank 1 is killed while it runs one. With 400 periods
  // (0.3 s each) the farm could finish before the kill on an idle machine.
  std::ofstream(dir + "/study.yaml") << "ship: " << data("ships/reference_barge.yaml")
                                     << "\nwaves: {steepness: 7.35e-3}\nsweep: {omega: [6.14], protocol: study}\n";
  const std::string cmd = mpirun(3) + exe + " sweep " + dir + "/study.yaml" +
                          " --omega 4.61,5.37,6.14,6.52,7.29,8.06 --periods 4000 --out " + dir + "/out";
  REQUIRE(exit_code("(" + cmd + " > " + dir + "/out.txt 2> " + dir + "/err.txt & echo $! > " + dir +
                    "/pid; wait $!; echo $? > " + dir + "/rc) > /dev/null 2>&1 &") == 0);
  pid_t launcher = 0, rank1 = 0;
  for (int i = 0; i < 200 && !rank1; ++i) {  // up to 20 s for mpirun to start its ranks
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (!launcher) launcher = static_cast<pid_t>(std::atol(read_text(dir + "/pid").c_str()));
    if (launcher) rank1 = child_with_rank(launcher, 1);
  }
  REQUIRE(rank1 > 0);
  // Let rank 1 start a frequency (the farm's report names what each rank holds).
  for (int i = 0; i < 100 && read_text(dir + "/err.txt").find("MPI task farm") == std::string::npos; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  REQUIRE_FALSE(file_exists(dir + "/rc"));  // still running
  REQUIRE(kill(rank1, SIGKILL) == 0);
  for (int i = 0; i < 600 && !file_exists(dir + "/rc"); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  REQUIRE(file_exists(dir + "/rc"));
  const std::string err = read_text(dir + "/err.txt");
  INFO(err);
  CHECK(std::atoi(read_text(dir + "/rc").c_str()) != 0);
  CHECK(err.find("before rank 0 received every task; missing:") != std::string::npos);
  CHECK(err.find(" rad/s (index ") != std::string::npos);  // the frequency in words
  CHECK(err.find("on rank 1)") != std::string::npos);
  CHECK_FALSE(file_exists(dir + "/out/sweep.csv"));
}

TEST_CASE("mpirun -n 3 slosh compare forced and design give the serial files bit for bit", "[mpi]") {
  const std::string dir = temp_dir("mpi-tasks");
  const std::string exe = SLOSH_EXE;
  // compare: tasks scene x frequency, farmed together.
  const std::string cmp = data("scenes/barge_ballast.yaml") + " " + data("scenes/barge_case1_multimodal.yaml") +
                          " --labels ballast,mm --omega 5.37,6.14,7.29";
  REQUIRE(exit_code(exe + " compare " + cmp + " --out " + dir + "/cs > /dev/null 2>&1") == 0);
  const std::string err = dir + "/mpi.err";
  REQUIRE(exit_code(mpirun(3) + exe + " compare " + cmp + " --out " + dir + "/cm > /dev/null 2> " + err) == 0);
  CHECK(read_text(err).find("MPI task farm, 3 ranks (rank 0 runs tasks too), 6 tasks") != std::string::npos);
  REQUIRE(file_exists(dir + "/cs/compare.csv"));
  CHECK(read_text(dir + "/cm/compare.csv") == read_text(dir + "/cs/compare.csv"));
  for (const char* l : {"ballast", "mm"})
    CHECK(csv_without_wall(dir + "/cm/" + l + "/sweep.csv") == csv_without_wall(dir + "/cs/" + l + "/sweep.csv"));
  // forced: the frequencies.
  const std::string fr = data("scenes/barge_case1_multimodal.yaml") + " --omega 5,8,11,12 --amplitude-deg 1 --periods 6";
  REQUIRE(exit_code(exe + " forced " + fr + " --out " + dir + "/fs > /dev/null 2>&1") == 0);
  REQUIRE(exit_code(mpirun(3) + exe + " forced " + fr + " --out " + dir + "/fm > /dev/null 2>&1") == 0);
  CHECK(csv_without_wall(dir + "/fm/forced.csv") == csv_without_wall(dir + "/fs/forced.csv"));
  const std::string serial_h5 = h5_without_wall(dir + "/fs/forced.h5");
  REQUIRE(serial_h5.find("omega_03") != std::string::npos);
  CHECK(h5_without_wall(dir + "/fm/forced.h5") == serial_h5);
  // design: the candidates.
  const std::string des = data("scenes/barge_case1_multimodal.yaml") +
                          " --fill-depths 0.056,0.07 --omega 6.14,6.52 --confirm off";
  REQUIRE(exit_code(exe + " design " + des + " --out " + dir + "/ds > /dev/null 2>&1") == 0);
  REQUIRE(exit_code(mpirun(3) + exe + " design " + des + " --out " + dir + "/dm > /dev/null 2>&1") == 0);
  REQUIRE(file_exists(dir + "/ds/design.csv"));
  CHECK(read_text(dir + "/dm/design.csv") == read_text(dir + "/ds/design.csv"));
  CHECK(h5_without_wall(dir + "/dm/design.h5") == h5_without_wall(dir + "/ds/design.h5"));
}

TEST_CASE("mpirun -n 3 slosh seastate and a sea-state compare give the serial files bit for bit", "[mpi][seastate]") {
  const std::string dir = temp_dir("mpi-seastate");
  const std::string exe = SLOSH_EXE;
  const std::string ship = data("ships/reference_barge.yaml");
  const std::string sea = "seastate: {spectrum: jonswap, hs: 0.004, tp: 1.0, gamma: 3.3, duration: 4, seeds: 2}\n";
  std::ofstream(dir + "/ballast.yaml") << "ship: " << ship << "\n" << sea;
  std::ofstream(dir + "/case1.yaml") << "ship: " << ship << "\n" << sea
                                     << "tank: {model: multimodal, breadth: 0.1665, length: 1.0, depth: 0.056, "
                                        "height: 0.098, modes: 11, damping: {viscosity: 4.0e-5}}\n";
  // seastate: the seeds.
  const std::string ss = dir + "/ballast.yaml --seeds 4";
  REQUIRE(exit_code(exe + " seastate " + ss + " --out " + dir + "/ss > /dev/null 2>&1") == 0);
  const std::string err = dir + "/mpi.err";
  REQUIRE(exit_code(mpirun(3) + exe + " seastate " + ss + " --out " + dir + "/sm > /dev/null 2> " + err) == 0);
  CHECK(read_text(err).find("MPI task farm, 3 ranks (rank 0 runs tasks too), 4 tasks") != std::string::npos);
  REQUIRE(file_exists(dir + "/ss/seastate.csv"));
  CHECK(read_text(dir + "/sm/seastate.csv") == read_text(dir + "/ss/seastate.csv"));
  const std::string serial_h5 = h5_without_wall(dir + "/ss/seastate.h5");
  REQUIRE(serial_h5.find("seed_003") != std::string::npos);
  CHECK(h5_without_wall(dir + "/sm/seastate.h5") == serial_h5);
  // compare of seastate scenes: scene x seed.
  const std::string cmp = dir + "/ballast.yaml " + dir + "/case1.yaml --labels ballast,mm";
  REQUIRE(exit_code(exe + " compare " + cmp + " --out " + dir + "/cs > /dev/null 2>&1") == 0);
  REQUIRE(exit_code(mpirun(3) + exe + " compare " + cmp + " --out " + dir + "/cm > /dev/null 2>&1") == 0);
  REQUIRE(file_exists(dir + "/cs/seastate_compare.csv"));
  CHECK(read_text(dir + "/cm/seastate_compare.csv") == read_text(dir + "/cs/seastate_compare.csv"));
  for (const char* l : {"ballast", "mm"}) {
    INFO(l);
    CHECK(read_text(dir + "/cm/" + l + "/seastate.csv") == read_text(dir + "/cs/" + l + "/seastate.csv"));
    CHECK(h5_without_wall(dir + "/cm/" + l + "/seastate.h5") == h5_without_wall(dir + "/cs/" + l + "/seastate.h5"));
  }
}
