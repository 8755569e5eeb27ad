/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit SPH: smoothing kernels (Wendland C2, cubic spline) in 1, 2 and 3 D.
 *
 * Conventions are SWIFT's (kernel_hydro.h, Dehnen & Aly 2012, table 1): h is
 * the smoothing length, the kernel has compact support H = kernel_gamma * h,
 * and W(r, h) = w(r / h) / h^d.  kernel_gamma depends on the kernel and the
 * dimension; the smoothing length target is h = eta (m / rho)^(1/d).
 *
 * The kernel is a run-time choice (SPH:kernel) and the dimension a run-time
 * field, so that the tests can check every dimension in any build; the
 * driver uses EOSKIT_HYDRO_DIMENSION from eoskit_config.h. */
#ifndef EOSKIT_SPH_KERNEL_HPP
#define EOSKIT_SPH_KERNEL_HPP

#include <cmath>
#include <string>

#include "eoskit_config.h"

namespace eoskit::sph {

/* The dimension of this build's SPH driver. */
constexpr int hydro_dimension = EOSKIT_HYDRO_DIMENSION;
static_assert(hydro_dimension >= 1 && hydro_dimension <= 3,
              "EOSKIT_HYDRO_DIMENSION must be 1, 2 or 3");

enum class KernelType { wendland_c2, cubic_spline };

/* The SPH:kernel spelling of a kernel. */
inline const char *kernel_key(KernelType t) {
  return t == KernelType::wendland_c2 ? "wendland_C2" : "cubic_spline";
}

/* kernel_gamma = H / h and the normalisation of w (Dehnen & Aly 2012). */
constexpr double kernel_gamma_of(KernelType t, int dim) {
  return t == KernelType::wendland_c2
             ? (dim == 1 ? 1.620185 : dim == 2 ? 1.897367 : 1.936492)
             : (dim == 1 ? 1.732051 : dim == 2 ? 1.778002 : 1.825742);
}
constexpr double kernel_constant_of(KernelType t, int dim) {
  constexpr double pi = 3.14159265358979323846;
  return t == KernelType::wendland_c2 ? (dim == 1 ? 5. / 4. : dim == 2 ? 7. / pi : 21. / (2. * pi))
                                      : (dim == 1 ? 8. / 3. : dim == 2 ? 80. / (7. * pi) : 16. / pi);
}
/* The factor of w: constant / gamma^dim, so that W = w / h^d with w = c_d p(x). */
constexpr double kernel_norm_of(KernelType t, int dim) {
  const double ig = 1. / kernel_gamma_of(t, dim);
  return kernel_constant_of(t, dim) * (dim == 1 ? ig : dim == 2 ? ig * ig : ig * ig * ig);
}

/* The kernel shape p(x) and dp/dx for x = r / H in [0, 1).  Wendland C2 in
 * 2D/3D: (1-x)^4 (1+4x); in 1D (1-x)^3 (1+3x), the 1D Wendland C2 function
 * (SWIFT has none in 1D; gamma from the same definition).  Cubic spline:
 * the M4 B-spline, 1/2 - 3x^2 + 3x^3 below 1/2 and (1-x)^3 above. */
template <KernelType T, int D>
inline void kernel_shape(double x, double &p, double &dp) {
  if constexpr (T == KernelType::wendland_c2) {
    const double y = 1. - x;
    if constexpr (D == 1) {
      const double y2 = y * y;
      p = y2 * y * (1. + 3. * x);
      dp = -12. * x * y2;
    } else {
      const double y3 = y * y * y;
      p = y3 * y * (1. + 4. * x);
      dp = -20. * x * y3;
    }
  } else if (x < 0.5) {
    p = (3. * x - 3.) * x * x + 0.5;
    dp = (9. * x - 6.) * x;
  } else {
    const double y = 1. - x;
    p = y * y * y;
    dp = -3. * y * y;
  }
}

/* One kernel with its type and dimension fixed at compile time, for the
 * driver's loops: w(u) and dw/du for u = r / h, zero for u >= gamma. */
template <KernelType T, int D>
struct FixedKernel {
  static constexpr KernelType type = T;
  static constexpr int dim = D;
  static constexpr double gamma = kernel_gamma_of(T, D);
  static constexpr double inv_gamma = 1. / gamma;
  static constexpr double c_d = kernel_norm_of(T, D);
  static constexpr double c_d1 = c_d * inv_gamma;
  /* w and dw/du at x = r / H = u / gamma.  Branch-free: beyond the support
   * x is clamped to 1, where w = dw = 0 (a product x = r * (1 / H) may
   * round to just below 1 at r = H: w ~ 1e-64 there). */
  static inline void deval_x(double x, double &w, double &dw) {
    x = x < 1. ? x : 1.;
    double p, dp;
    kernel_shape<T, D>(x, p, dp);
    w = c_d * p;
    dw = c_d1 * dp;
  }
  static inline void deval(double u, double &w, double &dw) { deval_x(u / gamma, w, dw); }
};

/* Calls f(FixedKernel<T, D>{}) for a run-time kernel type and dimension. */
template <class F>
inline decltype(auto) with_fixed_kernel(KernelType t, int dim, F &&f) {
  if (t == KernelType::wendland_c2) {
    if (dim == 1) return f(FixedKernel<KernelType::wendland_c2, 1>{});
    if (dim == 2) return f(FixedKernel<KernelType::wendland_c2, 2>{});
    return f(FixedKernel<KernelType::wendland_c2, 3>{});
  }
  if (dim == 1) return f(FixedKernel<KernelType::cubic_spline, 1>{});
  if (dim == 2) return f(FixedKernel<KernelType::cubic_spline, 2>{});
  return f(FixedKernel<KernelType::cubic_spline, 3>{});
}

/* The kernel chosen at run time (SPH:kernel, any dimension): the same values
 * as FixedKernel. */
class Kernel {
 public:
  explicit Kernel(KernelType type = KernelType::wendland_c2, int dim = hydro_dimension)
      : type_(type), dim_(dim) {
    gamma_ = kernel_gamma_of(type, dim);
    c_d_ = kernel_norm_of(type, dim);
    c_d1_ = c_d_ * (1. / gamma_);
    root_ = value(0.);
  }

