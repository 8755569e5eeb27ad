/* SPDX-License-Identifier: LGPL-3.0-or-later */
#include "parameters.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <unordered_map>

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include "error.hpp"

namespace eoskit {

namespace {

enum class Kind { null, scalar, sequence, map };

void split_key(const std::string &key, std::string &section, std::string &name) {
  const auto colon = key.find(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == key.size())
    throw Error(EOS_EINVAL, "parameter key '" + key + "' is not of the form Section:key");
  section = key.substr(0, colon);
  name = key.substr(colon + 1);
}

}  // namespace

struct Parameters::Item {
  std::string key;  /* "Section:name" */
  std::string text; /* the scalar, or a sequence or map in flow style */
  int line;
  Kind kind;
};

struct Parameters::Reads {
  std::mutex mutex;
  std::set<std::string> keys;
};

struct Parameters::Data {
  struct Section {
    std::string name;
    std::string text; /* a scalar or sequence written where a map belongs */
    int line;
    Kind kind;
    std::vector<size_t> items;
  };
  std::vector<Section> sections;
  std::unordered_map<std::string, size_t> section_index;
  std::vector<Item> items;
  std::unordered_map<std::string, size_t> item_index;
};

namespace {

using Section = Parameters::Data::Section;

/* Builds Parameters::Data from yaml-cpp's parser events: the root map's keys
 * are the sections, their keys the parameters; a sequence or a map below a
 * key is kept as its flow-style text.  Only aliases of scalars are resolved
 * (SWIFT's own parser knows no aliases at all). */
class Builder final : public YAML::EventHandler {
 public:
  Builder(Parameters::Data &d, const std::string &file) : d_(d), file_(file) {}

  void OnDocumentStart(const YAML::Mark &) override {}
  void OnDocumentEnd() override {}

  void OnNull(const YAML::Mark &m, YAML::anchor_t a) override {
    if (capture_) {
      *capture_ << YAML::Null;
      return;
    }
    if (a != YAML::NullAnchor) anchors_[a] = "";
    value(m, Kind::null, "");
  }
  void OnScalar(const YAML::Mark &m, const std::string &, YAML::anchor_t a,
                const std::string &v) override {
    if (a != YAML::NullAnchor) anchors_[a] = v;
    if (capture_) {
      *capture_ << v;
      return;
    }
    value(m, Kind::scalar, v);
  }
  void OnAlias(const YAML::Mark &m, YAML::anchor_t a) override {
    const auto it = anchors_.find(a);
    if (it == anchors_.end())
      fail(m, "an alias (*name) of a sequence or a map (expected the value written out)");
    if (capture_) {
      *capture_ << it->second;
      return;
    }
    value(m, Kind::scalar, it->second);
  }
  void OnSequenceStart(const YAML::Mark &m, const std::string &, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    if (!capture_) begin_capture(m, Kind::sequence);
    ++capture_depth_;
    *capture_ << YAML::Flow << YAML::BeginSeq;
  }
  void OnSequenceEnd() override {
    *capture_ << YAML::EndSeq;
    if (--capture_depth_ == 0) end_capture();
  }
  void OnMapStart(const YAML::Mark &m, const std::string &, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    if (capture_) {
      ++capture_depth_;
      *capture_ << YAML::Flow << YAML::BeginMap;
      return;
    }
    if (level_ == 0) {
      level_ = 1;
      key_next_ = true;
      return;
    }
    if (level_ == 1 && !key_next_) { /* a section */
      d_.sections.back().kind = Kind::map;
      level_ = 2;
      key_next_ = true;
      return;
    }
    if (level_ == 2 && !key_next_) { /* a map below a key: kept as text */
      begin_capture(m, Kind::map);
      ++capture_depth_;
      *capture_ << YAML::Flow << YAML::BeginMap;
      return;
    }
    fail(m, "a map used as a key (expected a plain name)");
  }
  void OnMapEnd() override {
    if (capture_) {
      *capture_ << YAML::EndMap;
      if (--capture_depth_ == 0) end_capture();
      return;
    }
    --level_;
    key_next_ = true;
  }

