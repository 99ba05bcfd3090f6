// slosh: command-line front end. No physics here: it parses arguments, loads
// scenes, calls shipdynamics (and through the registry, the tanks), and writes
// results. Exit codes: 0 success, 1 the simulation failed (solver or tank
// model error), 2 bad command line, 3 bad input file (scene, ship, table).

#include "apps/Commands.hpp"

#include <cstdio>
#include <cstring>
#include <string>

namespace {

const char* kUsage =
    "slosh: roll of a ship coupled to the liquid in its tanks\n"
    "\n"
    "usage: slosh COMMAND [options]   (slosh COMMAND --help for details)\n"
    "  run     SCENE [--omega W] [--out DIR]            one time-domain run\n"
    "  sweep   SCENE [--omega W1,W2,..] [--periods N] [--out DIR]\n"
    "                                                   steady roll amplitude against frequency\n"
    "  forced  SCENE [--omega W1,..] [--amplitude-deg A] [--periods N] [--out DIR]\n"
    "                                                   a tank alone in prescribed roll (sloshing rig)\n"
    "  bench   SCENE [--repeats N]                      cost and error of a sweep against a 100x tighter tolerance\n"
    "  compare SCENE1 SCENE2 [...] [--labels L1,L2,..] [--omega W1,..] [--out DIR]\n"
    "                                                   roll amplitude of several scenes side by side\n"
    "  design  SCENE --fill-depths D1,.. [--breadths B1,..] [--model M] [--confirm M] [--out DIR]\n"
    "                                                   anti-roll tank design study (design.csv)\n"
    "  merge   DIR1 DIR2 [...] [--out DIR]              join the shards of a sweep (sweep --shard K/N)\n"
    "  columns TABLE                                    the columns of a result table (sweep.csv, forced.csv, compare.csv)\n"
    "  hydro   SHIP_OR_BEM_FILE [--dof 4] [--rho R] [--g G] [--ulen L] [--out DIR]\n"
    "                                                   the roll coefficients of a ship or BEM file (hydro.csv)\n"
    "  seastate SCENE [--hs H --tp T --gamma G] [--duration S] [--seeds N] [--out DIR]\n"
    "                                                   roll statistics in an irregular sea (seastate.csv)\n"
    "\n"
    "exit codes: 0 success, 1 simulation failed, 2 bad command line, 3 bad input file\n";

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    std::fputs(kUsage, argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  const std::string cmd = argv[1];
  const slosh::app::Args args(argc - 2, argv + 2);
  if (cmd == "run") return slosh::app::cmd_run(args);
  if (cmd == "sweep") return slosh::app::cmd_sweep(args);
  if (cmd == "forced") return slosh::app::cmd_forced(args);
  if (cmd == "bench") return slosh::app::cmd_bench(args);
  if (cmd == "compare") return slosh::app::cmd_compare(args);
  if (cmd == "design") return slosh::app::cmd_design(args);
  if (cmd == "columns") return slosh::app::cmd_columns(args);
  if (cmd == "merge") return slosh::app::cmd_merge(args);
  if (cmd == "hydro") return slosh::app::cmd_hydro(args);
  if (cmd == "seastate") return slosh::app::cmd_seastate(args);
  std::fprintf(stderr, "slosh: unknown command '%s'\n\n%s", cmd.c_str(), kUsage);
  return 2;
}
