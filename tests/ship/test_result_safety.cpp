// Issue 12, findings 1, 8, 9 and 11: results are never lost or faked. A full
// disk keeps the previous result and exits 1; the output folder is checked
// (and locked) before anything is computed; SIGTERM/SIGINT remove the
// temporaries, keep the previous result and the finished frequencies as a
// partial set, and exit 143/130; a result set is published with a manifest;
// warnings reach every output; compare's labels are checked; bench exits 1
// when its runs fail.

#include <catch2/catch.hpp>

#include "TestShips.hpp"
#include "apps/OutputFolder.hpp"
#include "apps/ResultFiles.hpp"

#include <dirent.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

using slosh::test::data;
using slosh::test::temp_dir;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// Runs `slosh ARGS` with stdout and stderr to files; returns the exit code (-1: a signal).
int run_slosh(const std::string& args, const std::string& err, const std::string& out = "/dev/null") {
  const std::string cmd = std::string("timeout 120 ") + SLOSH_EXE + " " + args + " >" + out + " 2>" + err;
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// Entries of a folder whose names start with '.' (temporaries, the lock).
std::vector<std::string> hidden_entries(const std::string& dir) {
  std::vector<std::string> out;
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* e = readdir(d)) {
      const std::string n = e->d_name;
      if (n != "." && n != ".." && n[0] == '.') out.push_back(n);
    }
    closedir(d);
  }
  return out;
}

bool exists(const std::string& p) {
  struct stat st {};
  return stat(p.c_str(), &st) == 0;
}

long long_attribute(const std::string& file, const char* name) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(f >= 0);
  long long v = -1;
  const hid_t a = H5Aopen(f, name, H5P_DEFAULT);
  if (a >= 0) {
    H5Aread(a, H5T_NATIVE_LLONG, &v);
    H5Aclose(a);
  }
  H5Fclose(f);
  return static_cast<long>(v);
}

// The ballast barge with the study's protocol: these tests need runs whose
// length --periods sets (with shooting, a sweep marches only its warm-up).
const std::string& scene() {
  static const std::string path = [] {
    const std::string file = temp_dir("study-scene") + "/ballast_study.yaml";
    std::ofstream(file) << "ship: " << data("ships/reference_barge.yaml")
                        << "\nwaves: {steepness: 7.35e-3}\nsweep: {omega: [6.0], periods: 30, protocol: study}\n";
    return file;
  }();
  return path;
}

