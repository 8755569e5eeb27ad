/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit planets: reading planet and impact files (see config.hpp). */
#include "planet/config.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>

#include "eos.h"
#include "eos/error.hpp"

namespace eoskit::planet {

namespace {

struct Unit {
  const char *name;
  double factor;
};

enum class Kind { mass, length, pressure, temperature, plain };

const std::vector<Unit> &units_of(Kind k) {
  static const std::vector<Unit> mass = {{"kg", 1.}, {"M_earth", M_earth}};
  static const std::vector<Unit> length = {{"m", 1.}, {"km", 1e3}, {"R_earth", R_earth}};
  static const std::vector<Unit> pressure = {{"Pa", 1.}, {"bar", 1e5}, {"GPa", 1e9}};
  static const std::vector<Unit> temperature = {{"K", 1.}};
  static const std::vector<Unit> plain = {};
  switch (k) {
    case Kind::mass: return mass;
    case Kind::length: return length;
    case Kind::pressure: return pressure;
    case Kind::temperature: return temperature;
    default: return plain;
  }
}

std::string unit_list(const std::vector<Unit> &u) {
  std::string s;
  for (const auto &x : u) s += (s.empty() ? "" : ", ") + std::string(x.name);
  return s;
}

/* "VALUE [UNIT]" -> (value, unit) with the unit one of `allowed` ("" when
 * absent). */
void split_quantity(const Parameters &p, const std::string &key, const std::string &text,
                    const std::vector<std::string> &allowed, const char *expected, double &v,
                    std::string &unit) {
  errno = 0;
  char *end = nullptr;
  v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || !std::isfinite(v) || errno == ERANGE)
    p.invalid(key, "not a number", expected);
  std::string rest(end);
  rest.erase(0, rest.find_first_not_of(" \t"));
  rest.erase(rest.find_last_not_of(" \t") + 1);
  unit = rest;
  if (!unit.empty() && std::find(allowed.begin(), allowed.end(), unit) == allowed.end())
    p.invalid(key, "unknown unit '" + unit + "'", expected);
}

double quantity(const Parameters &p, const std::string &key, Kind kind, double fallback,
                const char *expected) {
  if (!p.has(key)) return fallback;
  const std::string text = p.get_string(key, expected);
  std::vector<std::string> names;
  for (const auto &u : units_of(kind)) names.push_back(u.name);
  const std::string full =
      std::string(expected) + (names.empty() ? "" : "; units: " + unit_list(units_of(kind)));
  double v;
  std::string unit;
  split_quantity(p, key, text, names, full.c_str(), v, unit);
  for (const auto &u : units_of(kind))
    if (unit == u.name) v *= u.factor;
  return v;
}

double positive_quantity(const Parameters &p, const std::string &key, Kind kind,
                         const char *expected) {
  const double v = quantity(p, key, kind, 0., expected);
  if (p.has(key) && !(v > 0.)) p.invalid(key, "not positive", expected);
  return v;
}

void check_keys(const Parameters &p, const std::string &section,
                const std::vector<std::string> &allowed) {
  for (const std::string &k : p.keys(section)) {
    if (std::find(allowed.begin(), allowed.end(), k) != allowed.end()) continue;
    std::string list;
    for (const auto &a : allowed) list += (list.empty() ? "" : ", ") + a;
    p.invalid(section + ":" + k, "unknown key", ("one of " + list).c_str());
  }
}

BodyConfig read_body(const Parameters &p, const std::string &section,
                     const std::string &default_name) {
  BodyConfig b;
  b.section = section;
  std::vector<std::string> allowed = {"name",     "surface_pressure", "surface_temperature",
                                      "mass",     "radius",           "moment_of_inertia_factor",
                                      "tolerance", "profile_points",  "profile",
                                      "plot"};
  int L = 0;
  for (int k = 1; k <= 3; ++k) {
    const std::string s = "layer_" + std::to_string(k) + "_";
    for (const char *w : {"material", "T_rho", "radius", "mass"}) allowed.push_back(s + w);
    if (p.has(section + ":" + s + "material")) L = k;
  }
  check_keys(p, section, allowed);
  const std::string w = p.file() + ": " + section;
  if (L == 0)
    throw Error(EOS_EINVAL, w + ": no layers (expected " + section +
                                ":layer_1_material and layer_1_T_rho, from the centre out; up "
                                "to 3 layers)");
  b.name = p.get_string(section + ":name", default_name, "a name for the output files");
  b.spec.where = p.file() + ": " + section + " '" + b.name + "'";
  for (int k = 1; k <= L; ++k) {
    const std::string s = section + ":layer_" + std::to_string(k) + "_";
    if (!p.has(s + "material"))
      throw Error(EOS_EINVAL, w + ": layer " + std::to_string(k) + " is missing (" + s +
                                  "material; layers are numbered 1, 2, 3 from the centre)");
    const std::string mat = p.get_string(s + "material", "a MaterialID or its symbol");
    b.mat_id.push_back(material_id_from_text(mat, p.where(s + "material")));
    b.t_rho.push_back(
        parse_T_rho(p.get_string(s + "T_rho", "power=ALPHA, isothermal, adiabatic or entropy=S"),
                    p.where(s + "T_rho")));
    LayerSpec ls;
    ls.radius = positive_quantity(p, s + "radius", Kind::length, "the layer's outer radius > 0");
    ls.mass = positive_quantity(p, s + "mass", Kind::mass, "the layer's mass > 0");
    b.spec.layers.push_back(ls);
  }
  b.spec.surface_pressure = quantity(p, section + ":surface_pressure", Kind::pressure, NAN,
                                     "the surface pressure > 0");
  if (!p.has(section + ":surface_pressure"))
    throw Error(EOS_EINVAL, w + ": missing " + section + ":surface_pressure (expected P_s > 0, Pa)");
  if (!(b.spec.surface_pressure > 0.))
    p.invalid(section + ":surface_pressure", "not positive", "P_s > 0");
  const bool fixed_s = b.t_rho.back().kind == TRhoKind::entropy;
  if (p.has(section + ":surface_temperature")) {
    if (fixed_s)
      p.invalid(section + ":surface_temperature", "given, but the outer layer has a fixed entropy",
                "no surface_temperature when the outer layer is entropy=S (S sets it)");
    b.spec.surface_temperature =
        positive_quantity(p, section + ":surface_temperature", Kind::temperature, "T_s > 0");
  } else if (!fixed_s) {
    throw Error(EOS_EINVAL, w + ": missing " + section + ":surface_temperature (expected T_s > 0, K)");
  } else {
    b.spec.surface_temperature = 1.; /* a starting point only: s fixes the state */
  }
  b.spec.mass = positive_quantity(p, section + ":mass", Kind::mass, "the total mass > 0");
  b.spec.radius = positive_quantity(p, section + ":radius", Kind::length, "the radius > 0");
  b.spec.moment_of_inertia = positive_quantity(p, section + ":moment_of_inertia_factor",
                                               Kind::plain, "0 < I / (M R^2) < 2/3");
  b.spec.tolerance = p.get_positive(section + ":tolerance", b.spec.tolerance,
                                    "the integration tolerance (1e-12 to 1e-3)");
  const long np = p.get_int(section + ":profile_points", b.spec.num_points,
                            "the number of profile rows (>= 10)");
  if (np < 10 || np > 10000000)
    p.invalid(section + ":profile_points", "out of range", "10 to 1e7 rows");
  b.spec.num_points = (int)np;
  b.profile_file = p.get_string(section + ":profile", b.name + "_profile.tsv",
                                "the profile file name (TSV)");
  b.plot_file = p.get_string(section + ":plot", b.name + "_profile.png",
                             "the plot file name (PNG), or none");
  if (b.plot_file == "none") b.plot_file.clear();
  return b;
}

/* A count such as 100000 or 1e5 (a whole number). */
size_t count(const Parameters &p, const std::string &key, const char *expected) {
  if (!p.has(key)) return 0;
  const double v = p.get_double(key, expected);
  if (!(v >= 1.) || v != std::floor(v) || v > 1e10) p.invalid(key, "not a whole number >= 1", expected);
  return (size_t)v;
}

void read_particles(const Parameters &p, const std::string &section, ParticleConfig &c,
                    const std::string &default_file, std::vector<std::string> extra) {
  std::vector<std::string> allowed = {"number", "seed", "resolution_eta", "file", "box_size"};
  allowed.insert(allowed.end(), extra.begin(), extra.end());
  check_keys(p, section, allowed);
  c.number = count(p, section + ":number", "the number of particles (e.g. 1e5)");
  const long seed = p.get_int(section + ":seed", 1, "a non-negative integer");
  if (seed < 0) p.invalid(section + ":seed", "negative", "a non-negative integer");
  c.seed = (std::uint64_t)seed;
  c.eta = p.get_positive(section + ":resolution_eta", c.eta,
                         "SWIFT's SPH:resolution_eta, h = eta (m / rho)^(1/3)");
  c.file = p.get_string(section + ":file", default_file, "the initial-conditions file (HDF5)");
  c.box_size = positive_quantity(p, section + ":box_size", Kind::length,
                                 "the box size of the initial conditions > 0");
  if (p.has_section(section) && c.number == 0)
    throw Error(EOS_EINVAL, p.file() + ": missing " + section +
                                ":number (expected the number of particles, e.g. 1e5)");
}

}  // namespace

