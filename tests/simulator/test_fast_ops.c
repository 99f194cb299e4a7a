/*
 * test_fast_ops.c - fast_ops.c's serial N_Vector and sparse-matrix
 * operations against SUNDIALS' own (libsundials_nvecserial,
 * libsundials_sunmatrixsparse) on the same inputs: every entry of every
 * result, and every vector or array an operation could touch, compared as
 * bit patterns (signed zeros and infinities included), for lengths 1, 7 and
 * 612, the coefficient cases nvector_serial.c treats separately and aliased
 * arguments; the fused operations with SUNDIALS' fused operations off (as
 * N_VNew_Serial makes them and the integrators call them), on, and off
 * again; the overridden pointers and their inheritance by clones; the
 * sparse operations on patterns with and without their diagonal, with spare,
 * exact and too little storage. A negative control shows the comparisons see
 * one ulp.
 */
#include "tb_test.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "fast_ops.h"

static SUNContext ctx;

static void setup(void) { cr_assert_eq(SUNContext_Create(NULL, &ctx), 0); }
static void teardown(void) { SUNContext_Free(&ctx); }

TestSuite(fast_ops, .init = setup, .fini = teardown);

/* ---- comparison of bit patterns ---- */

/* Index of the first entry whose bit pattern differs, -1 if none. */
static long first_diff(const double *a, const double *b, long n)
{
  for (long i = 0; i < n; i++)
    if (memcmp(&a[i], &b[i], sizeof(double))) return i;
  return -1;
}

static long first_index_diff(const sunindextype *a, const sunindextype *b, long n)
{
  for (long i = 0; i < n; i++)
    if (a[i] != b[i]) return i;
  return -1;
}

static bool same_bits(double a, double b) { return !memcmp(&a, &b, sizeof a); }

/* -1 when f and p have the same length and bit patterns, else the first differing entry (or -2: the lengths). */
static long vec_diff(N_Vector f, N_Vector p)
{
  if (NV_LENGTH_S(f) != NV_LENGTH_S(p)) return -2;
  return first_diff(NV_DATA_S(f), NV_DATA_S(p), NV_LENGTH_S(f));
}

static void check_vec(N_Vector f, N_Vector p, const char *what)
{
  const long i = vec_diff(f, p);
  cr_assert_eq(i, -1, "%s: entry %ld of %ld: %a (fast) != %a (SUNDIALS)", what, i, (long)NV_LENGTH_S(p),
               i >= 0 ? NV_DATA_S(f)[i] : 0.0, i >= 0 ? NV_DATA_S(p)[i] : 0.0);
}

static void check_scalar(double f, double p, const char *what)
{
  cr_assert(same_bits(f, p), "%s: %a (fast) != %a (SUNDIALS)", what, f, p);
}

/* 0 when the matrices agree in shape, storage, pointers, indices and values (all NNZ
 * entries, used or not), else a code saying where they differ first. */
static int mat_diff(SUNMatrix F, SUNMatrix P, long *at)
{
  *at = -1;
  if (SUNMatGetID(F) != SUNMATRIX_SPARSE || SUNMatGetID(P) != SUNMATRIX_SPARSE) return 1;
  if (SM_ROWS_S(F) != SM_ROWS_S(P) || SM_COLUMNS_S(F) != SM_COLUMNS_S(P) || SM_SPARSETYPE_S(F) != SM_SPARSETYPE_S(P) ||
      SM_NP_S(F) != SM_NP_S(P))
    return 2;
  if (SM_NNZ_S(F) != SM_NNZ_S(P)) return 3;
  if ((*at = first_index_diff(SM_INDEXPTRS_S(F), SM_INDEXPTRS_S(P), SM_NP_S(P) + 1)) >= 0) return 4;
  if ((*at = first_index_diff(SM_INDEXVALS_S(F), SM_INDEXVALS_S(P), SM_NNZ_S(P))) >= 0) return 5;
  if ((*at = first_diff(SM_DATA_S(F), SM_DATA_S(P), SM_NNZ_S(P))) >= 0) return 6;
  return 0;
}

static void check_mat(SUNMatrix F, SUNMatrix P, const char *what)
{
  static const char *const where[] = {"", "type", "shape", "NNZ", "index pointers", "index values", "data"};
  long at;
  const int d = mat_diff(F, P, &at);
  cr_assert_eq(d, 0, "%s: %s differ (entry %ld; NNZ %ld fast, %ld SUNDIALS)", what, where[d], at,
               (long)SM_NNZ_S(F), (long)SM_NNZ_S(P));
}

/* ---- pseudo-random data (fixed seed) ---- */

static uint64_t rng_state;

static uint64_t rng_next(void)
{
  uint64_t z = (rng_state += 0x9e3779b97f4a7c15u);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
  return z ^ (z >> 31);
}

/* A double of either sign, mantissa random, magnitude 2^-20 .. 2^20. */
static double rng_double(void)
{
  const uint64_t r = rng_next();
  const double m = (double)(r >> 11) * 0x1p-53; /* [0, 1) */
  return ldexp((r & 1) ? -m : m, (int)((r >> 1) % 41) - 20);
}

/* Entry i of vector k: random, with +0 and -0 sprinkled, and (for k = 1, to
 * pair with k = 0) entries equal to or the negatives of vector 0's, so that
 * sums and differences cancel exactly. nonfinite adds +-inf. */
