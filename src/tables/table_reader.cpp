/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: readers for SWIFT's HM80 and SESAME-style text tables.
 *
 * Speed comes from reading the whole file into one buffer and parsing it
 * with std::from_chars (locale-independent, no allocation, no stdio per
 * value); line numbers are counted only while skipping whitespace, since no
 * number can contain a newline. */
#include "table_reader.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <new>
#include <sstream>
#include <system_error>

#include "eos/error.hpp"

namespace eoskit {
namespace tables {
namespace {

inline bool is_space(char ch) {
  return ch == ' ' || ch == '\n' || ch == '\t' || ch == '\r' || ch == '\v' ||
         ch == '\f';
}

/* Tokens are quoted in messages; keep them short and printable so a binary
 * file cannot flood or garble the terminal. */
std::string quote(const char *b, const char *e) {
  constexpr std::ptrdiff_t kMax = 40;
  std::string out = "'";
  const char *stop = (e - b > kMax) ? b + kMax : e;
  for (const char *q = b; q < stop; ++q) {
    const unsigned char ch = static_cast<unsigned char>(*q);
    if (ch >= 0x20 && ch < 0x7f && ch != '\'') {
      out += static_cast<char>(ch);
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", ch);
      out += hex;
    }
  }
  out += (stop < e) ? "...'" : "'";
  return out;
}

std::string fmt_double(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

/* from_chars reports overflow and underflow without a value; decide which
 * from the literal's decimal exponent so that 1e400 becomes inf (and is then
 * treated like a written "inf") and 1e-400 becomes 0. */
double out_of_range_value(const char *b, const char *e) {
  const bool negative = (*b == '-');
  if (*b == '-' || *b == '+') ++b;
  bool seen_point = false, seen_digit = false;
  long int_digits = 0, frac_zeros = 0;
  const char *q = b;
  for (; q < e && ((*q >= '0' && *q <= '9') || *q == '.'); ++q) {
    if (*q == '.') {
      seen_point = true;
    } else if (!seen_digit && *q == '0') {
      if (seen_point) ++frac_zeros;
    } else {
      seen_digit = true;
      if (!seen_point) ++int_digits;
    }
  }
  long magnitude = int_digits > 0 ? int_digits - 1 : -(frac_zeros + 1);
  if (q < e && (*q == 'e' || *q == 'E')) {
    ++q;
    const bool exp_negative = (q < e && *q == '-');
    if (q < e && (*q == '+' || *q == '-')) ++q;
    long x = 0;
    const auto r = std::from_chars(q, e, x);
    if (r.ec == std::errc::result_out_of_range || x > 1000000000L)
      x = 1000000000L;
    magnitude += exp_negative ? -x : x;
  }
  const double inf = std::numeric_limits<double>::infinity();
  if (magnitude > 0) return negative ? -inf : inf;
  return negative ? -0.0 : 0.0;
}

/* The file in one buffer, read() straight into uninitialised memory (a
 * std::string would zero it first, and fread() copies through its own
 * buffer), in two steps so that a file that is not a table is refused
 * before its body is read: the constructor reads the first kProbeBytes
 * (header, version_date and grid sizes are there), read_rest() the rest, at
 * most max_bytes in all (a limit the grid sizes set).  Pipes, whose size is
 * not known, are read in growing steps up to the same limit. */
class FileText {
 public:
  FileText(const char *format, const std::string &path) : format_(format), path_(path) {
    errno = 0;
    fd_.fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd_.fd < 0) fail("open", errno);
    struct stat st;
    if (::fstat(fd_.fd, &st) != 0) fail("read", errno);
    if (S_ISDIR(st.st_mode)) fail("read", EISDIR);
    if (S_ISREG(st.st_mode)) file_size_ = static_cast<std::uint64_t>(st.st_size);
    read_upto(kProbeBytes);
  }

  /* The whole file is in the buffer. */
  bool complete() const { return eof_; }

  /* Reads the rest of the file; throws EOS_EPARSE if it holds more than
   * max_bytes in all (what names the grid sizes that set the limit). */
  void read_rest(std::uint64_t max_bytes, const std::string &what) {
    const std::uint64_t known = file_size_ > size_ ? file_size_ : size_;
    if (known > max_bytes) too_large(known, max_bytes, what);
    if (file_size_ > size_) reserve(static_cast<size_t>(file_size_) + 1);
    while (!eof_) {
      read_upto(file_size_ > size_ ? static_cast<size_t>(file_size_) + 1
                                   : size_ + (size_t(1) << 20));
      if (size_ > max_bytes) too_large(size_, max_bytes, what);
    }
  }

  const char *data() const { return buf_.get(); }
  size_t size() const { return size_; }

 private:
  struct Fd {
    int fd = -1;
    ~Fd() {
      if (fd >= 0) ::close(fd);
    }
  };

  [[noreturn]] void fail(const char *what, int err) const {
    throw Error(EOS_EFILE, std::string("cannot ") + what + " " + format_ + " table '" + path_ +
                               "': " + (err ? std::strerror(err) : "unknown error"));
  }

  [[noreturn]] void too_large(std::uint64_t have, std::uint64_t max_bytes,
                              const std::string &what) const {
    throw Error(EOS_EPARSE, std::string(format_) + " table '" + path_ + "': the file has " +
                                (file_size_ ? "" : "at least ") + std::to_string(have) +
                                " bytes, more than the " + std::to_string(max_bytes) +
                                " that its header and " + what + " (at most " +
                                std::to_string(kMaxBytesPerValue) +
                                " bytes each) can take; expected a table whose size matches "
                                "its grid sizes (not read further)");
  }

  void reserve(size_t cap) {
    if (cap <= cap_) return;
    std::unique_ptr<char[]> b(new char[cap]);
    if (size_) std::memcpy(b.get(), buf_.get(), size_);
    buf_ = std::move(b);
    cap_ = cap;
  }

  /* Reads until the buffer holds at least limit bytes or the file ends. */
  void read_upto(size_t limit) {
    while (!eof_ && size_ < limit) {
      if (size_ == cap_)
        reserve(cap_ ? 2 * cap_
                     : (file_size_ ? static_cast<size_t>(std::min<std::uint64_t>(
                                         file_size_ + 1, limit))
                                   : size_t(1) << 16));
      const ssize_t got = ::read(fd_.fd, buf_.get() + size_, std::min(cap_, limit) - size_);
      if (got < 0) {
        if (errno == EINTR) continue;
        fail("read", errno);
      }
      if (got == 0) eof_ = true;
      size_ += static_cast<size_t>(got);
    }
  }

  const char *format_;
  const std::string &path_;
  Fd fd_;
  std::unique_ptr<char[]> buf_;
  size_t size_ = 0, cap_ = 0;
  std::uint64_t file_size_ = 0; /* 0: not a regular file (or empty) */
  bool eof_ = false;
};

struct Token {
  const char *b = nullptr;
  const char *e = nullptr;
  long line = 0;
};

class Parser {
 public:
  Parser(const char *format, const std::string &path, const FileText &buf)
      : format_(format),
        path_(path),
        p_(buf.data()),
        begin_(buf.data()),
        end_(buf.data() + buf.size()) {}