 private:
  [[noreturn]] void fail(const YAML::Mark &m, const std::string &what) const {
    throw Error(EOS_EPARSE, file_ + ":" + std::to_string(m.line + 1) + ": " + what);
  }

  /* A scalar or null event outside a captured value. */
  void value(const YAML::Mark &m, Kind kind, const std::string &text) {
    const int line = m.line + 1;
    if (level_ == 0) {
      if (kind == Kind::null) return; /* an empty document */
      fail(m, "expected a YAML map of sections (Section: key: value)");
    }
    if (key_next_) {
      if (kind == Kind::null) fail(m, "an empty name (expected Section: or key:)");
      key_next_ = false;
      if (level_ == 1) {
        const auto [it, fresh] = d_.section_index.emplace(text, d_.sections.size());
        if (!fresh)
          fail(m, "section " + text + ": appears twice (first at line " +
                      std::to_string(d_.sections[it->second].line) +
                      "; expected each section once: merge them)");
        d_.sections.push_back(Section{text, "", line, Kind::null, {}});
      } else {
        Section &s = d_.sections.back();
        std::string key = s.name + ":" + text;
        const auto [it, fresh] = d_.item_index.emplace(key, d_.items.size());
        if (!fresh)
          fail(m, "key " + key + ": appears twice (first at line " +
                      std::to_string(d_.items[it->second].line) +
                      "; expected each key once per section)");
        s.items.push_back(d_.items.size());
        d_.items.push_back(Parameters::Item{std::move(key), "", line, Kind::null});
      }
      return;
    }
    key_next_ = true;
    if (level_ == 1) {
      d_.sections.back().kind = kind;
      d_.sections.back().text = text;
    } else {
      d_.items.back().kind = kind;
      d_.items.back().text = text;
    }
  }

  void begin_capture(const YAML::Mark &m, Kind kind) {
    if (level_ == 0) fail(m, "expected a YAML map of sections (Section: key: value)");
    if (key_next_) fail(m, "a sequence or a map used as a key (expected a plain name)");
    capture_ = std::make_unique<YAML::Emitter>();
    capture_kind_ = kind;
    capture_depth_ = 0;
  }
  void end_capture() {
    const std::string text = capture_->good() ? capture_->c_str() : "";
    key_next_ = true;
    if (level_ == 1) {
      d_.sections.back().kind = capture_kind_;
      d_.sections.back().text = text;
    } else {
      d_.items.back().kind = capture_kind_;
      d_.items.back().text = text;
    }
    capture_.reset();
  }

