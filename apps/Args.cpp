#include "apps/Commands.hpp"

#include <chrono>
#include <cmath>
#include <memory>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <new>
#include <sstream>

namespace slosh::app {

namespace {

/// Options whose value is a count: whole decimal integers only ("3.9",
/// "1e3" and "0x10" are refused, never truncated).
bool integer_option(const std::string& name) {
  return name == "periods" || name == "jobs" || name == "repeats" || name == "dof";
}

std::string fmt_bound(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

std::string usage_line(const std::string& command) {
  static const std::map<std::string, std::string> lines = {
      {"run", "usage: slosh run SCENE [--omega W] [--out DIR]"},
      {"sweep", "usage: slosh sweep SCENE [--omega W1,W2,...] [--periods N] [--jobs J] [--out DIR]"},
      {"forced", "usage: slosh forced SCENE [--omega W1,W2,...] [--amplitude-deg A] [--periods N] [--out DIR]"},
      {"compare",
       "usage: slosh compare SCENE1 SCENE2 [...] [--labels L1,L2,...] [--omega W1,...] [--jobs J] [--out DIR]"},
      {"bench", "usage: slosh bench SCENE [--repeats N] [--omega W1,...]"},
      {"hydro", "usage: slosh hydro SHIP_OR_BEM_FILE [--dof 4] [--heading-deg B] [--format F] [--rho R] [--g G] "
                "[--ulen L] [--out DIR]"},
      {"seastate", "usage: slosh seastate SCENE [--hs H] [--tp T] [--gamma G] [--duration S] [--seeds N] [--jobs J] "
                   "[--out DIR]"},
  };
  auto it = lines.find(command);
  return it != lines.end() ? it->second : "usage: slosh " + command + " [options]";
}

// The constructor runs before any command's error handling (main.cpp), so it
// never throws: the first problem is kept and thrown by allow() / allow_many(),
// inside guarded(), as a UsageError (exit 2 with the usage line).
Args::Args(int argc, char** argv) {
  auto problem = [&](const std::string& m) {
    if (error_.empty()) error_ = m;
  };
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      help_ = true;
    } else if (a.rfind("--", 0) == 0) {
      std::string name, value;
      const auto eq = a.find('=');
      if (eq != std::string::npos) {
        name = a.substr(2, eq - 2);
        value = a.substr(eq + 1);
      } else {
        name = a.substr(2);
        if (i + 1 >= argc || std::string(argv[i + 1]).rfind("--", 0) == 0) {
          problem("option " + a + " needs a value");
          continue;
        }
        value = argv[++i];
      }
      if (name.empty()) problem("'" + a + "' is not an option (options are --name VALUE or --name=VALUE)");
      else if (value.empty()) problem("option --" + name + ": expected a value, got an empty one");
      else if (opts_.count(name)) problem("option --" + name + " given twice ('" + opts_[name] + "' and '" + value + "')");
      else opts_[name] = value;
    } else if (a.size() > 1 && a[0] == '-') {
      problem("unknown option '" + a + "' (options are --name VALUE)");
    } else if (a.empty()) {
      problem("an empty argument where a file name was expected");
    } else {
      positional_.push_back(a);
    }
  }
}

void Args::check() const {
  if (!error_.empty()) throw UsageError(error_);
}

void Args::allow(const std::vector<std::string>& names) const {
  allow_many(names, 1);
  if (positional_.size() != 1) throw UsageError("expected exactly one SCENE file");
}

void Args::allow_many(const std::vector<std::string>& names, std::size_t min_positional) const {
  check();
  for (const auto& kv : opts_) {
    bool ok = false;
    for (const auto& n : names) ok = ok || n == kv.first;
    if (!ok) throw UsageError("unknown option --" + kv.first);
  }
  if (positional_.size() < min_positional)
    throw UsageError("expected at least " + std::to_string(min_positional) + " SCENE file(s)");
}

const std::string& Args::scene() const {
  check();
  if (positional_.empty()) throw UsageError("expected a SCENE file");
  return positional_.at(0);
}

std::optional<std::string> Args::get(const std::string& name) const {
  check();
  auto it = opts_.find(name);
  if (it == opts_.end()) return std::nullopt;
  return it->second;
}

std::optional<double> Args::number(const std::string& name, double min, double max) const {
  auto v = get(name);
  if (!v) return std::nullopt;
  const bool integer = integer_option(name);
  double x = 0.0;
  bool ok;
  if (integer) {
    long long k = 0;
    ok = parse_integer(*v, k);
    x = static_cast<double>(k);
  } else {
    ok = parse_number(*v, x);
  }
  if (!ok || !std::isfinite(x) || x < min || x > max)
    throw UsageError("--" + name + ": expected " + (integer ? "an integer" : "a number") + " in [" + fmt_bound(min) +
                     ", " + fmt_bound(max) + "], got '" + *v + "'");
  return x;
}

std::optional<std::vector<double>> Args::numbers(const std::string& name) const {
  auto v = get(name);
  if (!v) return std::nullopt;
  std::vector<double> out;
  std::size_t start = 0;
  while (true) {
    const auto comma = v->find(',', start);
    const std::string cell = v->substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    double x = 0.0;
    if (!parse_number(cell, x) || !(x > 0) || !std::isfinite(x))
      throw UsageError("--" + name + ": expected a comma-separated list of positive numbers, got '" + *v + "'" +
                       " (entry " + std::to_string(out.size() + 1) + ": '" + cell + "')");
    out.push_back(x);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

RollScene load(const std::string& path) {
  try {
    return load_scene(path, tank_registry());
  } catch (const SceneError&) {
    throw;
  } catch (const TankModelError& e) {
    const std::string m = e.what();
    throw SceneError(m.rfind(path, 0) == 0 ? m : path + ": key 'tank': " + m);
  } catch (const std::bad_alloc&) {
    throw;  // not the file's fault
  } catch (const std::exception& e) {
    // A table reader's own complaint (a GZ or hydrodynamic table): input, exit 3.
    throw SceneError(path + ": " + e.what());
  }
}

std::function<void(double, double)> progress_printer(const std::string& what) {
  using clock = std::chrono::steady_clock;
  auto start = std::make_shared<clock::time_point>(clock::now());
  auto last = std::make_shared<clock::time_point>(clock::now());
  return [=](double t, double t_end) {
    const auto now = clock::now();
    if (std::chrono::duration<double>(now - *last).count() < 2.0) return;
    *last = now;
    std::fprintf(stderr, "%s: t = %.4g of %.4g s (%.0f %%), %.0f s elapsed\n", what.c_str(), t, t_end,
                 100 * t / t_end, std::chrono::duration<double>(now - *start).count());
  };
}

std::string scene_yaml(const RollScene& s) {
  YAML::Emitter e;
  e << s.resolved;
  return e.c_str();
}

}  // namespace slosh::app
