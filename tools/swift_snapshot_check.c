/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit's SWIFT integration check (tools/swift-check.sh): every particle's
 * pressure in a SWIFT snapshot against eoskit's P(rho, u, MaterialID).
 *
 * usage: swift_snapshot_check SNAPSHOT.hdf5
 * Run in the folder SWIFT ran in (relative table paths).  eoskit is set up
 * from the snapshot itself: the EoS: keys of its /Parameters group (the
 * parameters SWIFT used) and its /Units.  For every gas particle it
 * evaluates P = gas_pressure_from_internal_energy(Densities,
 * InternalEnergies, MaterialIDs) and s = gas_entropy_from_internal_energy()
 * and prints, per material and for all: the particles, how many pressures
 * are bit-identical, the largest difference in float ulps and relative, and
 * the entropies' range (SWIFT writes s at the particle's u_full, so they
 * are compared, not required equal).  SWIFT's -ffast-math build rounds
 * differently, and a table's float interpolation of ln P carries that into
 * P: a pressure more than 1e-5 relative from eoskit's is accepted only if it
 * lies within the values eoskit's P takes for inputs moved by up to
 * NEAR_ULPS float ulps (rho or u), else exit 1. */
#include <float.h>
#include <hdf5.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "equation_of_state.h"

#define MAX_PAIRS 256
#define NEAR_ULPS 16

static struct eos_parameter pairs[MAX_PAIRS];
static char *texts[2 * MAX_PAIRS];
static size_t num_pairs = 0;

static char *attribute_text(hid_t attr) {
  const hid_t type = H5Aget_type(attr);
  char *out = NULL;
  if (H5Tget_class(type) == H5T_STRING) {
    const size_t n = H5Tget_size(type);
    const hid_t mem = H5Tcopy(H5T_C_S1);
    H5Tset_size(mem, n + 1);
    out = (char *)calloc(n + 2, 1);
    if (H5Aread(attr, mem, out) < 0) out[0] = '\0';
    H5Tclose(mem);
  }
  H5Tclose(type);
  return out;
}

static herr_t collect(hid_t loc, const char *name, const H5A_info_t *info, void *data) {
  (void)info;
  (void)data;
  if (strncmp(name, "EoS:", 4) != 0 || num_pairs == MAX_PAIRS) return 0;
  {
    const hid_t attr = H5Aopen(loc, name, H5P_DEFAULT);
    char *value = attribute_text(attr);
    H5Aclose(attr);
    if (!value) return 0;
    texts[2 * num_pairs] = strdup(name);
    texts[2 * num_pairs + 1] = value;
    pairs[num_pairs].key = texts[2 * num_pairs];
    pairs[num_pairs].value = value;
    num_pairs++;
  }
  return 0;
}

static double attribute_double(hid_t file, const char *group, const char *name) {
  double v = 0.;
  const hid_t g = H5Gopen2(file, group, H5P_DEFAULT);
  const hid_t a = H5Aopen(g, name, H5P_DEFAULT);
  if (g < 0 || a < 0 || H5Aread(a, H5T_NATIVE_DOUBLE, &v) < 0) {
    fprintf(stderr, "swift_snapshot_check: cannot read %s/%s\n", group, name);
    exit(2);
  }
  H5Aclose(a);
  H5Gclose(g);
  return v;
}

static void *read_dataset(hid_t file, const char *name, hid_t type, size_t size, size_t *n) {
  const hid_t d = H5Dopen2(file, name, H5P_DEFAULT);
  hid_t s;
  hsize_t dims[2] = {0, 0};
  void *buf;
  if (d < 0) {
    fprintf(stderr, "swift_snapshot_check: no dataset %s\n", name);
    exit(2);
  }
  s = H5Dget_space(d);
  H5Sget_simple_extent_dims(s, dims, NULL);
  *n = (size_t)dims[0];
  buf = malloc(*n * size + 1);
  if (H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf) < 0) {
    fprintf(stderr, "swift_snapshot_check: cannot read %s\n", name);
    exit(2);
  }
  H5Sclose(s);
  H5Dclose(d);
  return buf;
}

/* Distance in representable floats (same sign assumed, else huge). */
static double ulps(float a, float b) {
  int32_t ia, ib;
  if (a == b) return 0.;
  if (!(isfinite(a) && isfinite(b)) || (a < 0) != (b < 0)) return 1e30;
  memcpy(&ia, &a, 4);
  memcpy(&ib, &b, 4);
  return fabs((double)ia - (double)ib);
}

struct stats {
  long n, identical, far, outside;
  double max_ulp, max_rel, s_min, s_max;
};

static void report(const char *label, const struct stats *st) {
  printf("  %-28s %8ld particles: P bit-identical %8ld (%5.1f %%), max diff %.0f ulp "
         "(rel %.2e); entropy %.4g .. %.4g\n",
         label, st->n, st->identical, st->n ? 100. * st->identical / st->n : 0., st->max_ulp,
         st->max_rel, st->s_min, st->s_max);
  if (st->far > 0)
    printf("  %-28s %8ld beyond 1e-5 relative, of which %ld outside eoskit's P at inputs "
           "within %d ulps\n",
           "", st->far, st->outside, NEAR_ULPS);
}

