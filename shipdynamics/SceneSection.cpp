#include "shipdynamics/SceneSection.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace slosh {

namespace {

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

/// The resolved scene records numbers with 15 significant digits (0.00735,
/// not yaml-cpp's round-trip 0.0073499999999999998).
YAML::Node scalar_node(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.15g", v);
  return YAML::Node(std::string(b));
}

std::string folder_of(const std::string& file) {
  const auto slash = file.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : file.substr(0, slash);
}

std::string scalar_text(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "nothing";
}

}  // namespace

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (min_open ? !(v > min) : !(v >= min)) return false;
  if (max_open ? !(v < max) : !(v <= max)) return false;
  return true;
}

std::string Range::describe() const {
  const bool lo = std::isfinite(min), hi = std::isfinite(max);
  if (lo && hi) return "a number in " + std::string(min_open ? "(" : "[") + fmt(min) + ", " + fmt(max) + (max_open ? ")" : "]");
  if (lo) return std::string("a number ") + (min_open ? "> " : ">= ") + fmt(min);
  if (hi) return std::string("a number ") + (max_open ? "< " : "<= ") + fmt(max);
  return "a finite number";
}

SceneSection SceneSection::load_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw SceneError(path + ": cannot open the file for reading");
  std::stringstream buf;
  buf << in.rdbuf();
  return load_string(buf.str(), path);
}

SceneSection SceneSection::load_string(const std::string& text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw SceneError(file + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  if (!root.IsMap()) throw SceneError(file + ": expected a YAML mapping of keys at the top level");
  return SceneSection(root, file, "");
}

SceneSection::SceneSection(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)),
      file_(std::move(file)),
      path_(std::move(path)),
      used_(std::make_shared<std::set<std::string>>()),
      resolved_(YAML::NodeType::Map) {}

std::string SceneSection::full(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

std::string SceneSection::where(const std::string& key) const {
  int line = -1;
  if (node_.IsMap()) {
    for (const auto& kv : node_) {
      if (kv.first.Scalar() == key) {
        line = kv.first.Mark().line;
        break;
      }
    }
    if (line < 0 && !node_.Mark().is_null()) line = node_.Mark().line;
  }
  return file_ + (line >= 0 ? ":" + std::to_string(line + 1) : std::string()) + ": key '" + full(key) + "'";
}

void SceneSection::fail(const std::string& key, const std::string& what) const {
  throw SceneError(where(key) + ": " + what);
}

bool SceneSection::has(const std::string& key) const { return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull(); }

const YAML::Node SceneSection::get(const std::string& key, bool required) const {
  used_->insert(key);
  if (!has(key)) {
    if (required) fail(key, "is required but missing");
    return YAML::Node();
  }
  return node_[key];
}

double SceneSection::number(const std::string& key, const Range& r, const std::string& unit) {
  const YAML::Node n = get(key, true);
  double v = 0.0;
  bool ok = n.IsScalar();
  if (ok) {
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      ok = false;
    }
  }
  const std::string u = unit.empty() ? "" : " (" + unit + ")";
  if (!ok) fail(key, "expected " + r.describe() + u + ", got " + scalar_text(n));
  if (!r.contains(v)) fail(key, "expected " + r.describe() + u + ", got " + fmt(v));
  resolved_[key] = scalar_node(v);
  return v;
}

double SceneSection::number(const std::string& key, double fallback, const Range& r, const std::string& unit) {
  if (!has(key)) {
    used_->insert(key);
    resolved_[key] = scalar_node(fallback);
    return fallback;
  }
  return number(key, r, unit);
}

int SceneSection::integer(const std::string& key, const Range& r) {
  const YAML::Node n = get(key, true);
  long long v = 0;
  bool ok = n.IsScalar();
  if (ok) {
    try {
      v = n.as<long long>();
    } catch (const YAML::Exception&) {
      ok = false;
    }
  }
  if (!ok) fail(key, "expected an integer, " + r.describe() + ", got " + scalar_text(n));
  if (!r.contains(static_cast<double>(v))) fail(key, "expected an integer, " + r.describe() + ", got " + std::to_string(v));
  resolved_[key] = v;
  return static_cast<int>(v);
}

