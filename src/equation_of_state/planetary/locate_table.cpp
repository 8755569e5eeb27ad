/* eoskit: finding a planetary table file. */
#include <sys/stat.h>

#include <vector>

#include "builders.hpp"
#include "eos/error.hpp"
#include "eos/parameters.hpp"

namespace eoskit::planetary {

namespace {
bool is_readable_file(const std::string &path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}
}  // namespace

std::string locate_table(const BuildContext &ctx) {
  const RegistryEntry &e = ctx.entry;
  const std::string key = std::string("EoS:planetary_") + e.key + "_table_file";
  std::vector<std::string> tried;
  if (ctx.params.has(key)) {
    const std::string path = ctx.params.get_string(key, "the path of a table file");
    if (is_readable_file(path)) return path;
    tried.push_back(path + " (from " + ctx.params.where(key) + ")");
  }
  const bool standard = e.table_file[0] != '\0';
  if (!ctx.table_directory.empty() && standard) {
    const std::string path = ctx.table_directory + "/" + e.table_file;
    if (is_readable_file(path)) return path;
    tried.push_back(path + " (from --tables / table_directory)");
  }
  std::string msg = "material " + std::to_string(e.id) + " (" + e.name + ") needs its table: ";
  if (tried.empty())
    msg += "no table is configured; set " + key + " in the parameter file" +
           (standard ? std::string(" or give a table folder (eoskit --tables DIR)") : "");
  else {
    msg += "not found at";
    for (size_t i = 0; i < tried.size(); ++i) msg += (i ? ", " : " ") + tried[i];
    if (!ctx.params.has(key)) msg += "; or set " + key + " in the parameter file";
  }
  if (standard)
    msg += std::string("; fetch it with: examples/EoSTables/get_eos_tables.sh --only ") +
           e.table_file;
  else
    msg += "; custom tables are your own SESAME-style files";
  throw Error(EOS_EFILE, msg);
}

}  // namespace eoskit::planetary