  [[noreturn]] void fail(int status, long line, const std::string &what) const {
    throw Error(status, std::string(format_) + " table '" + path_ +
                            "', line " + std::to_string(line) + ": " + what);
  }

  /* The line a truncation is reported at: the last line of the file, not
   * the empty "line" after its final newline. */
  long last_line() const {
    long n = 1;
    for (const char *q = begin_; q < end_; ++q)
      if (*q == '\n') ++n;
    if (end_ > begin_ && end_[-1] == '\n') --n;
    return n;
  }

  [[noreturn]] void fail_eof(const std::string &what) const {
    if (partial_)
      throw Error(EOS_EPARSE, std::string(format_) + " table '" + path_ +
                                  "': no complete header in the first " +
                                  std::to_string(kProbeBytes) + " bytes (expected " +
                                  std::to_string(header_lines_) +
                                  " '#' header lines, the version_date and the grid sizes " +
                                  "there; " + what + ")");
    throw Error(EOS_EPARSE, std::string(format_) + " table '" + path_ +
                                "', line " + std::to_string(last_line()) +
                                " (end of file): " + what);
  }

  /* While only the start of the file is read: parse up to its last full
   * line (no token is cut), and report an end there as a header that does
   * not fit. */
  void limit_to_lines() {
    const char *q = end_;
    while (q > p_ && q[-1] != '\n') --q;
    if (q > p_) end_ = q;
    partial_ = true;
  }

  /* After the buffer was read to its end (and may have moved). */
  void rebase(const FileText &buf) {
    const std::ptrdiff_t off = p_ - begin_;
    begin_ = buf.data();
    p_ = begin_ + off;
    end_ = begin_ + buf.size();
    partial_ = false;
  }

  std::uint64_t offset() const { return static_cast<std::uint64_t>(p_ - begin_); }