int SceneSection::integer(const std::string& key, int fallback, const Range& r) {
  if (!has(key)) {
    used_->insert(key);
    resolved_[key] = fallback;
    return fallback;
  }
  return integer(key, r);
}

bool SceneSection::flag(const std::string& key, bool fallback) {
  if (!has(key)) {
    used_->insert(key);
    resolved_[key] = fallback;
    return fallback;
  }
  const YAML::Node n = get(key, true);
  bool v = false;
  bool ok = n.IsScalar();
  if (ok) {
    try {
      v = n.as<bool>();
    } catch (const YAML::Exception&) {
      ok = false;
    }
  }
  if (!ok) fail(key, "expected true or false, got " + scalar_text(n));
  resolved_[key] = v;
  return v;
}

std::string SceneSection::text(const std::string& key) {
  const YAML::Node n = get(key, true);
  if (!n.IsScalar()) fail(key, "expected a text value, got " + scalar_text(n));
  resolved_[key] = n.Scalar();
  return n.Scalar();
}

std::string SceneSection::choice(const std::string& key, const std::vector<std::string>& allowed) {
  const YAML::Node n = get(key, true);
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : " | ") + a;
  if (!n.IsScalar()) fail(key, "expected one of " + list + ", got " + scalar_text(n));
  for (const auto& a : allowed) {
    if (n.Scalar() == a) {
      resolved_[key] = a;
      return a;
    }
  }
  fail(key, "expected one of " + list + ", got '" + n.Scalar() + "'");
}

std::string SceneSection::choice(const std::string& key, const std::vector<std::string>& allowed,
                                 const std::string& fallback) {
  if (!has(key)) {
    used_->insert(key);
    resolved_[key] = fallback;
    return fallback;
  }
  return choice(key, allowed);
}

std::vector<double> SceneSection::numbers(const std::string& key, const Range& r, const std::string& unit) {
  const YAML::Node n = get(key, true);
  const std::string u = unit.empty() ? "" : " (" + unit + ")";
  if (!n.IsSequence() || n.size() == 0) fail(key, "expected a non-empty list of numbers" + u + ", got " + scalar_text(n));
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    double v = 0.0;
    bool ok = n[i].IsScalar();
    if (ok) {
      try {
        v = n[i].as<double>();
      } catch (const YAML::Exception&) {
        ok = false;
      }
    }
    if (!ok || !r.contains(v))
      fail(key, "entry " + std::to_string(i + 1) + ": expected " + r.describe() + u + ", got " +
                    (ok ? fmt(v) : scalar_text(n[i])));
    out.push_back(v);
  }
  YAML::Node seq(YAML::NodeType::Sequence);
  for (double v : out) seq.push_back(scalar_node(v));
  resolved_[key] = seq;
  return out;
}

std::string SceneSection::file_path(const std::string& key) {
  const std::string rel = text(key);
  const std::string p = (!rel.empty() && rel[0] == '/') ? rel : folder_of(file_) + "/" + rel;
  std::ifstream in(p);
  if (!in) fail(key, "cannot open the file '" + p + "' for reading");
  resolved_[key] = p;
  return p;
}

SceneSection SceneSection::section(const std::string& key) {
  const YAML::Node n = get(key, true);
  if (!n.IsMap()) fail(key, "expected a mapping of keys, got " + scalar_text(n));
  SceneSection s(n, file_, full(key));
  resolved_[key] = s.resolved_;
  return s;
}

SceneSection SceneSection::optional_section(const std::string& key) {
  if (!has(key)) {
    used_->insert(key);
    SceneSection s(YAML::Node(YAML::NodeType::Map), file_, full(key));
    resolved_[key] = s.resolved_;
    return s;
  }
  return section(key);
}

void SceneSection::finish() const {
  if (!node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string k = kv.first.Scalar();
    if (!used_->count(k))
      throw SceneError(file_ + ":" + std::to_string(kv.first.Mark().line + 1) + ": key '" + full(k) +
                       "': unknown key (misspelled?) for this section");
  }
}

}  // namespace slosh