  Parameters::Data &d_;
  const std::string &file_;
  int level_ = 0;        /* 0: outside the root map, 1: in it, 2: in a section */
  bool key_next_ = true; /* the next node of the current map is a key */
  std::unique_ptr<YAML::Emitter> capture_; /* the flow text of a value being read */
  Kind capture_kind_ = Kind::null;
  int capture_depth_ = 0;
  std::unordered_map<YAML::anchor_t, std::string> anchors_;
};

const char *kind_name(Kind k) {
  switch (k) {
    case Kind::null: return "empty";
    case Kind::scalar: return "a scalar";
    case Kind::sequence: return "a sequence";
    case Kind::map: return "a map";
  }
  return "?";
}

/* A section read as "Section:key" must be a map (or empty). */
void require_map(const std::string &file, const Section &s) {
  if (s.kind == Kind::map || s.kind == Kind::null) return;
  throw Error(EOS_EINVAL, file + ":" + std::to_string(s.line) + ": " + s.name + " = '" + s.text +
                              "' is " + kind_name(s.kind) + ", not a section (expected '" +
                              s.name + ":' followed by indented 'key: value' lines)");
}

const std::shared_ptr<const Parameters::Data> &empty_data() {
  static const auto d = std::make_shared<const Parameters::Data>();
  return d;
}

}  // namespace

Parameters::Parameters()
    : file_("(defaults)"), d_(empty_data()), read_(std::make_shared<Reads>()) {}

Parameters Parameters::from_string(const std::string &text, const std::string &name) {
  Parameters p;
  p.file_ = name;
  auto d = std::make_shared<Data>();
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    Builder builder(*d, p.file_);
    if (parser.HandleNextDocument(builder)) {
      struct Second final : YAML::EventHandler {
        int line = 0;
        void OnDocumentStart(const YAML::Mark &m) override { line = m.line + 1; }
        void OnDocumentEnd() override {}
        void OnNull(const YAML::Mark &, YAML::anchor_t) override {}
        void OnAlias(const YAML::Mark &, YAML::anchor_t) override {}
        void OnScalar(const YAML::Mark &, const std::string &, YAML::anchor_t,
                      const std::string &) override {}
        void OnSequenceStart(const YAML::Mark &, const std::string &, YAML::anchor_t,
                             YAML::EmitterStyle::value) override {}
        void OnSequenceEnd() override {}
        void OnMapStart(const YAML::Mark &, const std::string &, YAML::anchor_t,
                        YAML::EmitterStyle::value) override {}
        void OnMapEnd() override {}
      } second;
      if (parser.HandleNextDocument(second))
        throw Error(EOS_EPARSE, name + ":" + std::to_string(second.line) +
                                    ": a second YAML document (expected one: no '---' "
                                    "between sections)");
    }
  } catch (const YAML::DeepRecursion &e) {
    throw Error(EOS_EPARSE, name + ":" + std::to_string(e.mark.line + 1) +
                                ": not a valid YAML parameter file: nested more than " +
                                std::to_string(std::max(e.depth() - 1, 1)) +
                                " levels deep (expected Section: key: value)");
  } catch (const YAML::Exception &e) {
    throw Error(EOS_EPARSE, name + ":" + std::to_string(e.mark.line + 1) +
                                ": not a valid YAML parameter file: " + e.msg);
  }
  p.d_ = std::move(d);
  return p;
}

namespace {
/* The last file parsed, by identity and modification time: eoskit info
 * initialises once per material (41 times), and each eos_init would parse
 * the same file again. */
struct LastFile {
  std::string path;
  dev_t dev = 0;
  ino_t ino = 0;
  off_t size = -1;
  struct timespec mtime {};
  std::shared_ptr<const Parameters::Data> data;
  bool same(const std::string &p, const struct stat &st) const {
    return data && p == path && st.st_dev == dev && st.st_ino == ino && st.st_size == size &&
           st.st_mtim.tv_sec == mtime.tv_sec && st.st_mtim.tv_nsec == mtime.tv_nsec;
  }
};
std::mutex last_file_mutex;
LastFile last_file;
}  // namespace

Parameters Parameters::from_pairs(const std::vector<std::pair<std::string, std::string>> &pairs,
                                  const std::string &name) {
  Parameters p;
  p.file_ = name;
  auto d = std::make_shared<Data>();
  for (const auto &kv : pairs) {
    std::string section, key;
    split_key(kv.first, section, key);
    const auto [s, fresh_section] = d->section_index.emplace(section, d->sections.size());
    if (fresh_section) d->sections.push_back(Section{section, "", 0, Kind::map, {}});
    const auto [it, fresh] = d->item_index.emplace(kv.first, d->items.size());
    if (!fresh)
      throw Error(EOS_EINVAL, name + ": parameter " + kv.first +
                                  " is given twice (expected each key once)");
    d->sections[s->second].items.push_back(d->items.size());
    d->items.push_back(Item{kv.first, kv.second, 0, Kind::scalar});
  }
  p.d_ = std::move(d);
  return p;
}