/* Whether P lies within eoskit's P(rho', u') for rho' = rho (1 + k eps),
 * u' = u (1 + k eps), |k| <= NEAR_ULPS (one input moved at a time). */
static int near_inputs(float P, float rho, float u, enum eos_planetary_material_id id) {
  float lo = HUGE_VALF, hi = -HUGE_VALF;
  for (int k = -NEAR_ULPS; k <= NEAR_ULPS; k++) {
    const float f = 1.f + (float)k * FLT_EPSILON;
    const float a = gas_pressure_from_internal_energy(rho * f, u, id);
    const float b = gas_pressure_from_internal_energy(rho, u * f, id);
    lo = fminf(lo, fminf(a, b));
    hi = fmaxf(hi, fmaxf(a, b));
  }
  return P >= lo && P <= hi;
}

int main(int argc, char **argv) {
  hid_t file, grp;
  struct eos_unit_system units;
  struct eos_init_options options;
  size_t n, n2;
  float *rho, *u, *P, *s;
  int *mat;
  struct stats all = {0, 0, 0, 0, 0., 0., HUGE_VAL, -HUGE_VAL};
  struct stats per[eos_planetary_max_id];
  if (argc != 2) {
    fprintf(stderr, "usage: swift_snapshot_check SNAPSHOT.hdf5\n");
    return 2;
  }
  file = H5Fopen(argv[1], H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) {
    fprintf(stderr, "swift_snapshot_check: cannot open %s\n", argv[1]);
    return 2;
  }
  grp = H5Gopen2(file, "/Parameters", H5P_DEFAULT);
  if (grp < 0) {
    fprintf(stderr, "swift_snapshot_check: %s has no /Parameters\n", argv[1]);
    return 2;
  }
  H5Aiterate2(grp, H5_INDEX_NAME, H5_ITER_INC, NULL, collect, NULL);
  H5Gclose(grp);
  units.UnitMass_in_cgs = attribute_double(file, "/Units", "Unit mass in cgs (U_M)");
  units.UnitLength_in_cgs = attribute_double(file, "/Units", "Unit length in cgs (U_L)");
  units.UnitVelocity_in_cgs =
      units.UnitLength_in_cgs / attribute_double(file, "/Units", "Unit time in cgs (U_t)");
  units.UnitCurrent_in_cgs = attribute_double(file, "/Units", "Unit current in cgs (U_I)");
  units.UnitTemp_in_cgs = attribute_double(file, "/Units", "Unit temperature in cgs (U_T)");

  memset(&options, 0, sizeof options);
  options.parameters = pairs;
  options.num_parameters = num_pairs;
  options.parameters_name = argv[1];
  options.units = &units;
  if (eos_init_with_options(&options) != EOS_SUCCESS) return 2;

  rho = (float *)read_dataset(file, "/PartType0/Densities", H5T_NATIVE_FLOAT, 4, &n);
  u = (float *)read_dataset(file, "/PartType0/InternalEnergies", H5T_NATIVE_FLOAT, 4, &n2);
  P = (float *)read_dataset(file, "/PartType0/Pressures", H5T_NATIVE_FLOAT, 4, &n2);
  s = (float *)read_dataset(file, "/PartType0/Entropies", H5T_NATIVE_FLOAT, 4, &n2);
  mat = (int *)read_dataset(file, "/PartType0/MaterialIDs", H5T_NATIVE_INT, 4, &n2);
  H5Fclose(file);

  for (int i = 0; i < eos_planetary_max_id; i++) per[i] = all;
  for (size_t i = 0; i < n; i++) {
    const int id = mat[i];
    const float want = gas_pressure_from_internal_energy(rho[i], u[i],
                                                         (enum eos_planetary_material_id)id);
    const double d = ulps(P[i], want);
    const double rel = want != 0.f ? fabs((double)P[i] - want) / fabs((double)want)
                                   : fabs((double)P[i]);
    const int far = rel > 1e-5;
    const int outside =
        far && !near_inputs(P[i], rho[i], u[i], (enum eos_planetary_material_id)id);
    struct stats *t[2] = {&all, &per[id >= 0 && id < eos_planetary_max_id ? id : 0]};
    for (int k = 0; k < 2; k++) {
      t[k]->n++;
      t[k]->far += far;
      t[k]->outside += outside;
      t[k]->identical += d == 0.;
      if (d > t[k]->max_ulp) t[k]->max_ulp = d;
      if (rel > t[k]->max_rel) t[k]->max_rel = rel;
      if (s[i] < t[k]->s_min) t[k]->s_min = s[i];
      if (s[i] > t[k]->s_max) t[k]->s_max = s[i];
    }
  }
  printf("%s: %zu gas particles, pressure against eoskit's P(rho, u, material)\n", argv[1], n);
  for (int id = 0; id < eos_planetary_max_id; id++)
    if (per[id].n > 0) {
      char label[64];
      snprintf(label, sizeof label, "material %d", id);
      report(label, &per[id]);
    }
  report("all", &all);
  eos_clean();
  return all.outside > 0 ? 1 : 0;
}
