/* eoskit's tests, fake SWIFT tree: SWIFT's parameter store (its layout and
 * the getters the adapter and units_init_from_params() call). */
#ifndef SWIFT_PARSER_H
#define SWIFT_PARSER_H
#define PARSER_MAX_LINE_SIZE 256
#define PARSER_MAX_NO_OF_PARAMS 700
#define PARSER_MAX_NO_OF_SECTIONS 64
struct parameter {
  char name[PARSER_MAX_LINE_SIZE];
  char value[PARSER_MAX_LINE_SIZE];
  int used;
  int is_default;
};
struct section {
  char name[PARSER_MAX_LINE_SIZE];
};
struct swift_params {
  struct section section[PARSER_MAX_NO_OF_SECTIONS];
  struct parameter data[PARSER_MAX_NO_OF_PARAMS];
  int sectionCount;
  int paramCount;
  char fileName[PARSER_MAX_LINE_SIZE];
};
/* "Section:key:value", as SWIFT's -P option gives it. */
void parser_set_param(struct swift_params *params, const char *desc);
void parser_get_param_string(struct swift_params *params, const char *name, char *retParam);
double parser_get_param_double(struct swift_params *params, const char *name);
#endif
