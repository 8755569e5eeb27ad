/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: SWIFT-style YAML parameter files (yaml-cpp's event parser).
 *
 * Keys are written "Section:key" as in SWIFT.  The file is read once into a
 * hash index of its sections and keys, so a lookup costs the same whatever
 * the file's size, and the parsed parameters are immutable (safe to read from
 * several threads).  Only what is asked for is read, so SWIFT's own files
 * load unchanged; but a duplicated key or section is an error (naming both
 * lines), and so is a present but invalid key (naming the file, line, key,
 * value and what is allowed) or a section eoskit reads that is written as a
 * scalar or a sequence. */
#ifndef EOSKIT_EOS_PARAMETERS_HPP
#define EOSKIT_EOS_PARAMETERS_HPP

#include <memory>
#include <string>
#include <utility>
#include <vector>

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
  /* Whether `section` is present (a map, possibly empty).  Present as a
   * scalar or a sequence: throws EOS_EINVAL naming its line. */
  bool has_section(const std::string &section) const;
  bool has(const std::string &key) const;
  /* The keys of a section, in file order. */
  std::vector<std::string> keys(const std::string &section) const;
  /* Every section, in file order. */
  std::vector<std::string> sections() const;
  /* 1-based line of "Section:key" or of "Section"; 0 when absent. */
  int line(const std::string &key_or_section) const;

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

  /* Every "Section:key" with its value (a scalar as written, a sequence or a
   * map below a key in YAML flow style, "" for none), in file order: SWIFT's
   * /Parameters layout of a snapshot. */
  std::vector<std::pair<std::string, std::string>> entries() const;

  /* The keys of `section` that are not in `known`, in file order, each with
   * its line and the closest known key when one is near ("" otherwise). */
  struct UnknownKey {
    std::string key; /* "Section:key" */
    int line;
    std::string suggestion; /* "Section:known_key" or "" */
  };
  std::vector<UnknownKey> unknown_keys(const std::string &section,
                                       const std::vector<std::string> &known) const;

  /* The entry of `candidates` closest to `name` (case-insensitive edit
   * distance at most 2, or a quarter of the name), or "". */
  static std::string closest(const std::string &name, const std::vector<std::string> &candidates);

  struct Data;
  struct Item;

  /* True once a lookup has found `key` (what a host marks as used). */
  bool was_read(const std::string &key) const;

 private:
  const Item *lookup(const std::string &key) const;
  std::string file_;
  std::shared_ptr<const Data> d_;
  /* The keys lookups have found (was_read); shared by copies, guarded. */
  struct Reads;
  std::shared_ptr<Reads> read_;
};

}  // namespace eoskit

#endif /* EOSKIT_EOS_PARAMETERS_HPP */