Parameters Parameters::from_file(const std::string &path) {
  struct stat st;
  const bool known = ::stat(path.c_str(), &st) == 0;
  if (known && S_ISDIR(st.st_mode))
    throw Error(EOS_EFILE, path + ": cannot read the parameter file (a directory)");
  if (known && S_ISREG(st.st_mode)) {
    const std::lock_guard<std::mutex> lock(last_file_mutex);
    if (last_file.same(path, st)) {
      Parameters p;
      p.file_ = path;
      p.d_ = last_file.data;
      return p;
    }
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw Error(EOS_EFILE, path + ": cannot open the parameter file (" +
                               std::strerror(errno) + ")");
  std::string text;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) text.append(buf, (size_t)in.gcount());
  if (in.bad())
    throw Error(EOS_EFILE, path + ": cannot read the parameter file (" +
                               std::strerror(errno) + ")");
  Parameters p = from_string(text, path);
  if (known && S_ISREG(st.st_mode)) {
    const std::lock_guard<std::mutex> lock(last_file_mutex);
    last_file = LastFile{path, st.st_dev, st.st_ino, st.st_size, st.st_mtim, p.d_};
  }
  return p;
}

const Parameters::Item *Parameters::lookup(const std::string &key) const {
  std::string section, name;
  split_key(key, section, name);
  const auto s = d_->section_index.find(section);
  if (s == d_->section_index.end()) return nullptr;
  require_map(file_, d_->sections[s->second]);
  const auto it = d_->item_index.find(key);
  if (it == d_->item_index.end()) return nullptr;
  const std::lock_guard<std::mutex> lock(read_->mutex);
  read_->keys.insert(key);
  return &d_->items[it->second];
}

bool Parameters::was_read(const std::string &key) const {
  const std::lock_guard<std::mutex> lock(read_->mutex);
  return read_->keys.count(key) != 0;
}

bool Parameters::has_section(const std::string &section) const {
  const auto s = d_->section_index.find(section);
  if (s == d_->section_index.end()) return false;
  require_map(file_, d_->sections[s->second]);
  return true;
}

bool Parameters::has(const std::string &key) const { return lookup(key) != nullptr; }

std::vector<std::string> Parameters::keys(const std::string &section) const {
  std::vector<std::string> out;
  if (!has_section(section)) return out;
  for (size_t k : d_->sections[d_->section_index.at(section)].items)
    out.push_back(d_->items[k].key.substr(section.size() + 1));
  return out;
}

std::vector<std::string> Parameters::sections() const {
  std::vector<std::string> out;
  for (const auto &s : d_->sections) out.push_back(s.name);
  return out;
}

int Parameters::line(const std::string &key_or_section) const {
  const auto it = d_->item_index.find(key_or_section);
  if (it != d_->item_index.end()) return d_->items[it->second].line;
  const auto s = d_->section_index.find(key_or_section);
  return s == d_->section_index.end() ? 0 : d_->sections[s->second].line;
}

std::string Parameters::where(const std::string &key) const {
  std::string out = file_;
  const auto it = d_->item_index.find(key);
  if (it != d_->item_index.end()) {
    const Item &item = d_->items[it->second];
    /* Host parameters (from_pairs) have no line. */
    if (item.line > 0) out += ":" + std::to_string(item.line);
    out += ": " + key + " = '" + item.text + "'";
  } else {
    out += ": " + key;
  }
  return out;
}

void Parameters::invalid(const std::string &key, const std::string &problem,
                         const char *expected) const {
  throw Error(EOS_EINVAL, where(key) + ": " + problem + " (expected " + expected + ")");
}

double Parameters::get_double(const std::string &key, const char *expected) const {
  const Item *item = lookup(key);
  if (!item)
    throw Error(EOS_EINVAL, file_ + ": missing required parameter " + key + " (expected " +
                                expected + ")");
  if (item->kind != Kind::scalar) invalid(key, "not a number", expected);
  const std::string &text = item->text;
  errno = 0;
  char *end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end == text.c_str() || *end != '\0' || end != text.c_str() + text.size())
    invalid(key, "not a number", expected);
  if (!std::isfinite(v) || errno == ERANGE) invalid(key, "not a finite number", expected);
  return v;
}

