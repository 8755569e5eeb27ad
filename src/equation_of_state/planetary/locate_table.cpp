/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: finding a planetary table file. */
#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "builders.hpp"
#include "eos/error.hpp"
#include "eos/parameters.hpp"

namespace eoskit::planetary {

namespace {

/* "" if path is a regular file (after symbolic links), else why not.  stat()
 * never opens the file, so a FIFO or a device cannot block or stream. */
std::string unusable(const std::string &path) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) return std::strerror(errno);
  if (S_ISREG(st.st_mode)) return "";
  if (S_ISDIR(st.st_mode)) return "it is a directory, not a table file";
  if (S_ISFIFO(st.st_mode)) return "it is a FIFO (named pipe), not a regular file";
  if (S_ISCHR(st.st_mode)) return "it is a character device, not a regular file";
  if (S_ISBLK(st.st_mode)) return "it is a block device, not a regular file";
  if (S_ISSOCK(st.st_mode)) return "it is a socket, not a regular file";
  return "it is not a regular file";
}

}  // namespace

std::string locate_table(const BuildContext &ctx) {
  const RegistryEntry &e = ctx.entry;
  const std::string key = std::string("EoS:planetary_") + e.key + "_table_file";
  const bool standard = e.table_file[0] != '\0';
  const std::string fetch =
      standard ? std::string("; fetch it with: examples/EoSTables/get_eos_tables.sh --only ") +
                     e.table_file
               : std::string("; custom tables are your own SESAME-style files");
  const std::string what =
      "material " + std::to_string(e.id) + " (" + e.name + ") needs its table: ";
  /* An explicit path is the user's choice: it is used or refused, never
   * replaced by the standard table of --tables. */
  if (ctx.params.has(key)) {
    const std::string path = ctx.params.get_string(key, "the path of a table file");
    const std::string why = unusable(path);
    if (why.empty()) return path;
    throw Error(EOS_EFILE, what + key + " = '" + path + "' (" + ctx.params.where(key) +
                               ") cannot be used: " + why + fetch);
  }
  if (!ctx.table_directory.empty() && standard) {
    const std::string path = ctx.table_directory + "/" + e.table_file;
    const std::string why = unusable(path);
    if (why.empty()) return path;
    throw Error(EOS_EFILE, what + "not found at " + path + " (from --tables / table_directory: " +
                               why + "); or set " + key + " in the parameter file" + fetch);
  }
  throw Error(EOS_EFILE, what + "no table is configured; set " + key + " in the parameter file" +
                             (standard ? " or give a table folder (eoskit --tables DIR)" : "") +
                             fetch);
}

}  // namespace eoskit::planetary
