/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit eval: the scripting interface.  Input and output forms are stable.
 *
 * The input is read and answered in blocks: a block ends after 4096 lines or
 * when no more input is waiting, and its answers are written and flushed
 * before the next line is read, so memory stays flat and a program that
 * writes a line and waits for the answer gets it.  The materials a block
 * names are loaded when first seen (eos_init_options.allow_partial: one that
 * cannot be loaded is reported once and its lines are not answered). */
#include <cerrno>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string_view>
#include <vector>

#include "commands.hpp"
#include "eos/functions.hpp"
#include "eos/module.hpp"
#include "eos/table_flags.hpp"

namespace eoskit::cli {

namespace {

constexpr size_t kBlockLines = 4096;

struct Query {
  long line;
  int id;
  double rho, u; /* SI */
};

/* A token for a message: at most 60 characters, control and non-ASCII
 * bytes as \xNN, quoted. */
std::string quote(std::string_view t) {
  std::string q = "'";
  size_t shown = 0;
  for (; shown < t.size() && q.size() < 61; ++shown) {
    const unsigned char c = (unsigned char)t[shown];
    if (c >= 0x20 && c < 0x7f && c != '\'' && c != '\\') {
      q += (char)c;
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      q += hex;
    }
  }
  q += "'";
  if (shown < t.size()) q += "... (" + std::to_string(t.size()) + " bytes)";
  return q;
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

/* A whole token as a number: every byte must belong to it (a NUL byte or any
 * other trailing byte makes it malformed). */
bool whole_long(std::string_view t, long &v) {
  const char *end = t.data() + t.size();
  auto r = std::from_chars(t.data(), end, v);
  if (r.ec == std::errc() && r.ptr == end) return true;
  if (t.empty() || t[0] != '+' || t.size() == 1 || t[1] == '-' || t[1] == '+') return false;
  r = std::from_chars(t.data() + 1, end, v);
  return r.ec == std::errc() && r.ptr == end;
}
enum class Number { ok, malformed, out_of_range };
Number whole_double(std::string_view t, double &v) {
  const char *end = t.data() + t.size();
  const auto r = std::from_chars(t.data(), end, v);
  if (r.ptr == end && r.ec == std::errc()) return Number::ok;
  if (r.ptr == end && r.ec == std::errc::result_out_of_range) return Number::out_of_range;
  /* strtod's other forms ("+1", hexadecimal), on a NUL-terminated copy. */
  if (t.empty() || std::memchr(t.data(), '\0', t.size())) return Number::malformed;
  const std::string s(t);
  char *e = nullptr;
  errno = 0;
  v = std::strtod(s.c_str(), &e);
  if (e != s.c_str() + s.size()) return Number::malformed;
  return errno == ERANGE ? Number::out_of_range : Number::ok;
}

/* The whitespace-separated tokens of a line before any '#' (at most 4 kept);
 * returns how many there are. */
size_t tokenize(std::string_view raw, std::string_view tok[4]) {
  const std::string_view text = raw.substr(0, raw.find('#'));
  size_t n = 0, k = 0;
  while (k < text.size()) {
    while (k < text.size() && is_space(text[k])) ++k;
    if (k == text.size()) break;
    const size_t b = k;
    while (k < text.size() && !is_space(text[k])) ++k;
    if (n < 4) tok[n] = text.substr(b, k - b);
    ++n;
  }
  return n;
}

/* " is outside the single-precision range of the kernels (...)" */
const std::string &range_text() {
  static const std::string text = [] {
    char t[160];
    std::snprintf(t, sizeof t,
                  " is outside the single-precision range of the kernels (%.9g to %.9g "
                  "in internal units)",
                  (double)FLT_MIN, (double)FLT_MAX);
    return std::string(t);
  }();
  return text;
}

/* Parses one input line; returns false with a message for a malformed one,
 * true with `blank` set for blank or comment-only lines. */
bool parse_line(std::string_view raw, Query &q, bool &blank, std::string &problem) {
  std::string_view tok[4];
  const size_t n = tokenize(raw, tok);
  blank = n == 0;
  if (blank) return true;
  if (n != 3) {
    problem = "expected 3 fields 'MAT_ID RHO U', got " + std::to_string(n);
    return false;
  }
  long id = 0;
  if (!whole_long(tok[0], id) || id < 0 || id > 999) {
    problem = "MAT_ID " + quote(tok[0]) + " is not an integer in 0..999";
    return false;
  }
  q.id = int(id);
  const char *names[2] = {"RHO", "U"};
  double *vals[2] = {&q.rho, &q.u};
  for (int j = 0; j < 2; ++j) {
    const Number r = whole_double(tok[j + 1], *vals[j]);
    if (r == Number::malformed) {
      problem = std::string(names[j]) + " " + quote(tok[j + 1]) + " is not a number";
      return false;
    }
    if (r == Number::out_of_range) {
      problem = std::string(names[j]) + " " + quote(tok[j + 1]) + range_text();
      return false;
    }
  }
  if (!std::isfinite(q.rho) || !(q.rho > 0.)) {
    problem = "RHO " + quote(tok[1]) + " must be a finite density > 0 (kg/m^3)";
    return false;
  }
  if (!std::isfinite(q.u) || q.u < 0.) {
    problem = "U " + quote(tok[2]) + " must be a finite specific internal energy >= 0 (J/kg)";
    return false;
  }
  return true;
}

/* Answered in single precision: a RHO or U the kernels would see as inf, 0
 * or a denormal (in internal units: known once the EoS is initialised) is
 * refused rather than silently changed.  "" when q is in range. */
std::string range_problem(std::string_view raw, const Query &q, double f_rho, double f_u) {
  const double rho = q.rho / f_rho, u = q.u / f_u;
  const bool rho_ok = rho >= FLT_MIN && rho <= FLT_MAX;
  if (rho_ok && (u == 0. || (u >= FLT_MIN && u <= FLT_MAX))) return "";
  std::string_view tok[4];
  tokenize(raw, tok);
  return (rho_ok ? "U " + quote(tok[2]) : "RHO " + quote(tok[1])) + range_text();
}

/* "%.9g" of v appended to out: std::to_chars in scientific notation with 8
 * decimals (correctly rounded, as printf) laid out as %g does -- fixed when
 * the exponent X is in [-4, 9), scientific otherwise, trailing zeros
 * dropped -- at half the cost of snprintf. */
void append_g9(std::string &out, double v) {
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific, 8);
  const char *e = static_cast<const char *>(std::memchr(buf, 'e', (size_t)(r.ptr - buf)));
  if (!e) { /* inf, nan */
    out.append(buf, r.ptr);
    return;
  }
  int X = 0; /* the exponent: [+-]digits, not NUL-terminated */
  std::from_chars(e + 2, r.ptr, X);
  if (e[1] == '-') X = -X;
  char res[40];
  int n = 0;
  const char *m = buf;
  if (*m == '-') res[n++] = *m++;
  char dig[9] = {'0', '0', '0', '0', '0', '0', '0', '0', '0'};
  int nd = 0;
  for (const char *q = m; q < e && nd < 9; ++q)
    if (*q != '.') dig[nd++] = *q;
  int last = nd - 1; /* the last significant digit */
  while (last > 0 && dig[last] == '0') --last;
  if (X < -4 || X >= 9) {
    res[n++] = dig[0];
    if (last > 0) {
      res[n++] = '.';
      for (int k = 1; k <= last; ++k) res[n++] = dig[k];
    }
    for (const char *q = e; q < r.ptr; ++q) res[n++] = *q;
  } else if (X >= 0) {
    for (int k = 0; k <= X; ++k) res[n++] = dig[k];
    if (last > X) {
      res[n++] = '.';
      for (int k = X + 1; k <= last; ++k) res[n++] = dig[k];
    }
  } else {
    res[n++] = '0';
    res[n++] = '.';
    for (int k = 0; k < -X - 1; ++k) res[n++] = '0';
    for (int k = 0; k <= last; ++k) res[n++] = dig[k];
  }
  out.append(res, (size_t)n);
}

class Evaluator {
 public:
  Evaluator(std::ostream &err, const EvalOptions &opt) : err_(err), opt_(opt) {
    for (const auto &m : module::materials()) supported_.insert(m.id);
  }
  ~Evaluator() {
    if (eos_is_initialised()) eos_clean();
  }