  void skip_header(int n) {
    if (end_ - p_ >= 3 && std::memcmp(p_, "\xEF\xBB\xBF", 3) == 0) p_ += 3;
    for (int i = 1; i <= n; ++i) {
      if (p_ >= end_)
        fail_eof("too few header lines: the file has " +
                 std::to_string(i - 1) + " line(s), expected " +
                 std::to_string(n) + " '#' header lines before the " +
                 "version_date");
      const char *q = p_;
      while (q < end_ && (*q == ' ' || *q == '\t')) ++q;
      if (q >= end_ || *q != '#') {
        const char *e = q;
        while (e < end_ && *e != '\n' && *e != '\r') ++e;
        fail(EOS_EPARSE, line_,
             "expected header line " + std::to_string(i) + " of " +
                 std::to_string(n) + " to start with '#', found " +
                 (e > q ? quote(q, e) : std::string("an empty line")) +
                 " (too few header lines?)");
      }
      const void *nl = std::memchr(q, '\n', static_cast<size_t>(end_ - q));
      if (nl == nullptr) {
        p_ = end_;
        if (i < n)
          fail_eof("too few header lines: the file has " + std::to_string(i) +
                   " line(s), expected " + std::to_string(n) +
                   " '#' header lines before the version_date");
      } else {
        p_ = static_cast<const char *>(nl) + 1;
        ++line_;
      }
    }
  }

  /* Moves to the next token; false at the end of the buffer. */
  bool next(Token &t) {
    while (p_ < end_ && is_space(*p_)) {
      if (*p_ == '\n') ++line_;
      ++p_;
    }
    if (p_ >= end_) return false;
    t.b = p_;
    t.line = line_;
    const char *q = p_;
    while (q < end_ && !is_space(*q)) ++q;
    t.e = q;
    p_ = q;
    return true;
  }

  /* The hot path: one number straight from the buffer.  Returns false at
   * end of file; throws on a token that is not a number. */
  bool next_double(double &v, long &line, const char *expected) {
    while (p_ < end_ && is_space(*p_)) {
      if (*p_ == '\n') ++line_;
      ++p_;
    }
    if (p_ >= end_) return false;
    line = line_;
    const auto r = std::from_chars(p_, end_, v);
    if (r.ec == std::errc() && (r.ptr == end_ || is_space(*r.ptr))) {
      p_ = r.ptr;
      return true;
    }
    Token t;
    next(t);
    v = token_double(t, expected);
    return true;
  }

  /* The slow path, also used for tokens already split off: accepts a
   * leading '+', which from_chars does not, and out-of-range literals. */
  double token_double(const Token &t, const char *expected) const {
    const char *b = t.b;
    if (t.e - b >= 2 && *b == '+' && b[1] != '-' && b[1] != '+') ++b;
    double v = 0;
    const auto r = std::from_chars(b, t.e, v);
    if (r.ptr == t.e && r.ec == std::errc()) return v;
    if (r.ptr == t.e && r.ec == std::errc::result_out_of_range)
      return out_of_range_value(b, t.e);
    fail(EOS_EPARSE, t.line,
         std::string("expected ") + expected + ", found non-numeric token " +
             quote(t.b, t.e));
  }

  long token_long(const Token &t, const char *expected) const {
    const char *b = t.b;
    if (t.e - b >= 2 && *b == '+' && b[1] != '-' && b[1] != '+') ++b;
    long v = 0;
    const auto r = std::from_chars(b, t.e, v);
    if (r.ptr == t.e && r.ec == std::errc()) return v;
    if (r.ptr == t.e && r.ec == std::errc::result_out_of_range)
      fail(EOS_EPARSE, t.line,
           std::string("expected ") + expected + ", found " +
               quote(t.b, t.e) + ", which is out of range");
    fail(EOS_EPARSE, t.line,
         std::string("expected ") + expected + ", found non-integer token " +
             quote(t.b, t.e));
  }

  long read_version_date(long expected) {
    Token t;
    if (!next(t))
      fail_eof("file ends before the version_date (YYYYMMDD) that follows "
               "the header lines");
    if (*t.b == '#')
      fail(EOS_EPARSE, t.line,
           std::string("expected the version_date (YYYYMMDD), found another "
                       "'#' header line ") +
               quote(t.b, t.e) + "; the " + format_ + " format has exactly " +
               std::to_string(header_lines_) + " header lines");
    const long v = token_long(t, "the version_date as an integer YYYYMMDD");
    const long month = (v / 100) % 100, day = v % 100;
    if (v < 10000101L || v > 99991231L || month < 1 || month > 12 ||
        day < 1 || day > 31)
      fail(EOS_EPARSE, t.line,
           "expected the version_date as an 8-digit YYYYMMDD date, found " +
               quote(t.b, t.e));
    if (expected != 0 && v != expected)
      fail(EOS_EVERSION, t.line,
           "version_date " + std::to_string(v) + " does not match the " +
               "expected " + std::to_string(expected) +
               " (YYYYMMDD): the file is another revision of the table; " +
               "rerun examples/EoSTables/get_eos_tables.sh to fetch the " +
               "current table");
    return v;
  }

