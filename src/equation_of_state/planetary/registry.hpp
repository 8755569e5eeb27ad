/* eoskit: the planetary registry (materials.def) as a C++ table. */
#ifndef EOSKIT_PLANETARY_REGISTRY_HPP
#define EOSKIT_PLANETARY_REGISTRY_HPP

#include <cstddef>

#include "equation_of_state.h"

namespace eoskit::planetary {

struct RegistryEntry {
  int id;
  const char *symbol;      /* eos_planetary_id_<symbol>, EoS:planetary_use_<symbol> */
  const char *family;      /* the family's token in families.def: idg, Til, ... */
  int family_id;           /* eos_family_<family> */
  const char *name;
  const char *key;         /* stem of the parameter keys */
  const char *table_file;  /* standard file name ("" for analytic materials) */
  long version_date;       /* expected table version_date (0: none) */
  const char *source;
};

inline constexpr RegistryEntry registry[] = {
#define EOS_MATERIAL(id, symbol, family, name, key, file, version, source) \
  {id, #symbol, #family, eos_family_##family, name, key, file, version, source},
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

}  // namespace eoskit::planetary

#endif /* EOSKIT_PLANETARY_REGISTRY_HPP */