  /* Initialises with the materials seen so far (all of them, again, when a
   * new one appears: eos_init builds the set at once).  False: a failure that
   * stops eval (the parameter file), reported. */
  bool load(const std::set<int> &ids) {
    if (eos_is_initialised()) eos_clean();
    const std::vector<int> list(ids.begin(), ids.end());
    static const int none = -1;
    eos_init_options options{};
    options.parameter_file = opt_.params.empty() ? nullptr : opt_.params.c_str();
    options.table_directory = opt_.tables.empty() ? nullptr : opt_.tables.c_str();
    options.material_ids = list.empty() ? &none : list.data();
    options.num_material_ids = list.size();
    options.allow_partial = 1;
#if defined(EOS_PLANETARY)
    options.verbose = list.empty() ? 0 : 1;
#endif
    eos_error_handler_t *old = eos_set_error_handler(nullptr);
    const int rc = eos_init_with_options(&options);
    eos_set_error_handler(old);
    if (rc != EOS_SUCCESS) {
      err_ << "eoskit eval: " << eos_last_error_message() << "\n";
      return false;
    }
    f_rho_ = eos_internal_to_si(eos_quantity_density);
    f_u_ = eos_internal_to_si(eos_quantity_specific_energy);
    f_P_ = eos_internal_to_si(eos_quantity_pressure);
    f_c_ = eos_internal_to_si(eos_quantity_velocity);
    f_T_ = eos_internal_to_si(eos_quantity_temperature);
    f_s_ = eos_internal_to_si(eos_quantity_specific_entropy);
    loaded_.clear();
    for (const auto &m : module::materials()) {
      if (m.loaded) loaded_.insert(m.id);
      if (!m.error.empty() && !failed_.count(m.id)) {
        failed_[m.id] = 0;
        err_ << "eoskit eval: material " << m.id << " (" << m.name
             << ") could not be loaded, its lines are not answered: " << m.error << "\n";
      }
    }
#if defined(EOS_PLANETARY)
    if (!list.empty()) {
      std::ostringstream names;
      int n = 0;
      for (const auto &m : module::materials())
        if (m.loaded) names << (n++ ? ", " : "") << m.id << " (" << m.name << ")";
      err_ << "eoskit eval: loaded " << n << " of " << supported_.size()
           << " materials, only those in the input: " << (n ? names.str() : "none") << "\n";
    }
#endif
    return true;
  }

