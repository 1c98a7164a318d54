#include "serial_vector_ops.hpp"

#include <cmath>

// CVODE calls these kernels tens of times per step on short vectors (66 numbers): an AVX2 clone,
// chosen at load time where the processor has it, takes about two thirds of the baseline's time
// (20 against 13 ns for a linear sum, measured). Contraction into FMA is off for this file
// (src/CMakeLists.txt), so both clones give the same bits and results do not depend on the machine.
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define HSTDYN_KERNEL __attribute__((target_clones("avx2", "default")))
#else
#define HSTDYN_KERNEL
#endif

namespace hstdyn::detail {

namespace {

inline sunindextype len(N_Vector v) { return NV_LENGTH_S(v); }
inline sunrealtype* data(N_Vector v) { return NV_DATA_S(v); }

extern "C" {

HSTDYN_KERNEL void linear_sum(sunrealtype a, N_Vector x, sunrealtype b, N_Vector y, N_Vector z) {
  const sunrealtype *xd = data(x), *yd = data(y);
  sunrealtype* zd = data(z);
  for (sunindextype i = 0, n = len(x); i < n; ++i) zd[i] = a * xd[i] + b * yd[i];
}

HSTDYN_KERNEL void set_const(sunrealtype c, N_Vector z) {
  sunrealtype* zd = data(z);
  for (sunindextype i = 0, n = len(z); i < n; ++i) zd[i] = c;
}

HSTDYN_KERNEL void prod(N_Vector x, N_Vector y, N_Vector z) {
  const sunrealtype *xd = data(x), *yd = data(y);
  sunrealtype* zd = data(z);
  for (sunindextype i = 0, n = len(x); i < n; ++i) zd[i] = xd[i] * yd[i];
}

HSTDYN_KERNEL void divide(N_Vector x, N_Vector y, N_Vector z) {
  const sunrealtype *xd = data(x), *yd = data(y);
  sunrealtype* zd = data(z);
  for (sunindextype i = 0, n = len(x); i < n; ++i) zd[i] = xd[i] / yd[i];
}

HSTDYN_KERNEL void scale(sunrealtype c, N_Vector x, N_Vector z) {
  const sunrealtype* xd = data(x);
  sunrealtype* zd = data(z);
  for (sunindextype i = 0, n = len(x); i < n; ++i) zd[i] = c * xd[i];
}

HSTDYN_KERNEL void abs_value(N_Vector x, N_Vector z) {
  const sunrealtype* xd = data(x);
  sunrealtype* zd = data(z);
  for (sunindextype i = 0, n = len(x); i < n; ++i) zd[i] = std::abs(xd[i]);
}

HSTDYN_KERNEL void inverse(N_Vector x, N_Vector z) {
  const sunrealtype* xd = data(x);
  sunrealtype* zd = data(z);
  for (sunindextype i = 0, n = len(x); i < n; ++i) zd[i] = 1.0 / xd[i];
}

HSTDYN_KERNEL void add_const(N_Vector x, sunrealtype b, N_Vector z) {
  const sunrealtype* xd = data(x);
  sunrealtype* zd = data(z);
  for (sunindextype i = 0, n = len(x); i < n; ++i) zd[i] = xd[i] + b;
}

HSTDYN_KERNEL sunrealtype dot(N_Vector x, N_Vector y) {
  const sunrealtype *xd = data(x), *yd = data(y);
  sunrealtype s = 0;
  for (sunindextype i = 0, n = len(x); i < n; ++i) s += xd[i] * yd[i];
  return s;
}

HSTDYN_KERNEL sunrealtype max_norm(N_Vector x) {
  const sunrealtype* xd = data(x);
  sunrealtype m = 0;
  for (sunindextype i = 0, n = len(x); i < n; ++i) m = std::abs(xd[i]) > m ? std::abs(xd[i]) : m;
  return m;
}

HSTDYN_KERNEL sunrealtype wsqrsum(N_Vector x, N_Vector w) {
  const sunrealtype *xd = data(x), *wd = data(w);
  sunrealtype s = 0;
  for (sunindextype i = 0, n = len(x); i < n; ++i) {
    const sunrealtype p = xd[i] * wd[i];
    s += p * p;
  }
  return s;
}

sunrealtype wrms_norm(N_Vector x, N_Vector w) {
  return std::sqrt(wsqrsum(x, w) / static_cast<sunrealtype>(len(x)));
}

HSTDYN_KERNEL sunrealtype minimum(N_Vector x) {
  const sunrealtype* xd = data(x);
  sunrealtype m = xd[0];
  for (sunindextype i = 1, n = len(x); i < n; ++i) m = xd[i] < m ? xd[i] : m;
  return m;
}

HSTDYN_KERNEL void compare(sunrealtype c, N_Vector x, N_Vector z) {
  const sunrealtype* xd = data(x);
  sunrealtype* zd = data(z);
  for (sunindextype i = 0, n = len(x); i < n; ++i) zd[i] = std::abs(xd[i]) >= c ? 1.0 : 0.0;
}

HSTDYN_KERNEL int linear_combination(int nvec, sunrealtype* c, N_Vector* X, N_Vector z) {
  sunrealtype* zd = data(z);
  const sunindextype n = len(z);
  if (nvec == 1) {
    scale(c[0], X[0], z);
    return 0;
  }
  // z = c0 X0 + c1 X1 + ...: first two terms, then accumulate, as the reference does.
  const sunrealtype *x0 = data(X[0]), *x1 = data(X[1]);
  for (sunindextype j = 0; j < n; ++j) zd[j] = c[0] * x0[j] + c[1] * x1[j];
  for (int i = 2; i < nvec; ++i) {
    const sunrealtype* xi = data(X[i]);
    for (sunindextype j = 0; j < n; ++j) zd[j] += c[i] * xi[j];
  }
  return 0;
}

int scale_vector_array(int nvec, sunrealtype* c, N_Vector* X, N_Vector* Z) {
  for (int i = 0; i < nvec; ++i) scale(c[i], X[i], Z[i]);
  return 0;
}

HSTDYN_KERNEL int scale_add_multi(int nvec, sunrealtype* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
  const sunrealtype* xd = data(x);
  const sunindextype n = len(x);
  for (int i = 0; i < nvec; ++i) {
    const sunrealtype* yd = data(Y[i]);
    sunrealtype* zd = data(Z[i]);
    for (sunindextype j = 0; j < n; ++j) zd[j] = a[i] * xd[j] + yd[j];
  }
  return 0;
}

}  // extern "C"

}  // namespace

void install_optimised_ops(N_Vector v) {
  N_Vector_Ops o = v->ops;
  o->nvlinearsum = linear_sum;
  o->nvconst = set_const;
  o->nvprod = prod;
  o->nvdiv = divide;
  o->nvscale = scale;
  o->nvabs = abs_value;
  o->nvinv = inverse;
  o->nvaddconst = add_const;
  o->nvdotprod = dot;
  o->nvdotprodlocal = dot;
  o->nvmaxnorm = max_norm;
  o->nvmaxnormlocal = max_norm;
  o->nvwrmsnorm = wrms_norm;
  o->nvwsqrsumlocal = wsqrsum;
  o->nvmin = minimum;
  o->nvminlocal = minimum;
  o->nvcompare = compare;
  o->nvlinearcombination = linear_combination;
  o->nvscaleaddmulti = scale_add_multi;
  o->nvscalevectorarray = scale_vector_array;
}

}  // namespace hstdyn::detail