  KernelType type() const { return type_; }
  int dimension() const { return dim_; }
  const char *name() const {
    return type_ == KernelType::wendland_c2 ? "Wendland C2" : "cubic spline (M4)";
  }
  /* H / h. */
  double gamma() const { return gamma_; }
  /* w(0): the self contribution, W(0, h) = root / h^d. */
  double root() const { return root_; }

  /* w(u) and dw/du for u = r / h (zero for u >= gamma):
   * W = w / h^d, dW/dr = dw / h^(d+1). */
  inline void deval(double u, double &w, double &dw) const {
    const double x = u / gamma_;
    if (x >= 1.) {
      w = 0.;
      dw = 0.;
      return;
    }
    double p, dp;
    if (type_ == KernelType::wendland_c2) {
      if (dim_ == 1)
        kernel_shape<KernelType::wendland_c2, 1>(x, p, dp);
      else
        kernel_shape<KernelType::wendland_c2, 3>(x, p, dp);
    } else {
      kernel_shape<KernelType::cubic_spline, 3>(x, p, dp);
    }
    w = c_d_ * p;
    dw = c_d1_ * dp;
  }

  inline double value(double u) const {
    double w, dw;
    deval(u, w, dw);
    return w;
  }

 private:
  KernelType type_;
  int dim_;
  double gamma_ = 0., c_d_ = 0., c_d1_ = 0., root_ = 0.;
};

}  // namespace eoskit::sph

#endif /* EOSKIT_SPH_KERNEL_HPP */
