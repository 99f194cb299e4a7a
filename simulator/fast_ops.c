/*
 * fast_ops.c - the serial N_Vector and sparse-matrix operations the
 * integrators call on every stage, iteration and Jacobian update, compiled
 * with the project's flags.
 *
 * Debian 12's SUNDIALS 6.4.1 is built without optimisation (-O0: every
 * value goes through the stack), so its serial vector operations cost
 * several times a plain loop (a weighted RMS norm of 600 entries 4.6 us
 * instead of about 0.7): half of `dirk`'s time per step at N = 100 went
 * there. These do the same arithmetic in the same order as
 * nvector_serial.c (and as sundials_nvector.c's fallbacks for the fused
 * operations), so results are unchanged to the bit; installed in a
 * vector's or matrix's ops table, they pass to every clone the integrator
 * makes. The matrix operations hand any case they do not cover (a pattern
 * without its diagonal, a copy into too small a matrix) to SUNDIALS' own.
 */
#include <math.h>
#include <string.h>

#include "fast_ops.h"

#define LEN(v) NV_LENGTH_S(v)
#define DATA(v) NV_DATA_S(v)

static void linear_sum(sunrealtype a, N_Vector x, sunrealtype b, N_Vector y, N_Vector z)
{
  const sunindextype n = LEN(x);
  const sunrealtype *xd = DATA(x), *yd = DATA(y);
  sunrealtype *zd = DATA(z);
  /* nvector_serial.c's special cases that round differently from a x + b y,
   * or sign a zero (or a NaN) differently: -(x - y) is -0 where y - x is +0. */
  if (a == -1 && b == 1) /* VDiff_Serial(y, x) */
    for (sunindextype i = 0; i < n; i++) zd[i] = yd[i] - xd[i];
  else if (a == -1 && b == -1) /* VLin2_Serial(-1, y, x) */
    for (sunindextype i = 0; i < n; i++) zd[i] = -yd[i] - xd[i];
  else if (a == b)
    for (sunindextype i = 0; i < n; i++) zd[i] = a * (xd[i] + yd[i]);
  else if (a == -b)
    for (sunindextype i = 0; i < n; i++) zd[i] = a * (xd[i] - yd[i]);
  else
    for (sunindextype i = 0; i < n; i++) zd[i] = a * xd[i] + b * yd[i];
}

static void const_(sunrealtype c, N_Vector z)
{
  sunrealtype *zd = DATA(z);
  for (sunindextype i = 0; i < LEN(z); i++) zd[i] = c;
}

static void prod(N_Vector x, N_Vector y, N_Vector z)
{
  const sunrealtype *xd = DATA(x), *yd = DATA(y);
  sunrealtype *zd = DATA(z);
  for (sunindextype i = 0; i < LEN(x); i++) zd[i] = xd[i] * yd[i];
}

static void div_(N_Vector x, N_Vector y, N_Vector z)
{
  const sunrealtype *xd = DATA(x), *yd = DATA(y);
  sunrealtype *zd = DATA(z);
  for (sunindextype i = 0; i < LEN(x); i++) zd[i] = xd[i] / yd[i];
}

/* As N_VScale_Serial: out of place, a copy for c = 1 and a negation for
 * c = -1 (the same as c x but for the sign and quietness of NaNs). */
static void scale(sunrealtype c, N_Vector x, N_Vector z)
{
  const sunindextype n = LEN(x);
  const sunrealtype *xd = DATA(x);
  sunrealtype *zd = DATA(z);
  if (z != x && c == 1)
    memcpy(zd, xd, (size_t)n * sizeof(sunrealtype));
  else if (z != x && c == -1)
    for (sunindextype i = 0; i < n; i++) zd[i] = -xd[i];
  else
    for (sunindextype i = 0; i < n; i++) zd[i] = c * xd[i];
}

static void abs_(N_Vector x, N_Vector z)
{
  const sunrealtype *xd = DATA(x);
  sunrealtype *zd = DATA(z);
  for (sunindextype i = 0; i < LEN(x); i++) zd[i] = fabs(xd[i]);
}

static void inv(N_Vector x, N_Vector z)
{
  const sunrealtype *xd = DATA(x);
  sunrealtype *zd = DATA(z);
  for (sunindextype i = 0; i < LEN(x); i++) zd[i] = 1.0 / xd[i];
}

static void add_const(N_Vector x, sunrealtype b, N_Vector z)
{
  const sunrealtype *xd = DATA(x);
  sunrealtype *zd = DATA(z);
  for (sunindextype i = 0; i < LEN(x); i++) zd[i] = xd[i] + b;
}

static sunrealtype max_norm(N_Vector x)
{
  const sunrealtype *xd = DATA(x);
  sunrealtype m = 0;
  for (sunindextype i = 0; i < LEN(x); i++)
    if (fabs(xd[i]) > m) m = fabs(xd[i]);
  return m;
}

static sunrealtype wsqr_sum(N_Vector x, N_Vector w)
{
  const sunrealtype *xd = DATA(x), *wd = DATA(w);
  sunrealtype sum = 0;
  for (sunindextype i = 0; i < LEN(x); i++) {
    const sunrealtype p = xd[i] * wd[i];
    sum += p * p;
  }
  return sum;
}

static sunrealtype wrms_norm(N_Vector x, N_Vector w) { return sqrt(wsqr_sum(x, w) / (sunrealtype)LEN(x)); }

static sunrealtype min_(N_Vector x)
{
  const sunrealtype *xd = DATA(x);
  sunrealtype m = xd[0];
  for (sunindextype i = 1; i < LEN(x); i++)
    if (xd[i] < m) m = xd[i];
  return m;
}

