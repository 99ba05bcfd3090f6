#pragma once
// What the shard, merge and MPI tests share: running the slosh executable,
// and the result files compared bit for bit but for wall_s (each
// frequency's measured wall time, which no two runs share).

#include "ship/TestShips.hpp"

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace slosh::test {

/// The ballast barge at 7 frequencies (shards of 3, 2 and 2), 6 periods each.
inline std::string shard_sweep_args() {
  return data("scenes/barge_ballast.yaml") + " --omega 4.61,5.37,6.14,6.52,7.29,8.06,9.21 --periods 6";
}

/// The exit code of a shell command line (-1 when it did not exit).
inline int exit_code(const std::string& cmd) {
  const int s = std::system(cmd.c_str());
  return WIFEXITED(s) ? WEXITSTATUS(s) : -1;
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline bool file_exists(const std::string& path) { return std::ifstream(path).good(); }

/// The CSV without its wall_s column, byte for byte otherwise (comment lines,
/// "# ...", before the header kept whole).
inline std::string csv_without_wall(const std::string& path) {
  std::istringstream in(read_text(path));
  std::string line, out;
  int wall = -1;
  for (bool header = true; std::getline(in, line);) {
    if (header && line.rfind("#", 0) == 0) {
      out += line + "\n";
      continue;
    }
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream ls(line);
    while (std::getline(ls, cell, ',')) cells.push_back(cell);
    if (header)
      for (std::size_t i = 0; i < cells.size(); ++i)
        if (cells[i] == "wall_s") wall = static_cast<int>(i);
    for (std::size_t i = 0; i < cells.size(); ++i)
      if (static_cast<int>(i) != wall) out += cells[i] + ",";
    out += "\n";
    header = false;
  }
  return out;
}

/// h5dump of the file, every double in hex (exact), without its first line
/// (the file name) and without the wall_s attributes and dataset.
inline std::string h5_without_wall(const std::string& path) {
  const std::string dump = path + ".dump";
  if (exit_code("h5dump -m %a " + path + " > " + dump + " 2>&1") != 0) return "h5dump failed on " + path;
  std::istringstream in(read_text(dump));
  std::string line, out;
  int skip_depth = 0;
  std::getline(in, line);  // HDF5 "path" {
  while (std::getline(in, line)) {
    const bool opens = !line.empty() && line.back() == '{';
    const bool closes = line.find_first_not_of(' ') != std::string::npos && line.substr(line.find_first_not_of(' ')) == "}";
    if (skip_depth > 0) {
      skip_depth += opens ? 1 : closes ? -1 : 0;
      continue;
    }
    if (opens && line.find("\"wall_s\"") != std::string::npos) {
      skip_depth = 1;
      continue;
    }
    out += line + "\n";
  }
  return out;
}

}  // namespace slosh::test