  int read_count(const char *name) {
    Token t;
    const std::string expected =
        std::string("the grid size ") + name + " (an integer from 2 to " +
        std::to_string(kMaxAxisPoints) + ")";
    if (!next(t)) fail_eof("file ends before " + expected);
    const long n = token_long(t, expected.c_str());
    if (n < 2 || n > kMaxAxisPoints)
      fail(EOS_EPARSE, t.line,
           std::string("bad grid size ") + name + " = " + std::to_string(n) +
               ", expected an integer from 2 to " +
               std::to_string(kMaxAxisPoints));
    return static_cast<int>(n);
  }

  /* A finite header value (HM80 grid limits). */
  double read_finite(const char *name, long &line) {
    Token t;
    const std::string expected = std::string("a finite number ") + name;
    if (!next(t)) fail_eof("file ends before " + expected);
    const double v = token_double(t, expected.c_str());
    if (!std::isfinite(v))
      fail(EOS_EPARSE, t.line,
           std::string(name) + " is " + quote(t.b, t.e) +
               ", expected a finite number");
    line = t.line;
    return v;
  }

  /* An axis must be finite, non-negative and strictly increasing, or no
   * interpolation over it can work. */
  std::vector<double> read_axis(const char *name, const char *unit, int n,
                                const char *count_name, std::vector<long> *lines = nullptr) {
    std::vector<double> a(static_cast<size_t>(n));
    if (lines) lines->assign(static_cast<size_t>(n), 0);
    const std::string expected = std::string("a number ") + name + " (" +
                                 unit + ")";
    long prev_line = 0;
    for (int i = 0; i < n; ++i) {
      double v = 0;
      long line = 0;
      if (!next_double(v, line, expected.c_str()))
        fail_eof("file ends after " + std::to_string(i) + " of the " +
                 std::to_string(n) + " values of the " + name +
                 " axis (expected " + count_name + " = " + std::to_string(n) +
                 " values)");
      const std::string at =
          std::string(name) + "[" + std::to_string(i) + "] = ";
      if (!std::isfinite(v))
        fail(EOS_EPARSE, line,
             at + fmt_double(v) + ", expected a finite " + name + " (" +
                 unit + ")");
      if (v < 0)
        fail(EOS_EPARSE, line,
             at + fmt_double(v) + ", expected a non-negative " + name +
                 " (" + unit + ")");
      if (i > 0 && !(v > a[i - 1]))
        fail(EOS_EPARSE, line,
             std::string("the ") + name + " axis is not strictly " +
                 "increasing at index " + std::to_string(i) + ": found " +
                 at + fmt_double(v) + " after " + name + "[" +
                 std::to_string(i - 1) + "] = " + fmt_double(a[i - 1]) +
                 " (line " + std::to_string(prev_line) + "), expected a " +
                 "value greater than " + fmt_double(a[i - 1]));
      a[static_cast<size_t>(i)] = v;
      if (lines) (*lines)[static_cast<size_t>(i)] = line;
      prev_line = line;
    }
    return a;
  }

  /* Whatever follows the table means the counts and the data disagree. */
  void expect_end(std::uint64_t values_read, const std::string &counts) {
    Token t;
    if (!next(t)) return;
    double v = 0;
    const auto r = std::from_chars(
        (t.e - t.b >= 2 && *t.b == '+') ? t.b + 1 : t.b, t.e, v);
    const bool numeric = (r.ptr == t.e) && (r.ec == std::errc() ||
                                            r.ec == std::errc::result_out_of_range);
    fail(EOS_EPARSE, t.line,
         std::string(numeric ? "trailing extra numeric data " :
                               "unexpected trailing text ") +
             quote(t.b, t.e) + " after the " + std::to_string(values_read) +
             " data values that " + counts + " call for; expected the end " +
             "of the file");
  }

  /* Upper bound on how many more tokens the buffer can hold (each needs a
   * character and a separator), to refuse absurd allocations up front. */
  std::uint64_t max_tokens_left() const {
    return (static_cast<std::uint64_t>(end_ - p_) + 1) / 2;
  }

  void set_header_lines(int n) { header_lines_ = n; }