static double entry(int k, long i, const double *v0, bool nonfinite)
{
  const double r = rng_double();
  if (i % 11 == 3) return 0.0;
  if (i % 13 == 5) return -0.0;
  if (nonfinite && i % 17 == 8) return (k & 1) ? -INFINITY : INFINITY;
  if (k == 1 && v0) {
    if (i % 5 == 0) return v0[i];
    if (i % 5 == 1) return -v0[i];
  }
  return r;
}

/* ---- vector sets: NV fast vectors (one made by N_VNew_Serial and
 * tb_fast_nvector_ops, the rest its clones, as the integrators make their
 * work vectors) and NV plain ones, loaded with the same data. ---- */

#define NV 8

typedef struct {
  sunindextype n;
  N_Vector f[NV], p[NV];
} vecs;

static void vecs_make(vecs *v, sunindextype n)
{
  v->n = n;
  v->f[0] = N_VNew_Serial(n, ctx);
  v->p[0] = N_VNew_Serial(n, ctx);
  cr_assert(v->f[0] && v->p[0]);
  tb_fast_nvector_ops(v->f[0]);
  for (int k = 1; k < NV; k++) {
    v->f[k] = N_VClone(v->f[0]);
    v->p[k] = N_VClone(v->p[0]);
    cr_assert(v->f[k] && v->p[k]);
  }
}

static void vecs_free(vecs *v)
{
  for (int k = 0; k < NV; k++) {
    N_VDestroy(v->f[k]);
    N_VDestroy(v->p[k]);
  }
}

/* The same data into both sets; vector 2 (weights, a divisor) positive. */
static void vecs_load(vecs *v, uint64_t seed, bool nonfinite)
{
  rng_state = seed;
  for (int k = 0; k < NV; k++) {
    double *d = NV_DATA_S(v->p[k]);
    for (long i = 0; i < v->n; i++) d[i] = entry(k, i, NV_DATA_S(v->p[0]), nonfinite && k != 2);
    if (k == 2) /* weights: positive */
      for (long i = 0; i < v->n; i++) d[i] = fabs(d[i]) + 0x1p-10;
    memcpy(NV_DATA_S(v->f[k]), d, (size_t)v->n * sizeof(double));
  }
}

/* Every vector of the two sets (the result and everything that must not change). */
static void vecs_check(const vecs *v, const char *what)
{
  char buf[256];
  for (int k = 0; k < NV; k++) {
    snprintf(buf, sizeof buf, "%s, vector %d", what, k);
    check_vec(v->f[k], v->p[k], buf);
  }
}

static const sunindextype lengths[] = {1, 7, 612};
#define NLEN (sizeof lengths / sizeof lengths[0])
#define NDATA 3 /* seeds: two finite, one with infinities */

static void load_case(vecs *v, int data) { vecs_load(v, 0x7e7be2bec0000u + (uint64_t)data * 7919u, data == 2); }

/* ---- the negative control ---- */

/* The comparisons must be able to fail: one ulp in one entry, a signed zero,
 * one index, and a changed NNZ are all seen. */
Test(fast_ops, comparison_detects_one_ulp)
{
  double a[7] = {1.5, -2.25, 0.0, 3e-300, -7.0, 1e300, 0.1}, b[7];
  memcpy(b, a, sizeof a);
  cr_assert_eq(first_diff(a, b, 7), -1);
  b[6] = nextafter(b[6], 1.0); /* 0.1 up one ulp */
  cr_assert_eq(first_diff(a, b, 7), 6);
  memcpy(b, a, sizeof a);
  b[2] = -0.0; /* +0 == -0 as numbers, not as bits */
  cr_assert(a[2] == b[2]);
  cr_assert_eq(first_diff(a, b, 7), 2);
  cr_assert(!same_bits(0.0, -0.0));
  cr_assert(!same_bits(1.0, nextafter(1.0, 2.0)));
  cr_assert(same_bits(-0.0, -0.0));

  vecs v;
  vecs_make(&v, 612);
  load_case(&v, 0);
  cr_assert_eq(vec_diff(v.f[1], v.p[1]), -1);
  NV_DATA_S(v.f[1])[611] = nextafter(NV_DATA_S(v.f[1])[611], INFINITY);
  cr_assert_eq(vec_diff(v.f[1], v.p[1]), 611);
  vecs_free(&v);

  SUNMatrix F = SUNSparseMatrix(3, 3, 3, CSC_MAT, ctx), P = SUNSparseMatrix(3, 3, 3, CSC_MAT, ctx);
  long at;
  for (int j = 0; j < 3; j++) {
    SM_INDEXPTRS_S(F)[j + 1] = SM_INDEXPTRS_S(P)[j + 1] = j + 1;
    SM_INDEXVALS_S(F)[j] = SM_INDEXVALS_S(P)[j] = j;
    SM_DATA_S(F)[j] = SM_DATA_S(P)[j] = 0.3 * (j + 1);
  }
  cr_assert_eq(mat_diff(F, P, &at), 0);
  SM_DATA_S(F)[1] = nextafter(SM_DATA_S(F)[1], 0.0);
  cr_assert_eq(mat_diff(F, P, &at), 6);
  cr_assert_eq(at, 1);
  SM_DATA_S(F)[1] = SM_DATA_S(P)[1];
  SM_INDEXVALS_S(F)[2] = 1;
  cr_assert_eq(mat_diff(F, P, &at), 5);
  cr_assert_eq(at, 2);
  SM_INDEXVALS_S(F)[2] = 2;
  SM_INDEXPTRS_S(F)[3] = 2;
  cr_assert_eq(mat_diff(F, P, &at), 4);
  cr_assert_eq(at, 3);
  SUNMatDestroy(F);
  SUNMatDestroy(P);
}