/// `slosh COMMAND ARGS` run as a child process (pid of slosh itself), for the signal tests.
pid_t start_slosh(const std::string& command, const std::string& args, const std::string& err) {
  const std::string cmd = std::string("exec ") + SLOSH_EXE + " " + command + " " + args + " >/dev/null 2>" + err;
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

int wait_exit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

bool wait_for(const std::function<bool()>& what, double seconds) {
  const auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < seconds) {
    if (what()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

}  // namespace

TEST_CASE("DiskFullKeepsThePreviousResultAndExitsOne", "[cli][output][safety]") {
  const std::string d = temp_dir("full");
  const std::string full = d + "/full";
  mkdir(full.c_str(), 0755);
  if (std::system(("mount -t tmpfs -o size=400k tmpfs " + full + " 2>/dev/null").c_str()) != 0) {
    WARN("SLOSH_TEST_SKIPPED: cannot mount a small tmpfs here (not root?)");
    return;
  }
  struct Unmount {
    std::string p;
    ~Unmount() { std::system(("umount " + p).c_str()); }
  } unmount{full};
  // A first, small sweep fits (about 175 kB); the second (about 335 kB) does not fit beside it.
  REQUIRE(run_slosh("sweep " + scene() + " --omega 6 --out " + full, d + "/err1") == 0);
  const std::string csv = slurp(full + "/sweep.csv"), h5 = slurp(full + "/sweep.h5");
  REQUIRE(csv.size() > 100);
  CHECK(slosh::app::verify_result_set(full, "sweep").empty());

  CHECK(run_slosh("sweep " + scene() + " --omega 6,6.5 --out " + full, d + "/err2") == 1);  // not a crash, not 0
  const std::string err = slurp(d + "/err2");
  CHECK_THAT(err, Catch::Contains("No space left on device") && Catch::Contains("previous result files are unchanged"));
  CHECK_THAT(err, !Catch::Contains("wrote"));
  CHECK(slurp(full + "/sweep.csv") == csv);
  CHECK(slurp(full + "/sweep.h5") == h5);
  CHECK(slosh::app::verify_result_set(full, "sweep").empty());
  CHECK(hidden_entries(full).empty());  // no temporaries, no lock left

  // A run's history does not fit either: the same.
  CHECK(run_slosh("run " + scene() + " --omega 6 --out " + full, d + "/err3") == 1);
  CHECK_FALSE(exists(full + "/run.csv"));
  CHECK(hidden_entries(full).empty());
}

TEST_CASE("SigtermDuringASweepKeepsThePreviousResultAndAMarkedPartialOne", "[cli][output][safety]") {
  const std::string d = temp_dir("sigterm");
  const std::string out = d + "/out";
  REQUIRE(run_slosh("sweep " + scene() + " --omega 6 --out " + out, d + "/err0") == 0);
  const std::string csv = slurp(out + "/sweep.csv"), h5 = slurp(out + "/sweep.h5");

  // 3 long frequencies, one at a time: SIGTERM once the first has finished.
  const pid_t pid = start_slosh("sweep", scene() + " --omega 6,6.5,7 --periods 1500 --jobs 1 --out " + out, d + "/err");
  const bool first_done = wait_for([&] { return slurp(d + "/err").find("sweep 1/3") != std::string::npos; }, 60);
  kill(pid, SIGTERM);
  const int code = wait_exit(pid);
  REQUIRE(first_done);
  CHECK(code == 143);
  CHECK_THAT(slurp(d + "/err"), Catch::Contains("interrupted by SIGTERM"));
  CHECK(slurp(out + "/sweep.csv") == csv);  // the previous result, untouched
  CHECK(slurp(out + "/sweep.h5") == h5);
  CHECK(slosh::app::verify_result_set(out, "sweep").empty());
  CHECK(hidden_entries(out).empty());  // temporaries and lock removed
  // The finished frequency, kept and marked partial.
  const std::string partial = slurp(out + "/sweep.partial.csv");
  CHECK_THAT(partial, Catch::StartsWith("# partial result: interrupted by SIGTERM after 1 of 3 frequencies"));
  CHECK(std::count(partial.begin(), partial.end(), '\n') == 3);  // comment, header, one row
  CHECK(long_attribute(out + "/sweep.partial.h5", "partial") == 1);
  CHECK(slosh::app::verify_result_set(out, "sweep.partial").empty());
  CHECK_THAT(slurp(out + "/sweep.partial.manifest"), Catch::Contains("state partial"));

  // A complete sweep afterwards supersedes the stale partial set.
  REQUIRE(run_slosh("sweep " + scene() + " --omega 6 --out " + out, d + "/err1") == 0);
  CHECK_FALSE(exists(out + "/sweep.partial.csv"));
}

TEST_CASE("SigintBeforeAnyFrequencyFinishedExits130", "[cli][output][safety]") {
  const std::string d = temp_dir("sigint");
  const std::string out = d + "/out";
  REQUIRE(run_slosh("sweep " + scene() + " --omega 6 --out " + out, d + "/err0") == 0);
  const std::string csv = slurp(out + "/sweep.csv");
  const pid_t pid = start_slosh("sweep", scene() + " --omega 6,6.5 --periods 5000 --jobs 2 --out " + out, d + "/err");
  const bool started = wait_for([&] { return exists(out + "/.slosh.lock"); }, 30);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  kill(pid, SIGINT);
  const int code = wait_exit(pid);
  REQUIRE(started);
  CHECK(code == 130);
  CHECK(slurp(out + "/sweep.csv") == csv);
  CHECK(hidden_entries(out).empty());
  CHECK_FALSE(exists(out + "/sweep.partial.csv"));
}

TEST_CASE("SigtermDuringADesignExits143AndKeepsThePreviousDesignFiles", "[cli][output][safety]") {
  const std::string d = temp_dir("sigterm-design");
  const std::string out = d + "/out";
  const std::string tank = data("scenes/barge_case1_multimodal.yaml") + " --omega 5.5,6.0,6.14,6.52,7.0 --confirm off";
  REQUIRE(run_slosh("design " + tank + " --fill-depths 0.05,0.06 --out " + out, d + "/err0") == 0);
  const std::string csv = slurp(out + "/design.csv"), h5 = slurp(out + "/design.h5");
  REQUIRE_FALSE(csv.empty());
  // Twelve candidates one at a time (about a second each): SIGTERM after the first.
  const pid_t pid = start_slosh("design",
                                tank + " --fill-depths 0.040,0.044,0.048,0.052,0.056,0.060,0.064,0.068,0.072,0.076,"
                                       "0.080,0.084 --jobs 1 --out " + out,
                                d + "/err");
  const bool first_done = wait_for([&] { return slurp(d + "/err").find("design 1/12") != std::string::npos; }, 60);
  kill(pid, SIGTERM);
  const int code = wait_exit(pid);
  REQUIRE(first_done);
  CHECK(code == 143);
  CHECK_THAT(slurp(d + "/err"), Catch::Contains("slosh design: interrupted by SIGTERM"));
  CHECK_THAT(slurp(d + "/err"), !Catch::Contains("design 12/12"));  // stopped before the end
  CHECK(slurp(out + "/design.csv") == csv);  // the previous result, untouched
  CHECK(slurp(out + "/design.h5") == h5);
  CHECK(hidden_entries(out).empty());
}

TEST_CASE("ASecondWriterToTheSameOutputFolderIsRefused", "[cli][output][safety]") {
  const std::string d = temp_dir("lock");
  const std::string out = d + "/out";
  {
    const slosh::app::OutputFolder held(out, "test");  // another writer holds the folder
    CHECK(run_slosh("sweep " + scene() + " --omega 6 --out " + out, d + "/err") == 2);
    const std::string err = slurp(d + "/err");
    CHECK_THAT(err, Catch::Contains("another slosh is writing to this folder") && Catch::Contains("slosh test"));
    CHECK_THAT(err, !Catch::Contains("sweep 1/"));  // refused before computing
    CHECK_FALSE(exists(out + "/sweep.csv"));
  }
  CHECK_FALSE(exists(out + "/.slosh.lock"));  // released and removed
  CHECK(run_slosh("sweep " + scene() + " --omega 6 --out " + out, d + "/err2") == 0);
  CHECK(hidden_entries(out).empty());
}

TEST_CASE("TheOutputFolderIsCheckedBeforeComputing", "[cli][output][safety]") {
  const std::string d = temp_dir("outdir");
  std::ofstream(d + "/file") << "x";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {d + "/file", "is not a folder"},
      {d + "/file/sub", "is not a folder"},
      {d + "/" + std::string(300, 'a'), "longer than 255"},
      {"/proc/slosh-no-such-folder", "--out /proc/slosh-no-such-folder"},
      {d + "/bad\tname", "control character"},
  };
  for (const auto& [out, why] : cases) {
    INFO(out);
    CHECK(run_slosh("sweep " + scene() + " --omega 6,6.5 --out '" + out + "'", d + "/err") == 2);
    const std::string err = slurp(d + "/err");
    CHECK_THAT(err, Catch::Contains("--out") && Catch::Contains(why));
    CHECK_THAT(err, !Catch::Contains("sweep 1/"));
  }
  CHECK(run_slosh("run " + scene() + " --omega 6 --out " + d + "/file", d + "/err") == 2);
  CHECK(run_slosh("forced " + data("scenes/barge_case1_multimodal.yaml") + " --omega 5 --amplitude-deg 1 --out " + d +
                  "/file",
              d + "/err") == 2);
}

TEST_CASE("CompareRefusesDuplicateUnsafeAndEmptyLabels", "[cli][output][safety]") {
  const std::string d = temp_dir("labels");
  const std::string two = scene() + " " + scene() + " --omega 6 --out " + d + "/out";
  for (const std::string labels : {"a,a", "../a,b", "a/b,c", ",b", ".a,b"}) {
    INFO(labels);
    CHECK(run_slosh("compare " + two + " --labels '" + labels + "'", d + "/err") == 2);
    CHECK_THAT(slurp(d + "/err"), Catch::Contains("--labels"));
  }
  CHECK(run_slosh("compare " + two, d + "/err") == 2);  // both labelled barge_ballast
  CHECK_THAT(slurp(d + "/err"), Catch::Contains("given twice"));
  CHECK_FALSE(exists(d + "/out"));
  CHECK_FALSE(exists(d + "/a"));
  CHECK(run_slosh("compare " + two + " --labels x,y", d + "/err") == 0);
  CHECK(slosh::app::verify_result_set(d + "/out", "compare").empty());
  CHECK(exists(d + "/out/y/sweep.csv"));
}

TEST_CASE("BenchExitsOneWhenItsRunsFail", "[cli][safety]") {
  const std::string d = temp_dir("bench");
  // Waves too small for the solver: the work guard stops each run within a second.
  std::ofstream(d + "/tiny.yaml") << "ship: " << data("ships/reference_barge.yaml")
                                  << "\ntank: {model: multimodal, breadth: 0.1665, length: 1.0, depth: 0.056, "
                                     "height: 0.098, modes: 11, damping: {viscosity: 4.0e-5}}\n"
                                     "waves: {steepness: 1e-200}\nsweep: {omega: [6.0], periods: 30}\n";
  CHECK(run_slosh("bench " + d + "/tiny.yaml --repeats 1", d + "/err") == 1);
  CHECK_THAT(slurp(d + "/err"), Catch::Contains("failed"));
}

TEST_CASE("RunWarningsReachEveryOutput", "[cli][output][safety]") {
  const std::string d = temp_dir("warn");
  std::ofstream(d + "/x.yaml") << "ship: " << data("ships/reference_barge.yaml")
                               << "\nwaves: {steepness: 7.35e-3}\nhydro: {allow_extrapolation: true}\n"
                                  "sweep: {omega: [9.5], periods: 5}\n";
  const std::string warning = "extrapolated beyond the table";
  REQUIRE(run_slosh("sweep " + d + "/x.yaml --out " + d + "/out", d + "/err") == 0);
  CHECK_THAT(slurp(d + "/err"), Catch::Contains("warning") && Catch::Contains(warning));
  CHECK_THAT(slurp(d + "/out/sweep.csv"), Catch::StartsWith("# warning: omega 9.5: hydrodynamic coefficients " + warning));
  REQUIRE(run_slosh("run " + d + "/x.yaml --omega 9.5 --out " + d + "/out", d + "/err") == 0);
  CHECK_THAT(slurp(d + "/err"), Catch::Contains(warning));
  CHECK_THAT(slurp(d + "/out/run.csv"), Catch::Contains("# warning: hydrodynamic coefficients " + warning));
  CHECK(slosh::app::verify_result_set(d + "/out", "run").empty());
}

TEST_CASE("SphSnapshotsGoUnderOutPerFrequencyOnlyWhenARunStarts", "[cli][output][safety][sph]") {
  // Finding 10: snapshots were written relative to the working directory
  // when the scene loaded (also for a refused command), and with --jobs 2
  // two frequencies wrote the same file and failed the sweep.
  const std::string d = temp_dir("snap");
  std::ofstream(d + "/sph.yaml")
      << "ship: " << data("ships/reference_barge.yaml")
      << "\ntank: {model: sph, breadth: 0.1665, length: 1.0, depth: 0.056, height: 0.098, "
         "sph: {particles: 100, h_over_dx: 1.29, kernel: cubic, walls: ghost, sound_speed: 10, alpha: 0.01, "
         "snapshots: {file: snaps/tank, interval: 0.2}}}\n"
         "waves: {steepness: 7.35e-3}\nsweep: {omega: [7.29, 8.06], periods: 1, analysis_periods: 1}\n";
  const std::string work = d + "/work";
  mkdir(work.c_str(), 0755);
  const std::string in_work = "cd " + work + " && ";
  // Refused after the scene loaded (a frequency outside the table, exit 3): nothing anywhere.
  CHECK(std::system((in_work + SLOSH_EXE + " sweep ../sph.yaml --jobs 2 --omega 100 --out ../out 2>/dev/null").c_str()) != 0);
  CHECK(hidden_entries(work).empty());
  CHECK_FALSE(exists(work + "/snaps"));
  CHECK_FALSE(exists(d + "/out"));
  // Two frequencies at once: both run, each with its own snapshots under --out.
  const int status =
      std::system((in_work + SLOSH_EXE + " sweep ../sph.yaml --jobs 2 --out ../out >/dev/null 2>../err").c_str());
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  INFO(slurp(d + "/err"));
  CHECK_FALSE(exists(work + "/snaps"));
  for (const char* f : {"omega_00", "omega_01"}) {
    CHECK(exists(d + "/out/sweep_snapshots/" + f + "/tank.h5"));
    CHECK(exists(d + "/out/sweep_snapshots/" + f + "/tank.xmf"));
  }
  CHECK(hidden_entries(d + "/out").empty());
}
