/* eoskit: SWIFT-style YAML parameter files (yaml-cpp).
 *
 * Keys are written "Section:key" as in SWIFT.  Only what is asked for is
 * read, so SWIFT's own files load unchanged; a key that is present but
 * invalid is an error naming the file, line, key, value and what is allowed. */
#ifndef EOSKIT_EOS_PARAMETERS_HPP
#define EOSKIT_EOS_PARAMETERS_HPP

#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace eoskit {

class Parameters {
 public:
  /* No file: every lookup gives its default. */
  Parameters();
  static Parameters from_file(const std::string &path);
  static Parameters from_string(const std::string &text, const std::string &name);
  /* "Section:key" = value pairs from a host code's own parser (SWIFT's), each
   * value read as the text of a scalar; `name` stands for the file in
   * messages.  A key that is not Section:key, or given twice, is an error. */
  static Parameters from_pairs(const std::vector<std::pair<std::string, std::string>> &pairs,
                               const std::string &name);

  /* The file name ("(defaults)" without one), for messages. */
  const std::string &file() const { return file_; }
  bool has_section(const std::string &section) const;
  bool has(const std::string &key) const;
  /* The keys of a section, in file order. */
  std::vector<std::string> keys(const std::string &section) const;

  /* Required values: a missing key is an error. */
  double get_double(const std::string &key, const char *expected) const;
  double get_positive(const std::string &key, const char *expected) const;
  std::string get_string(const std::string &key, const char *expected) const;

  /* Optional values. */
  double get_double(const std::string &key, double fallback, const char *expected) const;
  double get_positive(const std::string &key, double fallback, const char *expected) const;
  long get_int(const std::string &key, long fallback, const char *expected) const;
  /* SWIFT's 0/1 flags (also true/false). */
  bool get_flag(const std::string &key, bool fallback) const;
  std::string get_string(const std::string &key, const std::string &fallback,
                         const char *expected) const;

  /* "file:line: key = 'value'" prefix for an error about a key's value. */
  std::string where(const std::string &key) const;
  /* Throws EOS_EINVAL: "<where>: <problem> (expected <expected>)". */
  [[noreturn]] void invalid(const std::string &key, const std::string &problem,
                            const char *expected) const;

  /* The whole document, for recording in snapshots. */
  std::string dump() const;

  /* True once a lookup has found `key` (what a host marks as used). */
  bool was_read(const std::string &key) const;

 private:
  std::optional<YAML::Node> lookup(const std::string &key) const;
  std::string raw(const YAML::Node &node) const;

  std::string file_;
  YAML::Node root_;
  mutable std::set<std::string> read_;
};

}  // namespace eoskit

#endif /* EOSKIT_EOS_PARAMETERS_HPP */
