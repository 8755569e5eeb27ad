#include "parameters.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <fstream>
#include <sstream>

#include "error.hpp"

namespace eoskit {

namespace {

void split_key(const std::string &key, std::string &section, std::string &name) {
  const auto colon = key.find(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == key.size())
    throw Error(EOS_EINVAL, "parameter key '" + key + "' is not of the form Section:key");
  section = key.substr(0, colon);
  name = key.substr(colon + 1);
}

}  // namespace

Parameters::Parameters() : file_("(defaults)") {}

/* eos_init builds materials concurrently and every builder reads the
 * parameters; yaml-cpp promises nothing about concurrent reads, so every
 * public method holds one process-wide (recursive: getters call lookup) lock. */
namespace {
struct ParamsLock {
  static std::recursive_mutex &mutex() {
    static std::recursive_mutex m;
    return m;
  }
  std::lock_guard<std::recursive_mutex> guard{mutex()};
};
}  // namespace

Parameters Parameters::from_string(const std::string &text, const std::string &name) {
  Parameters p;
  p.file_ = name;
  try {
    p.root_ = YAML::Load(text);
  } catch (const YAML::ParserException &e) {
    throw Error(EOS_EPARSE, name + ":" + std::to_string(e.mark.line + 1) +
                                ": not a valid YAML parameter file: " + e.msg);
  }
  if (p.root_.IsNull()) p.root_ = YAML::Node(YAML::NodeType::Map);
  if (!p.root_.IsMap())
    throw Error(EOS_EPARSE, name + ": expected a YAML map of sections (Section: key: value)");
  return p;
}

Parameters Parameters::from_pairs(const std::vector<std::pair<std::string, std::string>> &pairs,
                                  const std::string &name) {
  Parameters p;
  p.file_ = name;
  p.root_ = YAML::Node(YAML::NodeType::Map);
  for (const auto &kv : pairs) {
    std::string section, key;
    split_key(kv.first, section, key);
    const YAML::Node &root = p.root_;
    if (root[section] && root[section][key])
      throw Error(EOS_EINVAL, name + ": parameter " + kv.first +
                                  " is given twice (expected each key once)");
    p.root_[section][key] = kv.second;
  }
  return p;
}

Parameters Parameters::from_file(const std::string &path) {
  std::ifstream in(path);
  if (!in)
    throw Error(EOS_EFILE, path + ": cannot open the parameter file (" +
                               std::strerror(errno) + ")");
  std::stringstream text;
  text << in.rdbuf();
  return from_string(text.str(), path);
}

std::optional<YAML::Node> Parameters::lookup(const std::string &key) const {
  const ParamsLock lock;
  std::string section, name;
  split_key(key, section, name);
  if (!root_.IsMap()) return std::nullopt;
  const YAML::Node sec = root_[section];
  if (!sec || !sec.IsMap()) return std::nullopt;
  const YAML::Node value = sec[name];
  if (!value) return std::nullopt;
  read_.insert(key);
  return value;
}

bool Parameters::was_read(const std::string &key) const {
  const ParamsLock lock;
  return read_.count(key) != 0;
}

bool Parameters::has_section(const std::string &section) const {
  const ParamsLock lock;
  return root_.IsMap() && root_[section] && root_[section].IsMap();
}

bool Parameters::has(const std::string &key) const {
  const ParamsLock lock;
  return lookup(key).has_value();
}

std::vector<std::string> Parameters::keys(const std::string &section) const {
  const ParamsLock lock;
  std::vector<std::string> out;
  if (!has_section(section)) return out;
  for (const auto &kv : root_[section]) out.push_back(kv.first.as<std::string>());
  return out;
}

std::string Parameters::raw(const YAML::Node &node) const {
  const ParamsLock lock;
  if (node.IsScalar()) return node.Scalar();
  std::stringstream s;
  s << node;
  return s.str();
}

std::string Parameters::where(const std::string &key) const {
  const ParamsLock lock;
  const auto node = lookup(key);
  std::string out = file_;
  if (node) {
    if (node->Mark().line >= 0) out += ":" + std::to_string(node->Mark().line + 1);
    out += ": " + key + " = '" + raw(*node) + "'";
  } else {
    out += ": " + key;
  }
  return out;
}

void Parameters::invalid(const std::string &key, const std::string &problem,
                         const char *expected) const {
  const ParamsLock lock;
  throw Error(EOS_EINVAL, where(key) + ": " + problem + " (expected " + expected + ")");
}

double Parameters::get_double(const std::string &key, const char *expected) const {
  const ParamsLock lock;
  const auto node = lookup(key);
  if (!node)
    throw Error(EOS_EINVAL, file_ + ": missing required parameter " + key + " (expected " +
                                expected + ")");
  if (!node->IsScalar()) invalid(key, "not a number", expected);
  const std::string &text = node->Scalar();
  errno = 0;
  char *end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end == text.c_str() || *end != '\0')
    invalid(key, "not a number", expected);
  if (!std::isfinite(v) || errno == ERANGE) invalid(key, "not a finite number", expected);
  return v;
}

double Parameters::get_double(const std::string &key, double fallback,
                              const char *expected) const {
  const ParamsLock lock;
  return has(key) ? get_double(key, expected) : fallback;
}

double Parameters::get_positive(const std::string &key, const char *expected) const {
  const ParamsLock lock;
  const double v = get_double(key, expected);
  if (!(v > 0.)) invalid(key, "not positive", expected);
  return v;
}

double Parameters::get_positive(const std::string &key, double fallback,
                                const char *expected) const {
  const ParamsLock lock;
  return has(key) ? get_positive(key, expected) : fallback;
}

long Parameters::get_int(const std::string &key, long fallback, const char *expected) const {
  const ParamsLock lock;
  if (!has(key)) return fallback;
  const auto node = lookup(key);
  if (!node->IsScalar()) invalid(key, "not an integer", expected);
  const std::string &text = node->Scalar();
  errno = 0;
  char *end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE) invalid(key, "not an integer", expected);
  return v;
}

bool Parameters::get_flag(const std::string &key, bool fallback) const {
  const ParamsLock lock;
  if (!has(key)) return fallback;
  const std::string v = lookup(key)->IsScalar() ? lookup(key)->Scalar() : "";
  if (v == "1" || v == "true" || v == "True" || v == "yes") return true;
  if (v == "0" || v == "false" || v == "False" || v == "no") return false;
  invalid(key, "not a flag", "0 or 1");
}

std::string Parameters::get_string(const std::string &key, const char *expected) const {
  const ParamsLock lock;
  const auto node = lookup(key);
  if (!node)
    throw Error(EOS_EINVAL, file_ + ": missing required parameter " + key + " (expected " +
                                expected + ")");
  if (!node->IsScalar() || node->Scalar().empty()) invalid(key, "not a string", expected);
  return node->Scalar();
}

std::string Parameters::get_string(const std::string &key, const std::string &fallback,
                                   const char *expected) const {
  const ParamsLock lock;
  return has(key) ? get_string(key, expected) : fallback;
}

std::string Parameters::dump() const {
  const ParamsLock lock;
  std::stringstream s;
  s << root_;
  return s.str();
}

}  // namespace eoskit