 private:
  const char *format_;
  const std::string &path_;
  const char *p_;
  const char *begin_;
  const char *end_;
  long line_ = 1;
  int header_lines_ = 0;
  bool partial_ = false;
};

/* format, once expected is known to be 0 or a YYYYMMDD date. */
const char *checked_format(const char *format, const std::string &path, long expected) {
  if (expected != 0 && (expected < 10000101L || expected > 99991231L))
    throw Error(EOS_EINVAL, std::string("reading ") + format + " table '" +
                                path + "': expected_version_date " +
                                std::to_string(expected) +
                                " is neither 0 nor a YYYYMMDD date");
  return format;
}

/* What both formats start with: the file, its '#' header lines and the
 * version_date after them. */
struct TableText {
  TableText(const char *format, const std::string &path, int header_lines, long expected)
      : buf(checked_format(format, path, expected), path), in(format, path, buf) {
    in.set_header_lines(header_lines);
    if (!buf.complete()) in.limit_to_lines();
    in.skip_header(header_lines);
    version_date = in.read_version_date(expected);
  }

  /* Once the grid sizes are known: the rest of the file, refused if it is
   * larger than `values` numbers can take (counts describes the sizes). */
  void read_body(std::uint64_t values, const std::string &counts) {
    if (buf.complete()) return;
    const std::uint64_t max_bytes = in.offset() + values * kMaxBytesPerValue;
    buf.read_rest(max_bytes, counts + " (" + std::to_string(values) + " values)");
    in.rebase(buf);
  }

