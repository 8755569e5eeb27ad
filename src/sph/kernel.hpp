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

class Kernel {
 public:
  explicit Kernel(KernelType type = KernelType::wendland_c2, int dim = hydro_dimension)
      : type_(type), dim_(dim) {
    constexpr double pi = 3.14159265358979323846;
    if (type == KernelType::wendland_c2) {
      /* 2D/3D: (1-x)^4 (1+4x); 1D: (1-x)^3 (1+3x), the 1D Wendland C2
       * function (SWIFT has none in 1D; gamma from the same definition). */
      static const double g[3] = {1.620185, 1.897367, 1.936492};
      static const double c[3] = {5. / 4., 7. / pi, 21. / (2. * pi)};
      gamma_ = g[dim - 1];
      constant_ = c[dim - 1];
    } else {
      static const double g[3] = {1.732051, 1.778002, 1.825742};
      static const double c[3] = {8. / 3., 80. / (7. * pi), 16. / pi};
      gamma_ = g[dim - 1];
      constant_ = c[dim - 1];
    }
    const double ig = 1. / gamma_;
    igamma_d_ = dim == 1 ? ig : dim == 2 ? ig * ig : ig * ig * ig;
    igamma_d1_ = igamma_d_ * ig;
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
      const double y = 1. - x;
      if (dim_ == 1) {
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
    w = constant_ * igamma_d_ * p;
    dw = constant_ * igamma_d1_ * dp;
  }

  inline double value(double u) const {
    double w, dw;
    deval(u, w, dw);
    return w;
  }

 private:
  KernelType type_;
  int dim_;
  double gamma_ = 0., constant_ = 0., igamma_d_ = 0., igamma_d1_ = 0., root_ = 0.;
};

}  // namespace eoskit::sph

#endif /* EOSKIT_SPH_KERNEL_HPP */