/* z = sum c_i X_i: c_0 X_0, then each term added in turn (z = c_i X_i + z). */
static int linear_combination(int nvec, sunrealtype *c, N_Vector *X, N_Vector z)
{
  const sunindextype n = LEN(z);
  sunrealtype *zd = DATA(z);
  const sunrealtype *x0 = DATA(X[0]);
  for (sunindextype j = 0; j < n; j++) zd[j] = c[0] * x0[j];
  for (int i = 1; i < nvec; i++) {
    const sunrealtype *xd = DATA(X[i]);
    for (sunindextype j = 0; j < n; j++) zd[j] = c[i] * xd[j] + zd[j];
  }
  return 0;
}

/* Z_i = a_i x + Y_i. */
static int scale_add_multi(int nvec, sunrealtype *a, N_Vector x, N_Vector *Y, N_Vector *Z)
{
  const sunindextype n = LEN(x);
  const sunrealtype *xd = DATA(x);
  for (int i = 0; i < nvec; i++) {
    const sunrealtype *yd = DATA(Y[i]);
    sunrealtype *zd = DATA(Z[i]);
    for (sunindextype j = 0; j < n; j++) zd[j] = a[i] * xd[j] + yd[j];
  }
  return 0;
}

void tb_fast_nvector_ops(N_Vector v)
{
  N_Vector_Ops o = v->ops;
  o->nvlinearsum = linear_sum;
  o->nvconst = const_;
  o->nvprod = prod;
  o->nvdiv = div_;
  o->nvscale = scale;
  o->nvabs = abs_;
  o->nvinv = inv;
  o->nvaddconst = add_const;
  o->nvmaxnorm = max_norm;
  o->nvmaxnormlocal = max_norm;
  o->nvwrmsnorm = wrms_norm;
  o->nvwsqrsumlocal = wsqr_sum;
  o->nvmin = min_;
  o->nvminlocal = min_;
  o->nvlinearcombination = linear_combination;
  o->nvscaleaddmulti = scale_add_multi;
}

/* ---- sparse matrices (CSC or CSR alike) ---- */

#define NP(A) SM_NP_S(A)
#define PTRS(A) SM_INDEXPTRS_S(A)
#define IDX(A) SM_INDEXVALS_S(A)

/* All of A to zero, its pattern included (as SUNMatZero_Sparse). */
static int mat_zero(SUNMatrix A)
{
  memset(SM_DATA_S(A), 0, (size_t)SM_NNZ_S(A) * sizeof(sunrealtype));
  memset(IDX(A), 0, (size_t)SM_NNZ_S(A) * sizeof(sunindextype));
  memset(PTRS(A), 0, (size_t)(NP(A) + 1) * sizeof(sunindextype));
  return SUNMAT_SUCCESS;
}

static int mat_copy(SUNMatrix A, SUNMatrix B)
{
  if (SUNMatGetID(B) != SUNMATRIX_SPARSE || SM_SPARSETYPE_S(A) != SM_SPARSETYPE_S(B) ||
      SM_ROWS_S(A) != SM_ROWS_S(B) || SM_COLUMNS_S(A) != SM_COLUMNS_S(B) || SM_NNZ_S(B) < PTRS(A)[NP(A)])
    return SUNMatCopy_Sparse(A, B);
  const sunindextype nz = PTRS(A)[NP(A)], rest = SM_NNZ_S(B) - nz;
  memcpy(SM_DATA_S(B), SM_DATA_S(A), (size_t)nz * sizeof(sunrealtype));
  memcpy(IDX(B), IDX(A), (size_t)nz * sizeof(sunindextype));
  memset(SM_DATA_S(B) + nz, 0, (size_t)rest * sizeof(sunrealtype));
  memset(IDX(B) + nz, 0, (size_t)rest * sizeof(sunindextype));
  memcpy(PTRS(B), PTRS(A), (size_t)(NP(A) + 1) * sizeof(sunindextype));
  return SUNMAT_SUCCESS;
}

/* A = c A + I where every diagonal entry is in the pattern. As
 * SUNMatScaleAddI_Sparse, only the first min(M, N) columns (rows for CSR)
 * are scaled: a wide matrix keeps the rest as they were. */
static int mat_scale_add_identity(sunrealtype c, SUNMatrix A)
{
  const sunindextype m = SM_ROWS_S(A) < SM_COLUMNS_S(A) ? SM_ROWS_S(A) : SM_COLUMNS_S(A);
  const sunindextype *p = PTRS(A), *ix = IDX(A);
  for (sunindextype j = 0; j < m; j++) {
    sunindextype i = p[j];
    while (i < p[j + 1] && ix[i] != j) i++;
    if (i == p[j + 1]) return SUNMatScaleAddI_Sparse(c, A);
  }
  sunrealtype *x = SM_DATA_S(A);
  for (sunindextype j = 0; j < m; j++)
    for (sunindextype i = p[j]; i < p[j + 1]; i++) x[i] = ix[i] == j ? 1.0 + c * x[i] : c * x[i];
  return SUNMAT_SUCCESS;
}

/* SUNMatClone_Sparse makes a matrix with the default operations. */
static SUNMatrix mat_clone(SUNMatrix A)
{
  SUNMatrix B = SUNMatClone_Sparse(A);
  if (B) tb_fast_sparse_ops(B);
  return B;
}

void tb_fast_sparse_ops(SUNMatrix A)
{
  A->ops->clone = mat_clone;
  A->ops->zero = mat_zero;
  A->ops->copy = mat_copy;
  A->ops->scaleaddi = mat_scale_add_identity;
}