/* ---- the ops tables ---- */

#define OVERRIDDEN(X)                                                                             \
  X(nvlinearsum) X(nvconst) X(nvprod) X(nvdiv) X(nvscale) X(nvabs) X(nvinv) X(nvaddconst)        \
  X(nvmaxnorm) X(nvmaxnormlocal) X(nvwrmsnorm) X(nvwsqrsumlocal) X(nvmin) X(nvminlocal)           \
  X(nvlinearcombination) X(nvscaleaddmulti)

/* A sample of the rest, which must stay SUNDIALS'. */
#define KEPT(X)                                                                                   \
  X(nvclone) X(nvdestroy) X(nvdotprod) X(nvwrmsnormmask) X(nvwl2norm) X(nvl1norm) X(nvcompare)    \
  X(nvinvtest) X(nvconstrmask) X(nvminquotient) X(nvgetarraypointer) X(nvdotprodmulti)            \
  X(nvlinearsumvectorarray) X(nvscalevectorarray) X(nvdotprodlocal) X(nvwsqrsummasklocal)

static void check_fast_table(N_Vector fast, N_Vector fast0, N_Vector plain, const char *what)
{
#define DIFFERS(op)                                                                               \
  cr_assert(fast->ops->op != plain->ops->op, "%s: " #op " is SUNDIALS'", what);                  \
  cr_assert(fast->ops->op == fast0->ops->op, "%s: " #op " is not the fast one", what);
#define SAME(op) cr_assert(fast->ops->op == plain->ops->op, "%s: " #op " was changed", what);
  OVERRIDDEN(DIFFERS)
  KEPT(SAME)
#undef DIFFERS
#undef SAME
}

/* Every overridden pointer differs from a plain vector's, the others do not,
 * and clones (of clones, and vector arrays as the integrators make them)
 * carry the same table; a plain vector's clones stay plain. */
Test(fast_ops, clones_inherit_the_operations)
{
  N_Vector fast = N_VNew_Serial(5, ctx), plain = N_VNew_Serial(5, ctx);
  tb_fast_nvector_ops(fast);
  check_fast_table(fast, fast, plain, "tb_fast_nvector_ops");
  /* N_VNew_Serial leaves the fused operations off: the fast ones fill NULL slots. */
  cr_assert(plain->ops->nvlinearcombination == NULL);
  cr_assert(plain->ops->nvscaleaddmulti == NULL);
  N_Vector c1 = N_VClone(fast), c2 = N_VClone(c1), e = N_VCloneEmpty(fast);
  check_fast_table(c1, fast, plain, "N_VClone");
  check_fast_table(c2, fast, plain, "clone of a clone");
  check_fast_table(e, fast, plain, "N_VCloneEmpty");
  N_Vector *arr = N_VCloneVectorArray(3, fast);
  cr_assert_not_null(arr);
  for (int k = 0; k < 3; k++) check_fast_table(arr[k], fast, plain, "N_VCloneVectorArray");
  cr_assert_neq(c1->ops, fast->ops); /* its own copy of the table */
  N_Vector pc = N_VClone(plain);
#define PLAIN(op) cr_assert(pc->ops->op == plain->ops->op, "plain clone: " #op);
  OVERRIDDEN(PLAIN)
#undef PLAIN
  N_VDestroyVectorArray(arr, 3);
  N_VDestroy(pc);
  N_VDestroy(e);
  N_VDestroy(c2);
  N_VDestroy(c1);
  N_VDestroy(plain);
  N_VDestroy(fast);
}

/* ---- vector operations ---- */

/* N_VLinearSum for the coefficient pairs nvector_serial.c treats apart
 * (1 and -1 each side, a == b, a == -b, zeros of both signs) and general
 * ones, unaliased and with z == x, z == y, x == y and all three the same,
 * on data where x == y and x == -y entrywise: the cases rounding or
 * signing a zero differently from a x + b y. */
Test(fast_ops, linear_sum)
{
  static const double ab[][2] = {{1, 1},      {1, -1},     {-1, 1},     {-1, -1},  {0.75, 0.75}, {-0.3, 0.3},
                                 {0.3, -0.3}, {0, 0},      {0, -0.0},   {-0.0, 0}, {0, 2.5},     {2.5, 0},
                                 {1, 0.7},    {0.7, 1},    {-1, 0.7},   {0.7, -1}, {1, 0},       {0, 1},
                                 {-1, 0},     {0, -1},     {1.3, -2.9}, {-1e-3, 7e5}};
  /* x, y, z as vector indices: apart; z == x; z == y; x == y; x == y == z. */
  static const int xyz[][3] = {{0, 1, 4}, {0, 1, 0}, {0, 1, 1}, {0, 0, 4}, {1, 1, 1}};
  char what[160];
  for (size_t l = 0; l < NLEN; l++) {
    vecs v;
    vecs_make(&v, lengths[l]);
    for (int data = 0; data < NDATA; data++)
      for (size_t c = 0; c < sizeof ab / sizeof ab[0]; c++)
        for (size_t s = 0; s < sizeof xyz / sizeof xyz[0]; s++) {
          const int x = xyz[s][0], y = xyz[s][1], z = xyz[s][2];
          load_case(&v, data);
          N_VLinearSum(ab[c][0], v.f[x], ab[c][1], v.f[y], v.f[z]);
          N_VLinearSum(ab[c][0], v.p[x], ab[c][1], v.p[y], v.p[z]);
          snprintf(what, sizeof what, "N_VLinearSum(%g, v%d, %g, v%d, v%d), n %ld, data %d", ab[c][0], x, ab[c][1], y,
                   z, (long)lengths[l], data);
          vecs_check(&v, what);
        }
    vecs_free(&v);
  }
}

/* The entrywise operations, out of place and in place, with c = 0, -0, 1,
 * -1 and others (N_VScale copies for 1 and negates for -1 out of place),
 * divisions and inverses of zeros included. */
Test(fast_ops, entrywise)
{
  static const double cs[] = {0.0, -0.0, 1.0, -1.0, 2.5, -0.1};
  char what[160];
  for (size_t l = 0; l < NLEN; l++) {
    vecs v;
    vecs_make(&v, lengths[l]);
    for (int data = 0; data < NDATA; data++)
      for (int inplace = 0; inplace < 2; inplace++) {
        const int z = inplace ? 0 : 4;
#define BOTH(call_f, call_p, name)                                                                \
  do {                                                                                            \
    load_case(&v, data);                                                                          \
    call_f;                                                                                       \
    call_p;                                                                                       \
    snprintf(what, sizeof what, "%s, n %ld, data %d, %s", name, (long)lengths[l], data,            \
             inplace ? "z == x" : "z apart");                                                     \
    vecs_check(&v, what);                                                                         \
  } while (0)
        for (size_t c = 0; c < sizeof cs / sizeof cs[0]; c++) {
          char name[64];
          snprintf(name, sizeof name, "N_VConst(%g)", cs[c]);
          BOTH(N_VConst(cs[c], v.f[z]), N_VConst(cs[c], v.p[z]), name);
          snprintf(name, sizeof name, "N_VScale(%g)", cs[c]);
          BOTH(N_VScale(cs[c], v.f[0], v.f[z]), N_VScale(cs[c], v.p[0], v.p[z]), name);
          snprintf(name, sizeof name, "N_VAddConst(%g)", cs[c]);
          BOTH(N_VAddConst(v.f[0], cs[c], v.f[z]), N_VAddConst(v.p[0], cs[c], v.p[z]), name);
        }
        BOTH(N_VProd(v.f[0], v.f[1], v.f[z]), N_VProd(v.p[0], v.p[1], v.p[z]), "N_VProd");
        BOTH(N_VProd(v.f[0], v.f[0], v.f[z]), N_VProd(v.p[0], v.p[0], v.p[z]), "N_VProd(x, x)");
        BOTH(N_VDiv(v.f[0], v.f[1], v.f[z]), N_VDiv(v.p[0], v.p[1], v.p[z]), "N_VDiv (by zeros too)");
        BOTH(N_VDiv(v.f[0], v.f[2], v.f[z]), N_VDiv(v.p[0], v.p[2], v.p[z]), "N_VDiv");
        BOTH(N_VAbs(v.f[0], v.f[z]), N_VAbs(v.p[0], v.p[z]), "N_VAbs");
        BOTH(N_VInv(v.f[0], v.f[z]), N_VInv(v.p[0], v.p[z]), "N_VInv");
#undef BOTH
      }
    vecs_free(&v);
  }
}

/* The one-operand operations on NaNs of both signs (and infinities): the
 * sign and payload of a NaN come out as SUNDIALS' (N_VScale negates for
 * c = -1 and copies for c = 1 out of place, multiplies in place). */
Test(fast_ops, entrywise_nan)
{
  static const double cs[] = {1.0, -1.0, 0.0, -2.0};
  char what[160];
  for (size_t l = 0; l < NLEN; l++) {
    vecs v;
    vecs_make(&v, lengths[l]);
    for (int inplace = 0; inplace < 2; inplace++)
      for (size_t c = 0; c < sizeof cs / sizeof cs[0]; c++)
        for (int op = 0; op < 4; op++) {
          load_case(&v, 2);
          for (long i = 0; i < v.n; i += 3) /* NaN, -NaN, inf, -inf, ... */
            NV_DATA_S(v.f[0])[i] = NV_DATA_S(v.p[0])[i] =
                (i / 3) % 4 == 0 ? NAN : (i / 3) % 4 == 1 ? -NAN : (i / 3) % 4 == 2 ? INFINITY : -INFINITY;
          const int z = inplace ? 0 : 4;
          static const char *const names[] = {"N_VScale", "N_VAbs", "N_VInv", "N_VAddConst"};
          for (int side = 0; side < 2; side++) {
            N_Vector *w = side ? v.p : v.f;
            if (op == 0) N_VScale(cs[c], w[0], w[z]);
            if (op == 1) N_VAbs(w[0], w[z]);
            if (op == 2) N_VInv(w[0], w[z]);
            if (op == 3) N_VAddConst(w[0], cs[c], w[z]);
          }
          snprintf(what, sizeof what, "%s (c %g) on NaNs, n %ld, %s", names[op], cs[c], (long)lengths[l],
                   inplace ? "z == x" : "z apart");
          vecs_check(&v, what);
        }
    vecs_free(&v);
  }
}

/* The norms and minima (global and local entry points): random data with
 * negative values and both zeros, infinities, all-zero and all-negative
 * vectors. */
Test(fast_ops, reductions)
{
  char what[160];
  for (size_t l = 0; l < NLEN; l++) {
    vecs v;
    vecs_make(&v, lengths[l]);
    for (int data = 0; data < NDATA + 2; data++) {
      load_case(&v, data < NDATA ? data : 0);
      for (long i = 0; i < v.n && data >= NDATA; i++) /* vector 0 all -0 / all negative */
        NV_DATA_S(v.f[0])[i] = NV_DATA_S(v.p[0])[i] = data == NDATA ? -0.0 : -fabs(NV_DATA_S(v.p[1])[i]) - 1e-9;
      for (int x = 0; x < 2; x++) {
        snprintf(what, sizeof what, "n %ld, data %d, vector %d", (long)lengths[l], data, x);
        const double r_f[] = {N_VMaxNorm(v.f[x]),          N_VMaxNormLocal(v.f[x]), N_VWrmsNorm(v.f[x], v.f[2]),
                              N_VWSqrSumLocal(v.f[x], v.f[2]), N_VMin(v.f[x]),       N_VMinLocal(v.f[x]),
                              N_VWrmsNorm(v.f[x], v.f[1])};
        const double r_p[] = {N_VMaxNorm(v.p[x]),          N_VMaxNormLocal(v.p[x]), N_VWrmsNorm(v.p[x], v.p[2]),
                              N_VWSqrSumLocal(v.p[x], v.p[2]), N_VMin(v.p[x]),       N_VMinLocal(v.p[x]),
                              N_VWrmsNorm(v.p[x], v.p[1])};
        static const char *const names[] = {"N_VMaxNorm", "N_VMaxNormLocal", "N_VWrmsNorm", "N_VWSqrSumLocal",
                                            "N_VMin",     "N_VMinLocal",     "N_VWrmsNorm(x, y)"};
        for (size_t r = 0; r < sizeof r_f / sizeof r_f[0]; r++) {
          char w2[200];
          snprintf(w2, sizeof w2, "%s, %s", names[r], what);
          check_scalar(r_f[r], r_p[r], w2);
        }
        vecs_check(&v, what); /* inputs untouched */
      }
    }
    vecs_free(&v);
  }
}

/* How the fused operations are set on both sets before a comparison:
 * FUSED_DEFAULT: as made (plain: SUNDIALS' fallbacks through nvscale and
 * nvlinearsum; fast: fast_ops' versions), the integrators' case;
 * FUSED_ON: N_VEnableFusedOps_Serial(SUNTRUE) on every vector of both sets
 * (SUNDIALS' fused code, the other fast operations kept);
 * FUSED_OFF: N_VEnableFusedOps_Serial(SUNFALSE) on every vector (both fall
 * back, the fast set through the fast nvscale and nvlinearsum). */
enum { FUSED_DEFAULT, FUSED_ON, FUSED_OFF, NFUSED };
static const char *const fused_name[] = {"fused default", "fused enabled", "fused disabled"};

static void set_fused(vecs *v, int mode)
{
  if (mode == FUSED_DEFAULT) return;
  for (int k = 0; k < NV; k++) {
    cr_assert_eq(N_VEnableFusedOps_Serial(v->f[k], mode == FUSED_ON), 0);
    cr_assert_eq(N_VEnableFusedOps_Serial(v->p[k], mode == FUSED_ON), 0);
  }
  /* Enabling installs SUNDIALS' fused code over the fast one; the rest stays fast. */
  N_Vector f = v->f[NV - 1], p = v->p[NV - 1];
  cr_assert(f->ops->nvlinearcombination == p->ops->nvlinearcombination);
  cr_assert(f->ops->nvscaleaddmulti == p->ops->nvscaleaddmulti);
  cr_assert(mode == FUSED_ON ? p->ops->nvlinearcombination != NULL : p->ops->nvlinearcombination == NULL);
  cr_assert(f->ops->nvlinearsum != p->ops->nvlinearsum && f->ops->nvscale != p->ops->nvscale);
}

/* N_VLinearCombination with 1, 2, 3 and 5 terms, coefficients with 1, -1, 0,
 * equal and opposite ones, into a separate z and into X[0] (c[0] 1 or not),
 * in each fused mode. */
Test(fast_ops, linear_combination)
{
  static const double cs[][5] = {{1, 1, 1, 1, 1},          {-1, -1, -1, -1, -1},  {1, -1, 1, -1, 1},
                                 {-1, 1, -1, 1, -1},       {0.5, 0.5, 0.5, 0.5, 0.5}, {0.3, -0.3, 0.3, -0.3, 0.3},
                                 {0, 0, 2.5, -0.0, 1},     {1, 0.7, -1.3, 2e-3, -5e4}, {-0.25, 1, -1, 0.125, 3},
                                 {2.0 / 3, -1.0 / 7, 1, -1, 0.1}};
  static const int nvecs[] = {1, 2, 3, 5};
  char what[200];
  for (size_t l = 0; l < NLEN; l++)
    for (int mode = 0; mode < NFUSED; mode++) {
      vecs v;
      vecs_make(&v, lengths[l]);
      set_fused(&v, mode);
      for (int data = 0; data < NDATA; data++)
        for (size_t c = 0; c < sizeof cs / sizeof cs[0]; c++)
          for (size_t m = 0; m < sizeof nvecs / sizeof nvecs[0]; m++)
            for (int into_x0 = 0; into_x0 < 2; into_x0++) {
              const int nv = nvecs[m], z = into_x0 ? 0 : 6;
              load_case(&v, data);
              cr_assert_eq(N_VLinearCombination(nv, (double *)cs[c], v.f, v.f[z]), 0);
              cr_assert_eq(N_VLinearCombination(nv, (double *)cs[c], v.p, v.p[z]), 0);
              snprintf(what, sizeof what, "N_VLinearCombination(%d, c set %zu) into %s, n %ld, data %d, %s", nv, c,
                       into_x0 ? "X[0]" : "z", (long)lengths[l], data, fused_name[mode]);
              vecs_check(&v, what);
            }
      vecs_free(&v);
    }
}

/* N_VScaleAddMulti with 1, 2 and 3 vectors, coefficients 1, -1, 0 and
 * others, Z apart from Y and Z == Y, in each fused mode. */
Test(fast_ops, scale_add_multi)
{
  static const double as[][3] = {{1, 1, 1},    {-1, -1, -1}, {1, -1, 0},      {-1, 0.5, -0.0},
                                 {0.7, 0.7, -0.7}, {2.5, -3e-4, 1}, {-0.125, 1e6, -1}};
  char what[200];
  for (size_t l = 0; l < NLEN; l++)
    for (int mode = 0; mode < NFUSED; mode++) {
      vecs v;
      vecs_make(&v, lengths[l]);
      set_fused(&v, mode);
      for (int data = 0; data < NDATA; data++)
        for (size_t c = 0; c < sizeof as / sizeof as[0]; c++)
          for (int nv = 1; nv <= 3; nv++)
            for (int same = 0; same < 2; same++) {
              load_case(&v, data);
              N_Vector *Yf = v.f + 1, *Yp = v.p + 1; /* x = vector 0; Y = 1..3; Z = 4..6 or Y */
              N_Vector *Zf = same ? Yf : v.f + 4, *Zp = same ? Yp : v.p + 4;
              cr_assert_eq(N_VScaleAddMulti(nv, (double *)as[c], v.f[0], Yf, Zf), 0);
              cr_assert_eq(N_VScaleAddMulti(nv, (double *)as[c], v.p[0], Yp, Zp), 0);
              snprintf(what, sizeof what, "N_VScaleAddMulti(%d, a set %zu), %s, n %ld, data %d, %s", nv, c,
                       same ? "Z == Y" : "Z apart", (long)lengths[l], data, fused_name[mode]);
              vecs_check(&v, what);
            }
      vecs_free(&v);
    }
}

/* ---- sparse matrices ---- */

/* A rows x cols sparse matrix of the given type with NNZ nnz: a tridiagonal
 * pattern (inner index j-1, j, j+1 of outer index j, within range), without
 * its diagonal entry at `missing` (-1: none), extra entries on outer
 * indices past the inner dimension; random values with a +0 and a -0. */
static SUNMatrix band(sunindextype rows, sunindextype cols, int type, sunindextype nnz, sunindextype missing,
                      uint64_t seed)
{
  SUNMatrix A = SUNSparseMatrix(rows, cols, nnz, type, ctx);
  cr_assert_not_null(A);
  const sunindextype np = SM_NP_S(A), inner = type == CSC_MAT ? rows : cols;
  sunindextype *p = SM_INDEXPTRS_S(A), *ix = SM_INDEXVALS_S(A), k = 0;
  double *x = SM_DATA_S(A);
  rng_state = seed;
  for (sunindextype j = 0; j < np; j++) {
    p[j] = k;
    for (sunindextype i = j - 1; i <= j + 1; i++)
      if (i >= 0 && i < inner && i != missing) {
        cr_assert_lt(k, nnz);
        ix[k] = i;
        x[k++] = rng_double();
      }
    if (j >= inner && j - inner < inner) { /* outer indices with no diagonal: one entry */
      cr_assert_lt(k, nnz);
      ix[k] = j - inner;
      x[k++] = rng_double();
    }
  }
  p[np] = k;
  if (k > 1) x[1] = -0.0;
  if (k > 4) x[4] = 0.0;
  for (sunindextype q = k; q < nnz; q++) { /* spare storage: stale entries */
    ix[q] = q % inner;
    x[q] = 1e3 + (double)q;
  }
  return A;
}

static sunindextype band_nnz(sunindextype rows, sunindextype cols, int type, sunindextype missing)
{
  SUNMatrix A = band(rows, cols, type, rows * cols, missing, 1);
  const sunindextype nz = SM_INDEXPTRS_S(A)[SM_NP_S(A)];
  SUNMatDestroy(A);
  return nz;
}

/* The fast matrix (the same content, tb_fast_sparse_ops) of a plain one. */
static SUNMatrix fast_copy_of(SUNMatrix P)
{
  SUNMatrix F = SUNSparseMatrix(SM_ROWS_S(P), SM_COLUMNS_S(P), SM_NNZ_S(P), SM_SPARSETYPE_S(P), ctx);
  cr_assert_not_null(F);
  memcpy(SM_INDEXPTRS_S(F), SM_INDEXPTRS_S(P), (size_t)(SM_NP_S(P) + 1) * sizeof(sunindextype));
  memcpy(SM_INDEXVALS_S(F), SM_INDEXVALS_S(P), (size_t)SM_NNZ_S(P) * sizeof(sunindextype));
  memcpy(SM_DATA_S(F), SM_DATA_S(P), (size_t)SM_NNZ_S(P) * sizeof(double));
  tb_fast_sparse_ops(F);
  long at;
  cr_assert_eq(mat_diff(F, P, &at), 0);
  return F;
}

typedef struct {
  const char *name;
  sunindextype rows, cols;
  int type;
  sunindextype missing, spare; /* spare: NNZ beyond the pattern (negative: too little) */
} mat_case;

static const mat_case mat_cases[] = {
    {"tridiagonal 6x6 CSC", 6, 6, CSC_MAT, -1, 0},
    {"tridiagonal 6x6 CSC, 3 spare", 6, 6, CSC_MAT, -1, 3},
    {"tridiagonal 6x6 CSR", 6, 6, CSR_MAT, -1, 0},
    {"6x6 CSC without (2,2)", 6, 6, CSC_MAT, 2, 0},
    {"6x6 CSC without (2,2), 2 spare", 6, 6, CSC_MAT, 2, 2},
    {"6x6 CSC without (0,0)", 6, 6, CSC_MAT, 0, 0},
    {"6x6 CSR without (5,5), 1 spare", 6, 6, CSR_MAT, 5, 1},
    {"1x1 CSC", 1, 1, CSC_MAT, -1, 0},
    {"6x8 CSC (wide)", 6, 8, CSC_MAT, -1, 0},
    {"8x6 CSC (tall)", 8, 6, CSC_MAT, -1, 0},
    {"6x8 CSR", 6, 8, CSR_MAT, -1, 0},
};
#define NMAT (sizeof mat_cases / sizeof mat_cases[0])

static SUNMatrix make_case(const mat_case *m, uint64_t seed)
{
  const sunindextype nz = band_nnz(m->rows, m->cols, m->type, m->missing);
  return band(m->rows, m->cols, m->type, nz + m->spare, m->missing, seed);
}

/* tb_fast_sparse_ops overrides exactly clone, zero, copy and scaleaddi;
 * SUNMatClone gives the same empty matrix as SUNDIALS' (shape, type, NNZ,
 * zeroed arrays) but with the fast operations, and clones of clones too. */
Test(fast_ops, sparse_ops_and_clone)
{
  char what[160];
  for (size_t c = 0; c < NMAT; c++) {
    SUNMatrix P = make_case(&mat_cases[c], 11 + c), F = fast_copy_of(P);
    cr_assert(F->ops->clone != P->ops->clone && F->ops->zero != P->ops->zero && F->ops->copy != P->ops->copy &&
              F->ops->scaleaddi != P->ops->scaleaddi);
    cr_assert(F->ops->getid == P->ops->getid && F->ops->destroy == P->ops->destroy &&
              F->ops->scaleadd == P->ops->scaleadd && F->ops->matvec == P->ops->matvec &&
              F->ops->space == P->ops->space);
    SUNMatrix Fc = SUNMatClone(F), Pc = SUNMatClone(P);
    cr_assert(Fc && Pc);
    snprintf(what, sizeof what, "SUNMatClone, %s", mat_cases[c].name);
    check_mat(Fc, Pc, what);
    cr_assert(Fc->ops->clone == F->ops->clone && Fc->ops->zero == F->ops->zero && Fc->ops->copy == F->ops->copy &&
              Fc->ops->scaleaddi == F->ops->scaleaddi && Fc->ops->matvec == P->ops->matvec);
    cr_assert(Pc->ops->clone == P->ops->clone && Pc->ops->zero == P->ops->zero);
    SUNMatrix Fcc = SUNMatClone(Fc), Pcc = SUNMatClone(Pc);
    check_mat(Fcc, Pcc, what);
    cr_assert(Fcc->ops->copy == F->ops->copy && Fcc->ops->scaleaddi == F->ops->scaleaddi);
    check_mat(F, P, what); /* the originals untouched */
    SUNMatDestroy(Fcc);
    SUNMatDestroy(Pcc);
    SUNMatDestroy(Fc);
    SUNMatDestroy(Pc);
    SUNMatDestroy(F);
    SUNMatDestroy(P);
  }
}

/* SUNMatZero: data, indices and pointers all zero, as SUNDIALS does it. */
Test(fast_ops, sparse_zero)
{
  char what[160];
  for (size_t c = 0; c < NMAT; c++) {
    SUNMatrix P = make_case(&mat_cases[c], 21 + c), F = fast_copy_of(P);
    cr_assert_eq(SUNMatZero(F), SUNMAT_SUCCESS);
    cr_assert_eq(SUNMatZero(P), SUNMAT_SUCCESS);
    snprintf(what, sizeof what, "SUNMatZero, %s", mat_cases[c].name);
    check_mat(F, P, what);
    SUNMatDestroy(F);
    SUNMatDestroy(P);
  }
}

/* SUNMatCopy from a fast matrix into one of the same NNZ, of more (the rest
 * zeroed), of too few (SUNDIALS reallocates: the fallback), of none but the
 * pointers, and into incompatible ones (refused, the target untouched). */
Test(fast_ops, sparse_copy)
{
  static const sunindextype extra[] = {0, 4, -3, -1000};
  char what[200];
  for (size_t c = 0; c < NMAT; c++) {
    const mat_case *m = &mat_cases[c];
    SUNMatrix P = make_case(m, 31 + c), F = fast_copy_of(P);
    const sunindextype nz = SM_INDEXPTRS_S(P)[SM_NP_S(P)];
    for (size_t e = 0; e < sizeof extra / sizeof extra[0]; e++) {
      sunindextype nnz_b = nz + extra[e];
      if (nnz_b < 0) nnz_b = 0;
      /* Targets with other content: another pattern where it fits, else bare storage. */
      SUNMatrix Bp, Bf;
      if (band_nnz(m->rows, m->cols, m->type, 1) <= nnz_b) {
        Bp = band(m->rows, m->cols, m->type, nnz_b, 1, 41 + e);
        Bf = fast_copy_of(Bp);
      } else {
        Bp = SUNSparseMatrix(m->rows, m->cols, nnz_b, m->type, ctx);
        Bf = SUNSparseMatrix(m->rows, m->cols, nnz_b, m->type, ctx);
        cr_assert(Bp && Bf);
        for (sunindextype q = 0; q < nnz_b; q++) {
          SM_DATA_S(Bp)[q] = SM_DATA_S(Bf)[q] = -1.0 - (double)q;
          SM_INDEXVALS_S(Bp)[q] = SM_INDEXVALS_S(Bf)[q] = q % 3;
        }
      }
      cr_assert_eq(SUNMatCopy(F, Bf), SUNMAT_SUCCESS);
      cr_assert_eq(SUNMatCopy(P, Bp), SUNMAT_SUCCESS);
      snprintf(what, sizeof what, "SUNMatCopy, %s, into NNZ %ld (pattern %ld)", m->name, (long)nnz_b, (long)nz);
      check_mat(Bf, Bp, what);
      cr_assert_geq(SM_NNZ_S(Bp), nz);
      check_mat(F, P, what); /* the source untouched */
      SUNMatDestroy(Bf);
      SUNMatDestroy(Bp);
    }
    /* Incompatible: another shape, the other type. */
    SUNMatrix Xs[2][2] = {
        {SUNSparseMatrix(m->rows + 1, m->cols, 50, m->type, ctx), SUNSparseMatrix(m->rows + 1, m->cols, 50, m->type, ctx)},
        {SUNSparseMatrix(m->rows, m->cols, 50, m->type == CSC_MAT ? CSR_MAT : CSC_MAT, ctx),
         SUNSparseMatrix(m->rows, m->cols, 50, m->type == CSC_MAT ? CSR_MAT : CSC_MAT, ctx)}};
    for (int k = 0; k < 2; k++) {
      for (sunindextype q = 0; q < 50; q++) SM_DATA_S(Xs[k][0])[q] = SM_DATA_S(Xs[k][1])[q] = 0.5 + (double)q;
      cr_assert_eq(SUNMatCopy(F, Xs[k][0]), SUNMAT_ILL_INPUT);
      cr_assert_eq(SUNMatCopy(P, Xs[k][1]), SUNMAT_ILL_INPUT);
      snprintf(what, sizeof what, "SUNMatCopy refused, %s, target %d", m->name, k);
      check_mat(Xs[k][0], Xs[k][1], what);
      SUNMatDestroy(Xs[k][0]);
      SUNMatDestroy(Xs[k][1]);
    }
    SUNMatDestroy(F);
    SUNMatDestroy(P);
  }
}

/* SUNMatScaleAddI with c = 0, -0, 1, -1 and others: patterns with their
 * diagonal (fast_ops' loop), without (SUNDIALS' insertion, with spare
 * storage or reallocating), square, wide and tall, CSC and CSR; then
 * repeated on the result, as the integrators do after a copy. */
Test(fast_ops, sparse_scale_add_identity)
{
  static const double cs[] = {0.0, -0.0, 1.0, -1.0, 0.37, -2.5, 1e-12};
  char what[200];
  for (size_t c = 0; c < NMAT; c++)
    for (size_t k = 0; k < sizeof cs / sizeof cs[0]; k++) {
      SUNMatrix P = make_case(&mat_cases[c], 51 + c), F = fast_copy_of(P);
      cr_assert_eq(SUNMatScaleAddI(cs[k], F), SUNMAT_SUCCESS);
      cr_assert_eq(SUNMatScaleAddI(cs[k], P), SUNMAT_SUCCESS);
      snprintf(what, sizeof what, "SUNMatScaleAddI(%g), %s", cs[k], mat_cases[c].name);
      check_mat(F, P, what);
      cr_assert(F->ops->scaleaddi != P->ops->scaleaddi); /* still fast after a reallocation */
      cr_assert_eq(SUNMatScaleAddI(-0.75, F), SUNMAT_SUCCESS);
      cr_assert_eq(SUNMatScaleAddI(-0.75, P), SUNMAT_SUCCESS);
      snprintf(what, sizeof what, "SUNMatScaleAddI(%g) then (-0.75), %s", cs[k], mat_cases[c].name);
      check_mat(F, P, what);
      /* The Newton matrix as the linear solver interfaces make it: copy, then scale-add-I. */
      SUNMatrix Fs = SUNMatClone(F), Ps = SUNMatClone(P);
      cr_assert_eq(SUNMatCopy(F, Fs), SUNMAT_SUCCESS);
      cr_assert_eq(SUNMatCopy(P, Ps), SUNMAT_SUCCESS);
      cr_assert_eq(SUNMatScaleAddI(-cs[k], Fs), SUNMAT_SUCCESS);
      cr_assert_eq(SUNMatScaleAddI(-cs[k], Ps), SUNMAT_SUCCESS);
      snprintf(what, sizeof what, "clone, copy, SUNMatScaleAddI(%g), %s", -cs[k], mat_cases[c].name);
      check_mat(Fs, Ps, what);
      SUNMatDestroy(Fs);
      SUNMatDestroy(Ps);
      SUNMatDestroy(F);
      SUNMatDestroy(P);
    }
}