  FileText buf;
  Parser in;
  long version_date = 0;
};

/* The contract is that only eoskit::Error leaves this file: an allocation
 * failure (or any library exception) becomes one with the file's name. */
template <class F>
auto guarded(const char *what, const char *format, const std::string &path,
             F &&f) -> decltype(f()) {
  try {
    return f();
  } catch (const Error &) {
    throw;
  } catch (const std::bad_alloc &) {
    throw Error(EOS_ENOMEM, std::string("out of memory ") + what + " " +
                                format + " table '" + path + "'");
  } catch (const std::exception &e) {
    throw Error(EOS_FAILURE, std::string("unexpected failure ") + what +
                                 " " + format + " table '" + path +
                                 "': " + e.what());
  }
}

Hm80Table parse_hm80(const std::string &path, long expected_version_date) {
  TableText text("HM80", path, kHm80HeaderLines, expected_version_date);
  Parser &in = text.in;
  Hm80Table t;
  t.path = path;
  t.version_date = text.version_date;

  long line_rho = 0, line_u = 0, unused = 0;
  t.log_rho_min = in.read_finite("log_rho_min", unused);
  t.log_rho_max = in.read_finite("log_rho_max", line_rho);
  t.num_rho = in.read_count("num_rho");
  t.log_u_min = in.read_finite("log_u_min", unused);
  t.log_u_max = in.read_finite("log_u_max", line_u);
  t.num_u = in.read_count("num_u");
  if (!(t.log_rho_max > t.log_rho_min))
    in.fail(EOS_EPARSE, line_rho,
            "log_rho_max = " + fmt_double(t.log_rho_max) +
                " is not above log_rho_min = " + fmt_double(t.log_rho_min) +
                ", expected log_rho_min < log_rho_max");
  if (!(t.log_u_max > t.log_u_min))
    in.fail(EOS_EPARSE, line_u,
            "log_u_max = " + fmt_double(t.log_u_max) +
                " is not above log_u_min = " + fmt_double(t.log_u_min) +
                ", expected log_u_min < log_u_max");
  /* Same as SWIFT: the endpoints are grid points. */
  t.log_rho_step = (t.log_rho_max - t.log_rho_min) / (t.num_rho - 1);
  t.log_u_step = (t.log_u_max - t.log_u_min) / (t.num_u - 1);

  const std::uint64_t cells =
      static_cast<std::uint64_t>(t.num_rho) * static_cast<std::uint64_t>(t.num_u);
  const std::uint64_t total = 2 * cells;
  const std::string counts = "num_rho = " + std::to_string(t.num_rho) +
                             " and num_u = " + std::to_string(t.num_u);
  text.read_body(total, counts);
  /* Only allocate what the file can possibly fill; a truncated file with a
   * huge count is still parsed to the end to say how much it holds. */
  const bool store = total <= in.max_tokens_left();
  if (store) {
    t.P.resize(cells);
    t.T.resize(cells);
  }
  std::uint64_t k = 0;
  for (int part = 0; part < 2; ++part) {
    double *out = store ? (part == 0 ? t.P.data() : t.T.data()) : nullptr;
    const char *what = part == 0 ? "a pressure P (Pa)" : "a temperature T (K)";
    for (std::uint64_t i = 0; i < cells; ++i, ++k) {
      double v = 0;
      long line = 0;
      if (!in.next_double(v, line, what))
        in.fail_eof("file ends after " + std::to_string(k) + " of the " +
                    std::to_string(total) + " data values (expected " +
                    "num_rho*num_u = " + std::to_string(cells) +
                    " pressures then as many temperatures, for " + counts +
                    ")");
      if (out) out[i] = v;
    }
  }
  in.expect_end(total, counts);
  return t;
}

SesameTable parse_sesame(const std::string &path,
                         long expected_version_date) {
  TableText text("SESAME", path, kSesameHeaderLines, expected_version_date);
  Parser &in = text.in;
  SesameTable t;
  t.path = path;
  t.version_date = text.version_date;
  t.num_rho = in.read_count("num_rho");
  t.num_T = in.read_count("num_T");
  const std::string counts = "num_rho = " + std::to_string(t.num_rho) +
                             " and num_T = " + std::to_string(t.num_T);
  text.read_body(static_cast<std::uint64_t>(t.num_rho) + t.num_T +
                     4 * static_cast<std::uint64_t>(t.num_rho) * t.num_T,
                 counts);

  /* Axes are at most kMaxAxisPoints long, so allocating them is safe. */
  t.rho = in.read_axis("rho", "kg/m^3", t.num_rho, "num_rho", &t.rho_line);
  t.T = in.read_axis("T", "K", t.num_T, "num_T");

  const std::uint64_t cells =
      static_cast<std::uint64_t>(t.num_rho) * static_cast<std::uint64_t>(t.num_T);
  const std::uint64_t total = 4 * cells;
  const bool store = total <= in.max_tokens_left();
  if (store) {
    t.u.resize(cells);
    t.P.resize(cells);
    t.c.resize(cells);
    t.s.resize(cells);
  }
  double *cols[4] = {t.u.data(), t.P.data(), t.c.data(), t.s.data()};
  static const char *const kWhat[4] = {
      "a specific internal energy u (J/kg)", "a pressure P (Pa)",
      "a sound speed c (m/s)", "a specific entropy s (J/K/kg)"};
  const size_t nT = static_cast<size_t>(t.num_T);
  std::uint64_t k = 0;
  /* File order is T outer, rho inner; memory order is rho outer. */
  for (int i_T = 0; i_T < t.num_T; ++i_T) {
    for (int i_rho = 0; i_rho < t.num_rho; ++i_rho) {
      const size_t at = static_cast<size_t>(i_rho) * nT + static_cast<size_t>(i_T);
      for (int q = 0; q < 4; ++q, ++k) {
        double v = 0;
        long line = 0;
        if (!in.next_double(v, line, kWhat[q]))
          in.fail_eof("file ends after " + std::to_string(k) + " of the " +
                      std::to_string(total) + " data values (expected " +
                      "num_rho*num_T = " + std::to_string(cells) +
                      " rows of u P c s for " + counts + "; stopped in the " +
                      "row for i_rho = " + std::to_string(i_rho) +
                      ", i_T = " + std::to_string(i_T) + ")");
        if (store) cols[q][at] = v;
      }
    }
  }
  in.expect_end(total, counts);
  return t;
}

}  // namespace

Hm80Table read_hm80_table(const std::string &path,
                          long expected_version_date) {
  return guarded("reading", "HM80", path,
                 [&] { return parse_hm80(path, expected_version_date); });
}

SesameTable read_sesame_table(const std::string &path,
                              long expected_version_date) {
  return guarded("reading", "SESAME", path,
                 [&] { return parse_sesame(path, expected_version_date); });
}

/* ------------------------------------------------------------------------ */

bool TableDefects::clean() const {
  const Defect *all[] = {&non_finite,       &P_non_positive, &P_too_large,
                         &P_isolated_drop,  &P_isolated_spike,
                         &u_non_positive,   &u_decreasing,   &u_flat,
                         &c_non_positive,   &c_decreasing,
                         &c_independent_of_T, &s_non_positive, &P_decreasing,
                         &T_non_positive,   &T_decreasing};
  for (const Defect *d : all)
    if (d->count != 0) return false;
  return true;
}

std::vector<TableDefects::Kind> TableDefects::kinds() const {
  const long entries = static_cast<long>(num_rho) * num_T;
  const long steps = static_cast<long>(num_rho) * (num_T > 0 ? num_T - 1 : 0);
  const bool hm80 = format == "HM80";
  std::vector<Kind> k = {
      {"non_finite", "non-finite (NaN/inf) values", &non_finite, (hm80 ? 2 : 4) * entries,
       "values"},
      {"P_non_positive", "P <= 0", &P_non_positive, entries, "entries"},
      {"P_too_large", "P > 1e30 Pa", &P_too_large, entries, "entries"},
      {"P_isolated_drop", "isolated P drops (>1e6x below both neighbours)", &P_isolated_drop,
       entries, "entries"},
      {"P_isolated_spike", "isolated P spikes (>1e6x above both neighbours)",
       &P_isolated_spike, entries, "entries"}};
  const std::vector<Kind> sesame = {
      {"u_non_positive", "u <= 0", &u_non_positive, entries, "entries"},
      {"u_decreasing", "u falling with T", &u_decreasing, steps, "T-steps"},
      {"u_flat", "u constant between neighbouring T", &u_flat, steps, "T-steps"},
      {"c_non_positive", "c <= 0", &c_non_positive, entries, "entries"},
      {"c_decreasing", "c falling with T", &c_decreasing, steps, "T-steps"},
      {"c_independent_of_T", "rows with c independent of T", &c_independent_of_T, num_rho,
       "rho rows"},
      {"s_non_positive", "s <= 0", &s_non_positive, entries, "entries"}};
  const std::vector<Kind> hm = {
      {"P_decreasing", "P falling with u", &P_decreasing, steps, "u-steps"},
      {"T_non_positive", "T <= 0", &T_non_positive, entries, "entries"},
      {"T_decreasing", "T falling with u", &T_decreasing, steps, "u-steps"}};
  k.insert(k.end(), hm80 ? hm.begin() : sesame.begin(), hm80 ? hm.end() : sesame.end());
  return k;
}

std::string TableDefects::summary() const {
  std::ostringstream os;
  const char *axis = (format == "HM80") ? "i_u" : "i_T";
  os << path << " (" << format << ", " << num_rho << " x " << num_T << "): ";
  if (clean()) {
    os << "no defects found";
    return os.str();
  }
  os << "defects found";
  for (const Kind &k : kinds()) {
    const Defect &d = *k.defect;
    if (d.count == 0) continue;
    char share[32];
    std::snprintf(share, sizeof share, "%.1f%%",
                  k.of > 0 ? 100.0 * static_cast<double>(d.count) / static_cast<double>(k.of)
                           : 0.0);
    os << "\n  " << k.description << ": " << d.count << " of " << k.of << " " << k.unit
       << " (" << share << "), first at i_rho=" << d.i_rho;
    if (d.i_T >= 0) os << ", " << axis << "=" << d.i_T;
  }
  return os.str();
}

namespace {

inline void note(Defect &d, int i_rho, int i_T) {
  if (d.count++ == 0) {
    d.i_rho = i_rho;
    d.i_T = i_T;
  }
}

/* Pressure checks shared by both formats, along one row of n entries. */
void inspect_pressure_row(const double *P, int n, int i_rho,
                          TableDefects &d) {
  for (int j = 0; j < n; ++j) {
    const double v = P[j];
    if (!std::isfinite(v)) continue;
    if (v <= 0) note(d.P_non_positive, i_rho, j);
    if (v > kImplausiblePressure) note(d.P_too_large, i_rho, j);
    if (j == 0 || j == n - 1) continue;
    const double lo = P[j - 1], hi = P[j + 1];
    if (!std::isfinite(lo) || !std::isfinite(hi) || lo <= 0 || hi <= 0)
      continue;
    if (v > 0 && v * kIsolatedJumpFactor < lo && v * kIsolatedJumpFactor < hi)
      note(d.P_isolated_drop, i_rho, j);
    if (v > lo * kIsolatedJumpFactor && v > hi * kIsolatedJumpFactor)
      note(d.P_isolated_spike, i_rho, j);
  }
}

void require_size(const char *format, const std::string &path,
                  const char *name, size_t have, size_t want) {
  if (have != want)
    throw Error(EOS_EINVAL,
                std::string("inspecting ") + format + " table '" + path +
                    "': array " + name + " has " + std::to_string(have) +
                    " entries, expected " + std::to_string(want) +
                    " from the table's dimensions");
}

TableDefects scan_sesame(const SesameTable &t) {
  if (t.num_rho < 1 || t.num_T < 1)
    throw Error(EOS_EINVAL, "inspecting SESAME table '" + t.path +
                                "': dimensions " + std::to_string(t.num_rho) +
                                " x " + std::to_string(t.num_T) +
                                " are not positive");
  const size_t nR = static_cast<size_t>(t.num_rho);
  const size_t nT = static_cast<size_t>(t.num_T);
  const size_t cells = nR * nT;
  require_size("SESAME", t.path, "u", t.u.size(), cells);
  require_size("SESAME", t.path, "P", t.P.size(), cells);
  require_size("SESAME", t.path, "c", t.c.size(), cells);
  require_size("SESAME", t.path, "s", t.s.size(), cells);

  TableDefects d;
  d.path = t.path;
  d.format = "SESAME";
  d.num_rho = t.num_rho;
  d.num_T = t.num_T;
  for (int i = 0; i < t.num_rho; ++i) {
    const size_t row = static_cast<size_t>(i) * nT;
    const double *u = &t.u[row], *P = &t.P[row], *c = &t.c[row],
                 *s = &t.s[row];
    bool c_const = t.num_T > 1;
    for (int j = 0; j < t.num_T; ++j) {
      if (!std::isfinite(u[j]) || !std::isfinite(P[j]) ||
          !std::isfinite(c[j]) || !std::isfinite(s[j])) {
        /* Counted per value, located at the first entry holding one. */
        const long bad = !std::isfinite(u[j]) + !std::isfinite(P[j]) +
                         !std::isfinite(c[j]) + !std::isfinite(s[j]);
        if (d.non_finite.count == 0) {
          d.non_finite.i_rho = i;
          d.non_finite.i_T = j;
        }
        d.non_finite.count += bad;
      }
      if (u[j] <= 0) note(d.u_non_positive, i, j);
      if (c[j] <= 0) note(d.c_non_positive, i, j);
      if (s[j] <= 0) note(d.s_non_positive, i, j);
      if (!(c[j] > 0) || c[j] != c[0]) c_const = false;
      if (j == 0) continue;
      /* Comparisons with NaN are false, so non-finite steps drop out. */
      if (std::isfinite(u[j]) && std::isfinite(u[j - 1])) {
        if (u[j] < u[j - 1]) note(d.u_decreasing, i, j);
        if (u[j] == u[j - 1]) note(d.u_flat, i, j);
      }
      if (std::isfinite(c[j]) && std::isfinite(c[j - 1]) && c[j] < c[j - 1])
        note(d.c_decreasing, i, j);
    }
    if (c_const) note(d.c_independent_of_T, i, -1);
    inspect_pressure_row(P, t.num_T, i, d);
  }
  return d;
}

TableDefects scan_hm80(const Hm80Table &t) {
  if (t.num_rho < 1 || t.num_u < 1)
    throw Error(EOS_EINVAL, "inspecting HM80 table '" + t.path +
                                "': dimensions " + std::to_string(t.num_rho) +
                                " x " + std::to_string(t.num_u) +
                                " are not positive");
  const size_t nU = static_cast<size_t>(t.num_u);
  const size_t cells = static_cast<size_t>(t.num_rho) * nU;
  require_size("HM80", t.path, "P", t.P.size(), cells);
  require_size("HM80", t.path, "T", t.T.size(), cells);

  TableDefects d;
  d.path = t.path;
  d.format = "HM80";
  d.num_rho = t.num_rho;
  d.num_T = t.num_u;
  for (int i = 0; i < t.num_rho; ++i) {
    const size_t row = static_cast<size_t>(i) * nU;
    const double *P = &t.P[row], *T = &t.T[row];
    for (int j = 0; j < t.num_u; ++j) {
      if (!std::isfinite(P[j]) || !std::isfinite(T[j])) {
        if (d.non_finite.count == 0) {
          d.non_finite.i_rho = i;
          d.non_finite.i_T = j;
        }
        d.non_finite.count += !std::isfinite(P[j]) + !std::isfinite(T[j]);
      }
      if (T[j] <= 0) note(d.T_non_positive, i, j);
      if (j == 0) continue;
      if (std::isfinite(P[j]) && std::isfinite(P[j - 1]) && P[j] < P[j - 1])
        note(d.P_decreasing, i, j);
      if (std::isfinite(T[j]) && std::isfinite(T[j - 1]) && T[j] < T[j - 1])
        note(d.T_decreasing, i, j);
    }
    inspect_pressure_row(P, t.num_u, i, d);
  }
  return d;
}

}  // namespace

TableDefects inspect_sesame_table(const SesameTable &table) {
  return guarded("inspecting", "SESAME", table.path,
                 [&] { return scan_sesame(table); });
}

TableDefects inspect_hm80_table(const Hm80Table &table) {
  return guarded("inspecting", "HM80", table.path,
                 [&] { return scan_hm80(table); });
}

}  // namespace tables
}  // namespace eoskit
