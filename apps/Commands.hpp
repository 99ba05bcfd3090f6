#pragma once
// The slosh commands and the small argument parser they share.

#include "shipdynamics/Scene.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace slosh::app {

enum ExitCode { kOk = 0, kSimulationFailed = 1, kBadCommandLine = 2, kBadInput = 3 };

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Options of the form --name VALUE (or --name=VALUE) and one positional SCENE.
/// The constructor never throws; a malformed line (an option without its
/// value, an empty value, an option given twice, '-x') is reported by the
/// first allow()/allow_many()/get() as a UsageError.
class Args {
 public:
  Args(int argc, char** argv);
  bool help() const { return help_; }
  /// Checks that only these options were given and exactly one positional.
  void allow(const std::vector<std::string>& names) const;
  /// Like allow(), for commands that take at least min_positional files.
  void allow_many(const std::vector<std::string>& names, std::size_t min_positional) const;
  const std::vector<std::string>& positional() const { return positional_; }
  const std::string& scene() const;
  std::optional<std::string> get(const std::string& name) const;
  std::optional<double> number(const std::string& name, double min, double max) const;
  std::optional<std::vector<double>> numbers(const std::string& name) const;
  std::string out_dir() const { return get("out").value_or("out"); }

 private:
  std::map<std::string, std::string> opts_;
  std::vector<std::string> positional_;
  bool help_ = false;
  std::string error_;  ///< the first problem of the command line, thrown by check()
  void check() const;
};

/// The tanks this build knows, by scene name (none, multimodal, sph).
const TankRegistry& tank_registry();

/// Loads a scene, turning every input problem into a SceneError.
RollScene load(const std::string& path);

int cmd_run(const Args& a);
int cmd_sweep(const Args& a);
int cmd_forced(const Args& a);
int cmd_bench(const Args& a);
int cmd_compare(const Args& a);
int cmd_design(const Args& a);
int cmd_columns(const Args& a);
int cmd_merge(const Args& a);
int cmd_hydro(const Args& a);
int cmd_seastate(const Args& a);

/// Refuses (SceneError naming `key`, the option or scene key that asked for
/// them) frequencies outside the scene's hydrodynamic table.
void check_frequencies(const RollScene& sc, const std::vector<double>& omegas, const std::string& key);

/// The command's usage line ("usage: slosh sweep SCENE [--omega ...] ..."),
/// as in README.md, for the message of every command-line error (exit 2).
std::string usage_line(const std::string& command);

/// Runs body, mapping the project's error types to messages on stderr and
/// exit codes (ErrorHandling.cpp).
int guarded(const char* command, const std::function<int()>& body);

/// A progress line on stderr at most every 2 s of wall time, for long runs.
std::function<void(double, double)> progress_printer(const std::string& what);

/// The resolved scene as YAML text (stored in every HDF5 result).
std::string scene_yaml(const RollScene& s);

}  // namespace slosh::app