double Parameters::get_double(const std::string &key, double fallback,
                              const char *expected) const {
  return has(key) ? get_double(key, expected) : fallback;
}

double Parameters::get_positive(const std::string &key, const char *expected) const {
  const double v = get_double(key, expected);
  if (!(v > 0.)) invalid(key, "not positive", expected);
  return v;
}

double Parameters::get_positive(const std::string &key, double fallback,
                                const char *expected) const {
  return has(key) ? get_positive(key, expected) : fallback;
}

long Parameters::get_int(const std::string &key, long fallback, const char *expected) const {
  const Item *item = lookup(key);
  if (!item) return fallback;
  if (item->kind != Kind::scalar) invalid(key, "not an integer", expected);
  const std::string &text = item->text;
  errno = 0;
  char *end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE)
    invalid(key, "not an integer", expected);
  return v;
}

bool Parameters::get_flag(const std::string &key, bool fallback) const {
  const Item *item = lookup(key);
  if (!item) return fallback;
  const std::string v = item->kind == Kind::scalar ? item->text : "";
  if (v == "1" || v == "true" || v == "True" || v == "yes") return true;
  if (v == "0" || v == "false" || v == "False" || v == "no") return false;
  invalid(key, "not a flag", "0 or 1");
}

std::string Parameters::get_string(const std::string &key, const char *expected) const {
  const Item *item = lookup(key);
  if (!item)
    throw Error(EOS_EINVAL, file_ + ": missing required parameter " + key + " (expected " +
                                expected + ")");
  if (item->kind != Kind::scalar || item->text.empty()) invalid(key, "not a string", expected);
  return item->text;
}

std::string Parameters::get_string(const std::string &key, const std::string &fallback,
                                   const char *expected) const {
  return has(key) ? get_string(key, expected) : fallback;
}

std::vector<std::pair<std::string, std::string>> Parameters::entries() const {
  std::vector<std::pair<std::string, std::string>> out;
  out.reserve(d_->items.size());
  for (const auto &s : d_->sections) {
    if (s.kind != Kind::map) {
      out.emplace_back(s.name, s.text);
      continue;
    }
    if (s.items.empty()) out.emplace_back(s.name, "{}");
    for (size_t k : s.items) out.emplace_back(d_->items[k].key, d_->items[k].text);
  }
  return out;
}

std::vector<Parameters::UnknownKey> Parameters::unknown_keys(
    const std::string &section, const std::vector<std::string> &known) const {
  std::vector<UnknownKey> out;
  const auto s = d_->section_index.find(section);
  if (s == d_->section_index.end() || d_->sections[s->second].kind != Kind::map) return out;
  for (size_t k : d_->sections[s->second].items) {
    const Item &item = d_->items[k];
    const std::string name = item.key.substr(section.size() + 1);
    if (std::find(known.begin(), known.end(), name) != known.end()) continue;
    const std::string near = closest(name, known);
    out.push_back({item.key, item.line, near.empty() ? "" : section + ":" + near});
  }
  return out;
}

std::string Parameters::closest(const std::string &name, const std::vector<std::string> &candidates) {
  auto lower = [](std::string s) {
    for (char &c : s) c = (char)std::tolower((unsigned char)c);
    return s;
  };
  const std::string a = lower(name);
  size_t best = std::max<size_t>(2, a.size() / 4) + 1;
  std::string pick;
  std::vector<size_t> row;
  for (const auto &cand : candidates) {
    const std::string b = lower(cand);
    if ((a.size() > b.size() ? a.size() - b.size() : b.size() - a.size()) >= best) continue;
    /* Levenshtein distance, one row at a time. */
    row.resize(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
      size_t diag = row[0];
      row[0] = i;
      for (size_t j = 1; j <= b.size(); ++j) {
        const size_t up = row[j];
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] != b[j - 1])});
        diag = up;
      }
    }
    if (row[b.size()] < best) {
      best = row[b.size()];
      pick = cand;
    }
  }
  return pick;
}

}  // namespace eoskit