PlanetFile read_planet_file(const std::string &path) {
  return read_planet_parameters(Parameters::from_file(path), path);
}

PlanetFile read_planet_parameters(const Parameters &p, const std::string &path) {
  PlanetFile f;
  f.path = path;
  const std::string stem = std::filesystem::path(path).stem().string();
  const bool planet = p.has_section("Planet");
  const bool impact = p.has_section("Target") || p.has_section("Impactor") || p.has_section("Impact");
  if (planet && impact)
    throw Error(EOS_EINVAL, path + ": both a Planet: section and Target:/Impactor:/Impact: "
                                   "sections (expected a planet file or an impact file)");
  if (!planet && !impact)
    throw Error(EOS_EINVAL, path + ": no Planet: section (a planet) and no Target:, Impactor: "
                                   "and Impact: sections (an impact)");
  if (p.has("EoS:table_directory"))
    f.table_directory = p.get_string("EoS:table_directory", "a folder holding the EoS tables");
  if (planet) {
    f.bodies.push_back(read_body(p, "Planet", stem));
    f.particles.file = f.bodies[0].name + ".hdf5"; /* for --particles without a section */
    if (p.has_section("Particles"))
      read_particles(p, "Particles", f.particles, f.bodies[0].name + ".hdf5", {});
    return f;
  }
  f.impact = true;
  for (const char *s : {"Target", "Impactor", "Impact"})
    if (!p.has_section(s))
      throw Error(EOS_EINVAL, path + ": missing the " + std::string(s) +
                                  ": section (an impact file has Target:, Impactor: and Impact:)");
  f.bodies.push_back(read_body(p, "Target", stem + "_target"));
  f.bodies.push_back(read_body(p, "Impactor", stem + "_impactor"));
  if (f.bodies[0].name == f.bodies[1].name)
    throw Error(EOS_EINVAL, path + ": Target and Impactor have the same name '" +
                                f.bodies[0].name + "' (their output files would collide)");
  read_particles(p, "Impact", f.particles, stem + ".hdf5",
                 {"impact_angle", "impact_parameter", "speed_at_contact", "speed_at_infinity",
                  "separation"});
  ImpactConfig &g = f.geometry;
  const bool angle = p.has("Impact:impact_angle"), param = p.has("Impact:impact_parameter");
  if (angle == param)
    throw Error(EOS_EINVAL, path + ": Impact: give one of impact_angle (degrees, 0 = head-on) "
                                   "and impact_parameter (b = sin(angle))");
  if (angle) {
    const double B = p.get_double("Impact:impact_angle", "the impact angle in degrees, 0 to 90");
    if (!(B >= 0. && B <= 90.))
      p.invalid("Impact:impact_angle", "out of range", "0 to 90 degrees");
    g.b = std::sin(B * pi / 180.);
  } else {
    g.b = p.get_double("Impact:impact_parameter", "b = sin(angle), 0 to 1");
    if (!(g.b >= 0. && g.b <= 1.)) p.invalid("Impact:impact_parameter", "out of range", "0 to 1");
  }
  const bool at_c = p.has("Impact:speed_at_contact"), at_inf = p.has("Impact:speed_at_infinity");
  if (at_c == at_inf)
    throw Error(EOS_EINVAL, path + ": Impact: give one of speed_at_contact and "
                                   "speed_at_infinity (m/s, km/s or v_esc, the mutual escape "
                                   "speed)");
  const std::string skey = at_c ? "Impact:speed_at_contact" : "Impact:speed_at_infinity";
  const char *sexp = "a speed >= 0 in m/s, km/s or v_esc (the mutual escape speed)";
  std::string unit;
  split_quantity(p, skey, p.get_string(skey, sexp), {"m/s", "km/s", "v_esc"}, sexp, g.speed, unit);
  if (!(g.speed >= 0.) || (at_c && !(g.speed > 0.))) p.invalid(skey, "out of range", sexp);
  if (unit == "km/s") g.speed *= 1e3;
  g.speed_unit = (unit == "v_esc" ? std::string("v_esc") : std::string("m/s")) + (at_inf ? "@inf" : "");
  const char *rexp = "the initial distance between the centres, in m, km, R_earth or R_contact "
                     "(= R_target + R_impactor)";
  if (!p.has("Impact:separation"))
    throw Error(EOS_EINVAL, path + ": missing Impact:separation (expected " + std::string(rexp) + ")");
  split_quantity(p, "Impact:separation", p.get_string("Impact:separation", rexp),
                 {"m", "km", "R_earth", "R_contact"}, rexp, g.separation, unit);
  if (!(g.separation > 0.)) p.invalid("Impact:separation", "not positive", rexp);
  if (unit == "km") g.separation *= 1e3;
  if (unit == "R_earth") g.separation *= R_earth;
  g.separation_unit = unit == "R_contact" ? "R_contact" : "m";
  return f;
}

