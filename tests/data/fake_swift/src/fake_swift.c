/* eoskit's tests, fake SWIFT tree: the functions of the fake headers. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "clocks.h"
#include "common_io.h"
#include "error.h"
#include "parser.h"
#include "units.h"

ticks getticks(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (ticks)t.tv_sec * 1000000000ull + (ticks)t.tv_nsec;
}

double clocks_from_ticks(ticks tics) { return (double)tics * 1e-6; }

void io_write_attribute_s(hid_t grp, const char *name, const char *str) {
  printf("[fake-swift] attribute %lld '%s' = '%s'\n", grp, name, str);
}

void parser_set_param(struct swift_params *params, const char *desc) {
  char section_key[PARSER_MAX_LINE_SIZE];
  const char *colon = strchr(desc, ':');
  const char *last = strrchr(desc, ':');
  if (colon == NULL || last == colon) error("malformed parameter '%s'", desc);
  snprintf(section_key, sizeof section_key, "%.*s", (int)(last - desc), desc);
  for (int i = 0; i < params->paramCount; i++)
    if (strcmp(params->data[i].name, section_key) == 0) {
      snprintf(params->data[i].value, PARSER_MAX_LINE_SIZE, "%s", last + 1);
      return;
    }
  if (params->paramCount == PARSER_MAX_NO_OF_PARAMS) error("too many parameters");
  struct parameter *p = &params->data[params->paramCount++];
  snprintf(p->name, sizeof p->name, "%s", section_key);
  snprintf(p->value, sizeof p->value, "%s", last + 1);
  p->used = 0;
  p->is_default = 0;
}

void parser_get_param_string(struct swift_params *params, const char *name, char *retParam) {
  for (int i = 0; i < params->paramCount; i++)
    if (strcmp(name, params->data[i].name) == 0) {
      if (params->data[i].is_default)
        error("fake parser: %s holds only a recorded default, not a value", name);
      strcpy(retParam, params->data[i].value);
      params->data[i].used = 1;
      return;
    }
  error("fake parser: no parameter %s", name);
}

double parser_get_param_double(struct swift_params *params, const char *name) {
  char value[PARSER_MAX_LINE_SIZE];
  parser_get_param_string(params, name, value);
  return strtod(value, NULL);
}

void units_init_from_params(struct unit_system *us, struct swift_params *params,
                            const char *category) {
  char key[PARSER_MAX_LINE_SIZE];
  double v;
  snprintf(key, sizeof key, "%s:UnitMass_in_cgs", category);
  us->UnitMass_in_cgs = parser_get_param_double(params, key);
  snprintf(key, sizeof key, "%s:UnitLength_in_cgs", category);
  us->UnitLength_in_cgs = parser_get_param_double(params, key);
  snprintf(key, sizeof key, "%s:UnitVelocity_in_cgs", category);
  v = parser_get_param_double(params, key);
  us->UnitTime_in_cgs = us->UnitLength_in_cgs / v;
  snprintf(key, sizeof key, "%s:UnitCurrent_in_cgs", category);
  us->UnitCurrent_in_cgs = parser_get_param_double(params, key);
  snprintf(key, sizeof key, "%s:UnitTemp_in_cgs", category);
  us->UnitTemperature_in_cgs = parser_get_param_double(params, key);
}

int units_are_equal(const struct unit_system *a, const struct unit_system *b) {
  return a->UnitMass_in_cgs == b->UnitMass_in_cgs &&
         a->UnitLength_in_cgs == b->UnitLength_in_cgs &&
         a->UnitTime_in_cgs == b->UnitTime_in_cgs &&
         a->UnitCurrent_in_cgs == b->UnitCurrent_in_cgs &&
         a->UnitTemperature_in_cgs == b->UnitTemperature_in_cgs;
}