  /* Answers `in` block by block; returns the exit status. */
  int run(std::istream &in, std::ostream &out) {
    /* A block: its lines in order, each a query (raw kept for a message) or
     * a problem; the entries are reused from block to block. */
    struct Entry {
      Query q;
      std::string raw, problem;
    };
    std::vector<Entry> block(kBlockLines);
    std::string line, answers;
    long n = 0;
    bool eof = false;
    while (!eof) {
      size_t count = 0;
      bool fresh = false;
      while (count < kBlockLines) {
        if (!std::getline(in, line)) {
          eof = true;
          break;
        }
        ++n;
        Entry &e = block[count];
        e.q = Query{n, 0, 0., 0.};
        e.problem.clear();
        bool blank = false;
        if (!parse_line(line, e.q, blank, e.problem)) {
          ++count;
        } else if (!blank && !supported_.count(e.q.id)) {
          std::ostringstream ids;
          for (int id : supported_) ids << (ids.tellp() > 0 ? ", " : "") << id;
          e.problem = "material " + std::to_string(e.q.id) +
                      " is not available in this build (" EOSKIT_EOS_NAME ": " + ids.str() + ")";
          ++count;
        } else if (!blank) {
          e.raw.assign(line);
          fresh |= seen_.insert(e.q.id).second;
          ++count;
        }
        /* Nothing more is waiting: answer before blocking on the next read. */
        if (in.rdbuf()->in_avail() <= 0) break;
      }
      /* The parameter file is read even when no line needs a material. */
      if ((fresh || (eof && !eos_is_initialised())) && !load(seen_)) return 1;
      answers.clear();
      for (size_t k = 0; k < count; ++k) {
        Entry &e = block[k];
        if (e.problem.empty()) e.problem = range_problem(e.raw, e.q, f_rho_, f_u_);
        if (!e.problem.empty()) {
          err_ << "eoskit eval: <stdin>:" << e.q.line << ": " << e.problem << "\n";
          status_ = 1;
          continue;
        }
        answer(e.q, answers);
      }
      errno = 0;
      out.write(answers.data(), (std::streamsize)answers.size());
      out.flush();
      if (!out) {
        const int e = errno;
        err_ << "eoskit eval: cannot write the answers to standard output ("
             << (e ? std::strerror(e) : "write error") << ") after line " << n << "\n";
        return 1;
      }
    }
    if (in.bad()) {
      err_ << "eoskit eval: cannot read standard input (" << std::strerror(errno) << ")\n";
      status_ = 1;
    }
    for (const auto &[id, lines] : failed_)
      if (lines > 0)
        err_ << "eoskit eval: " << lines << " line" << (lines == 1 ? "" : "s") << " of material "
             << id << " not answered (it could not be loaded)\n";
    err_ << outside_.report("eoskit eval: ");
    return status_;
  }

 private:
  void answer(const Query &q, std::string &out) {
    if (!loaded_.count(q.id)) {
      ++failed_[q.id];
      status_ = 1;
      return;
    }
    const float rho = float(q.rho / f_rho_), u = float(q.u / f_u_);
    const double P = eos_call<gas_pressure_from_internal_energy>(rho, u, q.id) * f_P_;
    const double c = eos_call<gas_soundspeed_from_internal_energy>(rho, u, q.id) * f_c_;
    const double T = eos_call<gas_temperature_from_internal_energy>(rho, u, q.id) * f_T_;
    const double s = eos_call<gas_specific_entropy_from_internal_energy>(rho, u, q.id) * f_s_;
    outside_.add(q.id, out_of_table(rho, u, q.id));
    out += std::to_string(q.id);
    for (double v : {q.rho, q.u, P, c, T, s}) {
      out += ' ';
      append_g9(out, v);
    }
    out += '\n';
  }

  std::ostream &err_;
  const EvalOptions &opt_;
  std::set<int> supported_, seen_, loaded_;
  std::map<int, long> failed_; /* material that could not be loaded -> lines skipped */
  OutOfTableCounts outside_;   /* states outside their material's table */
  double f_rho_ = 1., f_u_ = 1., f_P_ = 1., f_c_ = 1., f_T_ = 1., f_s_ = 1.;
  int status_ = 0;
};

}  // namespace

int run_eval(std::istream &in, std::ostream &out, std::ostream &err, const EvalOptions &opt) {
  Evaluator e(err, opt);
  return e.run(in, out);
}

}  // namespace eoskit::cli