std::vector<int> material_ids(const PlanetFile &f) {
  std::set<int> ids;
  for (const auto &b : f.bodies) ids.insert(b.mat_id.begin(), b.mat_id.end());
  return std::vector<int>(ids.begin(), ids.end());
}

void init_eos(const PlanetFile &f, const std::string &parameter_file,
              const std::string &tables) {
  const std::vector<int> ids = material_ids(f);
  auto try_init = [&](const std::vector<int> &list) {
    if (eos_is_initialised()) eos_clean();
    eos_init_options o{};
    o.parameter_file = parameter_file.empty() ? nullptr : parameter_file.c_str();
    o.table_directory = tables.empty() ? nullptr : tables.c_str();
    o.material_ids = list.data();
    o.num_material_ids = list.size();
    eos_error_handler_t *old = eos_set_error_handler(nullptr);
    const int rc = eos_init_with_options(&o);
    eos_set_error_handler(old);
    return rc;
  };
  const int rc = try_init(ids);
  if (rc == EOS_SUCCESS) return;
  const std::string all = eos_last_error_message();
  for (const auto &b : f.bodies)
    for (size_t k = 0; k < b.mat_id.size(); ++k) {
      const int rk = try_init({b.mat_id[k]});
      if (rk != EOS_SUCCESS) {
        const std::string why = eos_last_error_message();
        throw Error(rk, f.path + ": " + b.section + " layer " + std::to_string(k + 1) +
                            " (MaterialID " + std::to_string(b.mat_id[k]) + ", " +
                            material_name(b.mat_id[k]) + ") cannot be used: " + why);
      }
    }
  throw Error(rc, f.path + ": " + all);
}

void bind_relations(PlanetFile &f) {
  for (auto &b : f.bodies)
    for (size_t k = 0; k < b.mat_id.size(); ++k)
      b.spec.layers[k].relation = std::make_shared<EosRelation>(
          b.mat_id[k], b.t_rho[k], b.section + " layer " + std::to_string(k + 1));
}

}  // namespace eoskit::planet
