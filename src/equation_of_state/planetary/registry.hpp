/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the planetary registry (materials.def) as a C++ table. */
#ifndef EOSKIT_PLANETARY_REGISTRY_HPP
#define EOSKIT_PLANETARY_REGISTRY_HPP

#include <cstddef>
#include <string>

#include "equation_of_state.h"

namespace eoskit::planetary {

/* preset: parameters built in; custom: the user's own parameter file or
 * table; table: a published table (get_eos_tables.sh fetches it). */
enum class MaterialKind { preset, custom, table };

struct RegistryEntry {
  int id;
  const char *symbol;      /* eos_planetary_id_<symbol>, EoS:planetary_use_<symbol> */
  const char *family;      /* the family's token in families.def: idg, Til, ... */
  int family_id;           /* eos_family_<family> */
  const char *name;
  const char *key;         /* stem of the parameter keys */
  const char *table_file;  /* standard file name ("" for analytic materials) */
  long version_date;       /* expected table version_date (0: none) */
  long table_bytes;        /* size of the published table (0: none) */
  const char *table_sha256; /* its known-good SHA-256s, space-separated ("": none) */
  const char *source;
  MaterialKind kind;
};

inline constexpr RegistryEntry registry[] = {
#define EOS_MATERIAL(id, symbol, family, kind, name, key, file, version, bytes, sha256, source) \
  {id, #symbol, #family, eos_family_##family, name, key, file, version, bytes, sha256, source, \
   MaterialKind::kind},
#include "materials.def"
#undef EOS_MATERIAL
};

inline constexpr std::size_t registry_size = sizeof(registry) / sizeof(registry[0]);

/* The entry of a MaterialID, or nullptr. */
inline const RegistryEntry *find_material(int id) {
  for (const auto &e : registry)
    if (e.id == id) return &e;
  return nullptr;
}

inline const char *kind_name(MaterialKind k) {
  return k == MaterialKind::preset ? "preset" : k == MaterialKind::custom ? "custom" : "table";
}

/* The parameter key that names the material's file: a custom Tillotson
 * material's parameter file, or any table ("" for a preset). */
inline std::string file_key(const RegistryEntry &e) {
  if (e.kind == MaterialKind::preset) return "";
  const bool parameter_file = e.kind == MaterialKind::custom && e.family_id == eos_family_Til;
  return std::string("EoS:planetary_") + e.key + (parameter_file ? "_param_file" : "_table_file");
}

}  // namespace eoskit::planetary

#endif /* EOSKIT_PLANETARY_REGISTRY_HPP */
