/*
 * run.c - the integration with SUNDIALS (CVODE BDF + KLU, CVODE Adams,
 * ARKODE ERK, ARKODE ESDIRK + KLU), progress reports, and the failures translated into messages
 * a user can act on. SUNDIALS never prints: its error handler only records.
 */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <arkode/arkode_arkstep.h>
#include <arkode/arkode_erkstep.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "fast_ops.h"
#include "tb_simulator_internal.h"
#include "system_impl.h"

/* Progress inside an output interval: the CPU clock is read every this many RHS
 * evaluations, and the callback is called once this much CPU time has
 * passed since its last call. */
#define PROGRESS_EVALS 64
#define PROGRESS_CPU_SECONDS 0.2

/* What the callbacks share during a run. */
typedef struct {
  const tb_model *model;
  int n;                    /* state size */
  tb_integrator integrator;
  void *mem;                /* the CVODE, ERKStep or ARKStep memory */
  tb_progress_fn progress;
  void *user;
  double t_end;             /* the last output time */
  double c0, last_report;   /* CPU seconds of this thread (cpu_seconds()) */
  long rhs_count;
  double t_reported;        /* the largest t reported so far */
  bool stopped;             /* the callback asked to stop */
  bool nonfinite;           /* the last RHS evaluation met a non-finite state or derivative */
  double nonfinite_t;       /* at this time */
  char sundials_message[256]; /* SUNDIALS' last error or warning text */
  bool time_split;          /* measure rhs_s .. solve_s (tb_system_set_time_split) */
  int dirk_table;           /* dirk's ARKODE_DIRKTableID, chosen once a run (dirk_table) */
  double rhs_s, jac_s, factor_s, solve_s; /* time spent in each part (tb_run_stats) */
  long transitions;         /* slack/taut transitions located */
  int nslack, nshadow;      /* root functions: slack/taut per segment, then terminators per segment */
  int *roots_found;         /* nslack + nshadow (CVodeGetRootInfo) */
  long restarts;            /* restarts at a terminator */
  long steps0, rhs0, jac0;  /* the counts before the last restart (a terminator, a bead pass) */
  long passes;              /* beads passed (tb_crawl_pass) */
  double t_at;              /* the time the integration has reached */
  struct vel_solver *vel;   /* the velocity-system solver, or NULL (the full matrix) */
} tb_run_ctx;

/* Wall-clock seconds: the monotonic clock reads in tens of nanoseconds (the
 * process CPU clock needs a system call), so timing every evaluation and
 * solve costs well under 1 % of them. */
static double now_seconds(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The split's clock, read only when asked for: two reads around every
 * evaluation and solve cost about 3 % of a 10-bead run. */
static double split_start(const tb_run_ctx *c) { return c->time_split ? now_seconds() : 0.0; }
static void split_add(const tb_run_ctx *c, double *part, double t0)
{
  if (c->time_split) *part += now_seconds() - t0;
}

/* CPU seconds of the calling thread: a run's own, also when other runs use
 * other threads of the process (clock() would count them all). */
static double cpu_seconds(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* ---- progress ---- */

static long steps_taken(const tb_run_ctx *c)
{
  long steps = 0;
  if (!c->mem) return 0;
  if (c->integrator == TB_INTEGRATOR_ERK) ERKStepGetNumSteps(c->mem, &steps);
  else if (c->integrator == TB_INTEGRATOR_DIRK) ARKStepGetNumSteps(c->mem, &steps);
  else CVodeGetNumSteps(c->mem, &steps);
  return steps;
}

/* Calls the progress callback; false when it asks to stop. */
static bool report(tb_run_ctx *c, double t)
{
  c->last_report = cpu_seconds();
  if (t < c->t_reported) t = c->t_reported; /* never backwards */
  c->t_reported = t;
  const tb_progress p = {t, c->t_end, steps_taken(c), c->last_report - c->c0};
  if (c->progress(&p, c->user) != 0) c->stopped = true;
  return !c->stopped;
}

/* The integrator's time: its last accepted step (not a trial stage). */
static double current_time(const tb_run_ctx *c)
{
  double t = c->t_reported;
  if (c->integrator == TB_INTEGRATOR_ERK) ERKStepGetCurrentTime(c->mem, &t);
  else if (c->integrator == TB_INTEGRATOR_DIRK) ARKStepGetCurrentTime(c->mem, &t);
  else CVodeGetCurrentTime(c->mem, &t);
  return t;
}

/* ---- SUNDIALS callbacks ---- */

/* Whether every entry is finite, on every right-hand side (twice): an
 * exponent field of all ones (infinity, NaN), and only that, carries into
 * the sign bit when one is added at its lowest bit, so one OR over the
 * vector and one test at the end, with no branch per entry (vectorised). */
static bool all_finite(const double *v, int n)
{
  const uint64_t exponent = 0x7ff0000000000000u, exponent_one = 0x0010000000000000u;
  uint64_t carry = 0;
  for (int i = 0; i < n; i++) {
    uint64_t bits;
    memcpy(&bits, v + i, sizeof bits);
    carry |= (bits & exponent) + exponent_one;
  }
  return !(carry >> 63);
}

/* 0: done; 1: recoverable (a non-finite state: SUNDIALS retries with a
 * smaller step, then fails); -1: stop (the progress callback asked). */
static int rhs_cb(sunrealtype t, N_Vector y, N_Vector ydot, void *user)
{
  tb_run_ctx *c = user;
  /* Once asked to stop, every evaluation fails: an integrator that takes a
   * failed evaluation for a convergence failure (CVODE's fixed-point solver
   * does) and retries with a smaller step still stops. */
  if (c->stopped) return -1;
  const double *yv = N_VGetArrayPointer(y);
  double *f = N_VGetArrayPointer(ydot);
  const double t0 = split_start(c);
  c->nonfinite = !all_finite(yv, c->n);
  if (!c->nonfinite) {
    tb_rhs_eval(c->model, t, yv, f);
    c->nonfinite = !all_finite(f, c->n);
  }
  split_add(c, &c->rhs_s, t0);
  if (c->nonfinite) {
    c->nonfinite_t = t;
    return 1;
  }
  if (c->progress && ++c->rhs_count % PROGRESS_EVALS == 0 && c->mem &&
      cpu_seconds() - c->last_report >= PROGRESS_CPU_SECONDS && !report(c, current_time(c)))
    return -1;
  return 0;
}

static int jac_cb(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix J, void *user, N_Vector t1,
                  N_Vector t2, N_Vector t3)
{
  (void)fy, (void)t1, (void)t2, (void)t3;
  tb_run_ctx *c = user;
  const double t0 = split_start(c);
  const tb_pattern *p = &c->model->pattern;
  /* CVODE may hand back a matrix it has modified; restore the fixed pattern. */
  sunindextype *cp = SUNSparseMatrix_IndexPointers(J), *ri = SUNSparseMatrix_IndexValues(J);
  for (int col = 0; col <= c->n; col++) cp[col] = p->colptr[col];
  for (int q = 0; q < p->nnz; q++) ri[q] = p->rowind[q];
  tb_jacobian_fill(c->model, t, N_VGetArrayPointer(y), SUNSparseMatrix_Data(J));
  split_add(c, &c->jac_s, t0);
  return 0;
}

/* Root functions: one per segment, changing sign where it goes slack or
 * taut again. */
static int slack_cb(sunrealtype t, N_Vector y, sunrealtype *g, void *user)
{
  const tb_run_ctx *c = user;
  if (c->nslack) tb_slack_functions(c->model, t, N_VGetArrayPointer(y), g);
  if (c->nshadow) tb_shadow_functions(c->model, t, N_VGetArrayPointer(y), g + c->nslack);
  return 0;
}

/* SUNDIALS' errors and warnings: kept for the message, never printed. */
static void err_cb(int code, const char *module, const char *function, char *msg, void *user)
{
  (void)code;
  tb_run_ctx *c = user;
  snprintf(c->sundials_message, sizeof c->sundials_message, "%s: %s: %s", module ? module : "?",
           function ? function : "?", msg ? msg : "");
}

/* ---- KLU, timed ---- */

/* A linear solver that hands every call to KLU and adds the time of its
 * factorisations and solves to the run's split. */
typedef struct {
  SUNLinearSolver klu;
  tb_run_ctx *c;
} timed_klu;

static timed_klu *tk(SUNLinearSolver S) { return S->content; }
static SUNLinearSolver_Type tk_type(SUNLinearSolver S) { return SUNLinSolGetType(tk(S)->klu); }
static SUNLinearSolver_ID tk_id(SUNLinearSolver S) { return SUNLinSolGetID(tk(S)->klu); }
static int tk_initialize(SUNLinearSolver S) { return SUNLinSolInitialize(tk(S)->klu); }
static sunindextype tk_lastflag(SUNLinearSolver S) { return SUNLinSolLastFlag(tk(S)->klu); }
static int tk_space(SUNLinearSolver S, long *rw, long *iw) { return SUNLinSolSpace(tk(S)->klu, rw, iw); }

static int tk_setup(SUNLinearSolver S, SUNMatrix A)
{
  const double t0 = split_start(tk(S)->c);
  const int r = SUNLinSolSetup(tk(S)->klu, A);
  split_add(tk(S)->c, &tk(S)->c->factor_s, t0);
  return r;
}

static int tk_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, sunrealtype tol)
{
  const double t0 = split_start(tk(S)->c);
  const int r = SUNLinSolSolve(tk(S)->klu, A, x, b, tol);
  split_add(tk(S)->c, &tk(S)->c->solve_s, t0);
  return r;
}

static int tk_free(SUNLinearSolver S)
{
  if (!S) return 0;
  if (S->content) {
    SUNLinSolFree(tk(S)->klu);
    free(S->content);
    S->content = NULL;
  }
  SUNLinSolFreeEmpty(S);
  return 0;
}

static SUNLinearSolver timed_klu_create(N_Vector y, SUNMatrix A, SUNContext ctx, tb_run_ctx *c)
{
  SUNLinearSolver klu = SUNLinSol_KLU(y, A, ctx);
  SUNLinearSolver S = klu ? SUNLinSolNewEmpty(ctx) : NULL;
  timed_klu *content = S ? malloc(sizeof *content) : NULL;
  if (!content) {
    if (S) SUNLinSolFreeEmpty(S);
    if (klu) SUNLinSolFree(klu);
    return NULL;
  }
  *content = (timed_klu){klu, c};
  S->content = content;
  S->ops->gettype = tk_type;
  S->ops->getid = tk_id;
  S->ops->initialize = tk_initialize;
  S->ops->setup = tk_setup;
  S->ops->solve = tk_solve;
  S->ops->lastflag = tk_lastflag;
  S->ops->space = tk_space;
  S->ops->free = tk_free;
  return S;
}

/* ---- the Newton matrix through the velocity system ---- */

/*
 * The state is second order: the position rows of f are each body's
 * velocity states (tb_rhs_eval copies them), so without dampers the
 * Jacobian is, body by body, J = [[0, I], [K, D]] (K the position coupling,
 * D the velocity coupling of internal damping). Eliminating the positions
 * from (I - gamma J) (x, v) = (bx, bv) leaves
 *   (I - gamma D - gamma^2 K) v = bv + gamma K bx,   x = bx + gamma v,
 * exact in exact arithmetic: KLU factors and solves a matrix of half the
 * rows and 3/8 of the entries (a chain), and the full I - gamma J is never
 * formed. The linear-system function (ARKStepSetLinSysFn, CVodeSetLinSysFn:
 * they hand over gamma) keeps the Jacobian itself and fills the velocity
 * matrix; the solver below is the elimination around KLU.
 */
typedef struct vel_solver {
  SUNLinearSolver klu;  /* on the velocity matrix */
  SUNMatrix V;          /* I - gamma D - gamma^2 K: 3 rows a body; ARKODE's or CVODE's A */
  N_Vector bv, xv;      /* 3 entries a body */
  int n;                /* full state size (6 a body) */
  double *J;            /* the last Jacobian's values on the model's pattern */
  /* The Jacobian's velocity rows: entry e is J[vq[e]], added into V's entry
   * vto[e]; the first nk are K (position columns), the rest D. The position
   * rows hold only 0 and I (tb_jacobian_fill). */
  int nvel, nk, *vq, *vto;
  /* K's 3x3 blocks by body rows, for K bx: blocks krow[i] .. krow[i + 1] - 1
   * of body i's rows, block e in the columns of body kcol[e], its entry (r, c)
   * kval[9 e + 3 r + c] (copied from J[kq[...]]). */
  int nkb, *krow, *kcol, *kq;
  double *kval;
  int *diag;            /* per row of V: its diagonal entry */
  double gamma;         /* that of the matrix set up */
  double k_sign;        /* 1; -1 only for the tests' negative control */
  tb_run_ctx *c;
} vel_solver;

static vel_solver *vs(SUNLinearSolver S) { return S->content; }
static SUNLinearSolver_Type vs_type(SUNLinearSolver S) { (void)S; return SUNLINEARSOLVER_DIRECT; }
static SUNLinearSolver_ID vs_id(SUNLinearSolver S) { (void)S; return SUNLINEARSOLVER_CUSTOM; }
static int vs_initialize(SUNLinearSolver S) { return SUNLinSolInitialize(vs(S)->klu); }
static sunindextype vs_lastflag(SUNLinearSolver S) { return SUNLinSolLastFlag(vs(S)->klu); }

/* Position states (the first 3 of a body's 6) and their columns, which hold K. */
static bool position_index(int j) { return j % 6 < 3; }
/* Row 6 i + 3 + r of the full state as row 3 i + r of V. */
static int velocity_row(int r) { return 3 * (r / 6) + r % 6 - 3; }

/* Fills V = I - gamma D - gamma^2 K from the kept Jacobian. */
static void vs_fill(vel_solver *v, double gamma)
{
  double *a = SUNSparseMatrix_Data(v->V);
  memset(a, 0, (size_t)SUNSparseMatrix_NNZ(v->V) * sizeof *a);
  const double gk = -v->k_sign * gamma * gamma, gd = -gamma;
  for (int e = 0; e < v->nk; e++) a[v->vto[e]] += gk * v->J[v->vq[e]];
  for (int e = v->nk; e < v->nvel; e++) a[v->vto[e]] += gd * v->J[v->vq[e]];
  for (int r = 0; r < v->n / 2; r++) a[v->diag[r]] += 1.0;
  v->gamma = gamma;
}

/* ARKODE's and CVODE's linear-system function: a fresh Jacobian unless jok,
 * then the velocity matrix for this gamma. */
static int vs_linsys(tb_run_ctx *c, double t, N_Vector y, int jok, int *jcur, double gamma)
{
  vel_solver *v = c->vel;
  const double t0 = split_start(c);
  if (!jok) {
    tb_jacobian_fill(c->model, t, N_VGetArrayPointer(y), v->J);
    for (int e = 0; e < 9 * v->nkb; e++) v->kval[e] = v->J[v->kq[e]];
  }
  *jcur = !jok;
  vs_fill(v, gamma);
  split_add(c, &c->jac_s, t0);
  return 0;
}

static int ark_linsys_cb(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix A, SUNMatrix M, sunbooleantype jok,
                         sunbooleantype *jcur, sunrealtype gamma, void *user, N_Vector t1, N_Vector t2, N_Vector t3)
{
  (void)fy, (void)A, (void)M, (void)t1, (void)t2, (void)t3;
  int cur = 0;
  const int r = vs_linsys(user, t, y, jok, &cur, gamma);
  *jcur = cur ? SUNTRUE : SUNFALSE;
  return r;
}

static int cv_linsys_cb(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix A, sunbooleantype jok, sunbooleantype *jcur,
                        sunrealtype gamma, void *user, N_Vector t1, N_Vector t2, N_Vector t3)
{
  (void)fy, (void)A, (void)t1, (void)t2, (void)t3;
  int cur = 0;
  const int r = vs_linsys(user, t, y, jok, &cur, gamma);
  *jcur = cur ? SUNTRUE : SUNFALSE;
  return r;
}

static int vs_setup(SUNLinearSolver S, SUNMatrix A)
{
  (void)A; /* it is vs(S)->V */
  const double t0 = split_start(vs(S)->c);
  const int r = SUNLinSolSetup(vs(S)->klu, vs(S)->V);
  split_add(vs(S)->c, &vs(S)->c->factor_s, t0);
  return r;
}

/* (I - gamma J) x = b with gamma that of the last set-up. */
static int vs_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, sunrealtype tol)
{
  (void)A;
  vel_solver *v = vs(S);
  const double t0 = split_start(v->c);
  const double *bb = N_VGetArrayPointer(b), g = v->gamma;
  double *xx = N_VGetArrayPointer(x), *bv = N_VGetArrayPointer(v->bv);
  const double *xv = N_VGetArrayPointer(v->xv);
  const int nb = v->n / 6;
  /* bv + gamma K bx */
  for (int i = 0; i < nb; i++) {
    double s0 = 0, s1 = 0, s2 = 0;
    for (int e = v->krow[i]; e < v->krow[i + 1]; e++) {
      const double *k = v->kval + 9 * e, *bx = bb + 6 * v->kcol[e];
      s0 += k[0] * bx[0] + k[1] * bx[1] + k[2] * bx[2];
      s1 += k[3] * bx[0] + k[4] * bx[1] + k[5] * bx[2];
      s2 += k[6] * bx[0] + k[7] * bx[1] + k[8] * bx[2];
    }
    bv[3 * i] = bb[6 * i + 3] + g * s0;
    bv[3 * i + 1] = bb[6 * i + 4] + g * s1;
    bv[3 * i + 2] = bb[6 * i + 5] + g * s2;
  }
  const int r = SUNLinSolSolve(v->klu, v->V, v->xv, v->bv, tol);
  for (int i = 0; i < nb; i++)
    for (int k = 0; k < 3; k++) {
      xx[6 * i + k] = bb[6 * i + k] + g * xv[3 * i + k];
      xx[6 * i + 3 + k] = xv[3 * i + k];
    }
  split_add(v->c, &v->c->solve_s, t0);
  return r;
}

static int vs_free(SUNLinearSolver S)
{
  if (!S) return 0;
  vel_solver *v = S->content;
  if (v) {
    if (v->klu) SUNLinSolFree(v->klu);
    if (v->bv) N_VDestroy(v->bv);
    if (v->xv) N_VDestroy(v->xv);
    free(v->J);
    free(v->vq);
    free(v->vto);
    free(v->krow);
    free(v->kcol);
    free(v->kq);
    free(v->kval);
    free(v->diag);
    free(v);
    S->content = NULL;
  }
  SUNLinSolFreeEmpty(S);
  return 0;
}

static int cmp_index(const void *a, const void *b)
{
  const sunindextype x = *(const sunindextype *)a, y = *(const sunindextype *)b;
  return (x > y) - (x < y);
}

/* The velocity matrix's pattern from the Jacobian's: entry (3 i + r, 3 k + c)
 * wherever the velocity row 6 i + 3 + r meets column 6 k + c or 6 k + 3 + c
 * (the same blocks: a body and its chain neighbours); to[q]: Jacobian entry
 * q's entry of V, -1 in a position row. NULL: out of memory. */
static SUNMatrix vs_pattern(const tb_pattern *p, int n, int *to, int *diag, SUNContext ctx)
{
  const int nv = n / 2;
  int *mark = malloc((size_t)nv * sizeof *mark), *at = malloc((size_t)nv * sizeof *at);
  sunindextype *rows = malloc((size_t)(p->nnz + nv) * sizeof *rows), *colptr = malloc((size_t)(nv + 1) * sizeof *colptr);
  SUNMatrix V = NULL;
  if (!mark || !at || !rows || !colptr) goto done;
  for (int r = 0; r < nv; r++) mark[r] = -1;
  sunindextype nnz = 0;
  for (int cv = 0; cv < nv; cv++) {
    colptr[cv] = nnz;
    const int cols[2] = {6 * (cv / 3) + cv % 3, 6 * (cv / 3) + 3 + cv % 3};
    for (int h = 0; h < 2; h++)
      for (int q = p->colptr[cols[h]]; q < p->colptr[cols[h] + 1]; q++) {
        const int r = p->rowind[q];
        if (position_index(r)) continue;
        const int rv = velocity_row(r);
        if (mark[rv] != cv) mark[rv] = cv, rows[nnz++] = rv;
      }
    if (mark[cv] != cv) mark[cv] = cv, rows[nnz++] = cv; /* the identity's diagonal */
    qsort(rows + colptr[cv], (size_t)(nnz - colptr[cv]), sizeof *rows, cmp_index);
  }
  colptr[nv] = nnz;
  V = SUNSparseMatrix(nv, nv, nnz, CSC_MAT, ctx);
  if (!V) goto done;
  memcpy(SUNSparseMatrix_IndexPointers(V), colptr, (size_t)(nv + 1) * sizeof *colptr);
  memcpy(SUNSparseMatrix_IndexValues(V), rows, (size_t)nnz * sizeof *rows);
  for (int cv = 0; cv < nv; cv++) {
    for (sunindextype e = colptr[cv]; e < colptr[cv + 1]; e++) at[rows[e]] = (int)e;
    diag[cv] = at[cv];
    const int cols[2] = {6 * (cv / 3) + cv % 3, 6 * (cv / 3) + 3 + cv % 3};
    for (int h = 0; h < 2; h++)
      for (int q = p->colptr[cols[h]]; q < p->colptr[cols[h] + 1]; q++) {
        const int r = p->rowind[q];
        to[q] = position_index(r) ? -1 : at[velocity_row(r)];
      }
  }
done:
  free(mark);
  free(at);
  free(rows);
  free(colptr);
  return V;
}

/* The lists of the Jacobian's velocity rows (vel_solver) from to[]. */
static int vs_lists(vel_solver *v, const tb_pattern *p, const int *to)
{
  int nvel = 0, nk = 0;
  for (int j = 0; j < v->n; j++)
    for (int q = p->colptr[j]; q < p->colptr[j + 1]; q++)
      if (to[q] >= 0) nvel++, nk += position_index(j);
  v->nvel = nvel, v->nk = nk;
  v->vq = malloc((size_t)nvel * sizeof *v->vq);
  v->vto = malloc((size_t)nvel * sizeof *v->vto);
  const int nb = v->n / 6;
  int nkb = 0;
  for (int b = 0; b < p->nblocks; b++) nkb += p->blocks[b].row_block % 2 == 1 && p->blocks[b].col_block % 2 == 0;
  v->nkb = nkb;
  v->krow = calloc((size_t)nb + 1, sizeof *v->krow);
  v->kcol = malloc((size_t)(nkb ? nkb : 1) * sizeof *v->kcol);
  v->kq = malloc((size_t)(9 * nkb + 1) * sizeof *v->kq);
  v->kval = calloc((size_t)(9 * nkb + 1), sizeof *v->kval);
  if (!v->vq || !v->vto || !v->krow || !v->kcol || !v->kq || !v->kval) return TB_SIM_ENOMEM;
  int ek = 0, ed = nk;
  for (int j = 0; j < v->n; j++)
    for (int q = p->colptr[j]; q < p->colptr[j + 1]; q++) {
      if (to[q] < 0) continue;
      const int e = position_index(j) ? ek++ : ed++;
      v->vq[e] = q, v->vto[e] = to[q];
    }
  /* K's blocks: a velocity row block (odd) in a position column block (even) */
  for (int b = 0; b < p->nblocks; b++)
    if (p->blocks[b].row_block % 2 == 1 && p->blocks[b].col_block % 2 == 0) v->krow[p->blocks[b].row_block / 2 + 1]++;
  for (int i = 0; i < nb; i++) v->krow[i + 1] += v->krow[i];
  int *fill = malloc((size_t)nb * sizeof *fill);
  if (!fill) return TB_SIM_ENOMEM;
  memcpy(fill, v->krow, (size_t)nb * sizeof *fill);
  for (int b = 0; b < p->nblocks; b++) {
    const tb_block *blk = &p->blocks[b];
    if (blk->row_block % 2 != 1 || blk->col_block % 2 != 0) continue;
    const int e = fill[blk->row_block / 2]++;
    v->kcol[e] = blk->col_block / 2;
    for (int r = 0; r < 3; r++)
      for (int c = 0; c < 3; c++) v->kq[9 * e + 3 * r + c] = blk->base + c * blk->stride + r;
  }
  free(fill);
  return TB_SIM_OK;
}

/* The velocity-system solver and its matrix (*V, for the integrator's
 * SetLinearSolver); NULL: out of memory. */
static SUNLinearSolver vel_solver_create(const tb_system *sys, SUNContext ctx, tb_run_ctx *c, SUNMatrix *V)
{
  const tb_pattern *p = &sys->model.pattern;
  const int n = state_size(sys), nv = n / 2;
  SUNLinearSolver S = SUNLinSolNewEmpty(ctx);
  vel_solver *v = S ? calloc(1, sizeof *v) : NULL;
  if (!v) {
    if (S) SUNLinSolFreeEmpty(S);
    return NULL;
  }
  S->content = v;
  S->ops->gettype = vs_type;
  S->ops->getid = vs_id;
  S->ops->initialize = vs_initialize;
  S->ops->setup = vs_setup;
  S->ops->solve = vs_solve;
  S->ops->lastflag = vs_lastflag;
  S->ops->free = vs_free;
  *v = (vel_solver){.n = n, .k_sign = sys->newton_matrix < 0 ? -1.0 : 1.0, .c = c};
  int *to = malloc((size_t)p->nnz * sizeof *to);
  v->J = calloc((size_t)p->nnz, sizeof *v->J);
  v->diag = malloc((size_t)nv * sizeof *v->diag);
  v->bv = N_VNew_Serial(nv, ctx);
  v->xv = N_VNew_Serial(nv, ctx);
  if (to && v->J && v->diag && v->bv && v->xv) v->V = vs_pattern(p, n, to, v->diag, ctx);
  if (v->V && vs_lists(v, p, to) == TB_SIM_OK) v->klu = SUNLinSol_KLU(v->bv, v->V, ctx);
  free(to);
  if (!v->klu) {
    if (v->V) SUNMatDestroy(v->V);
    vs_free(S);
    return NULL;
  }
  *V = v->V;
  c->vel = v;
  return S;
}

/* The velocity system applies where the state is 6 numbers a body: a
 * damper's elongation, the thermal model's temperatures and the CM
 * feedback's length are first-order states outside the structure. */
static bool use_velocity_system(const tb_system *sys)
{
  return state_size(sys) == 6 * sys->nbodies && sys->newton_matrix != 1;
}

/* ---- the solver ---- */

typedef struct {
  SUNContext ctx;
  N_Vector y, atol;
  SUNMatrix A;
  SUNLinearSolver LS;
  SUNNonlinearSolver NLS;
  void *cvode, *erk, *ark;
} tb_solver;

static void solver_free(tb_solver *s)
{
  if (s->cvode) CVodeFree(&s->cvode);
  if (s->erk) ERKStepFree(&s->erk);
  if (s->ark) ARKStepFree(&s->ark);
  if (s->LS) SUNLinSolFree(s->LS);
  if (s->NLS) SUNNonlinSolFree(s->NLS);
  if (s->A) SUNMatDestroy(s->A);
  if (s->y) N_VDestroy(s->y);
  if (s->atol) N_VDestroy(s->atol);
  if (s->ctx) SUNContext_Free(&s->ctx);
}

/* Absolute tolerances: rtol times the scale of the departure from the
 * reference configuration (tb_system_prepare) and the speed at which the
 * frame sweeps it; the out-of-plane components on their own scale. */
/* The absolute tolerance of the offsets in the orbit plane, m: never below
 * 64 ulps of the longest segment, since there the reference configuration
 * turns, so segment vectors carry the round-off of their length, and asking
 * for less makes the steps chase it. */
static double in_plane_atol(const tb_system *sys, double rtol)
{
  double longest = 0;
  for (int k = 0; k < sys->nsegments; k++) longest = fmax(longest, sys->model.eq_length[k]);
  return fmax(rtol * sys->atol_length, 64 * DBL_EPSILON * longest);
}

static void fill_atol(const tb_system *sys, double rtol, double *atol)
{
  /* In the orbit plane: in_plane_atol. Out of the plane the reference
   * configuration has no component: segment vectors are differences of the
   * offsets themselves, and only their own 64 ulps bound the tolerance. */
  const double L = in_plane_atol(sys, rtol) / rtol;
  /* A start without out-of-plane offsets gives no scale for the motion the
   * plane's may drive there: the in-plane one. */
  const double Lz = sys->atol_normal == 0 || sys->normal_atol_floored
                      ? L
                      : fmax(rtol, 64 * DBL_EPSILON) * sys->atol_normal / rtol;
  const double w = sys->model.frame_rate;
  for (int i = 0; i < sys->nbodies; i++)
    for (int j = 0; j < 3; j++) {
      const double s = j == 2 ? Lz : L;
      atol[body_offset(i) + j] = rtol * s;
      atol[body_offset(i) + 3 + j] = rtol * w * s;
    }
  /* a dashpot's elongation is a length like the offsets */
  for (int k = 0; k < sys->nsegments; k++)
    if (sys->segments[k].damper >= 0) atol[sys->segments[k].damper] = rtol * L;
  /* the CM feedback's length like the offsets */
  if (sys->model.control >= 0) atol[sys->model.control] = rtol * L;
  /* a temperature to rtol of the initial one */
  for (int k = 0; k < sys->nsegments; k++)
    if (sys->segments[k].thermal >= 0) atol[sys->segments[k].thermal] = rtol * sys->env.temperature0;
}

/* The Verner 6(5) pair (8 stages; its last node is c = 1 but its last row of
 * A is not b, so it is not first-same-as-last). SUNDIALS before 6.7.0 decides
 * FSAL from c alone (upstream issue 311) and then starts each step from the
 * last stage's derivative instead of f(y_n): errors ~100 times the
 * tolerance. There a ninth stage with c = 0, a zero row of A and zero
 * weights breaks the detection, at one more evaluation per step (9, not 8). */
static int set_erk_table(const tb_system *sys, void *erk)
{
  if (!TB_SUNDIALS_ERK_FSAL_BUG || sys->erk_table_as_shipped) return ERKStepSetTableNum(erk, ARKODE_VERNER_8_5_6);
  const ARKodeButcherTable v = ARKodeButcherTable_LoadERK(ARKODE_VERNER_8_5_6);
  if (!v) return -1;
  const int s = v->stages;
  ARKodeButcherTable t = ARKodeButcherTable_Alloc(s + 1, SUNTRUE);
  if (!t) {
    ARKodeButcherTable_Free(v);
    return -1;
  }
  t->q = v->q;
  t->p = v->p;
  for (int i = 0; i < s; i++) {
    for (int j = 0; j < s; j++) t->A[i][j] = v->A[i][j];
    t->c[i] = v->c[i];
    t->b[i] = v->b[i];
    t->d[i] = v->d[i];
  }
  /* Alloc zeroes the extra row, node and weights. */
  const int flag = ERKStepSetTable(erk, t); /* copies the table */
  ARKodeButcherTable_Free(t);
  ARKodeButcherTable_Free(v);
  return flag;
}

/* CVODE reports slack/taut transitions (root finding on
 * tb_slack_functions) unless a test turned it off; see advance(). */
static bool slack_roots(const tb_system *sys) { return sys->nsegments > 0 && !sys->no_slack_roots; }

/* The Newton matrix and its solver: the velocity system where it applies,
 * else I - gamma J itself with KLU. */
static int newton_solver_create(tb_system *sys, tb_solver *s, tb_run_ctx *c)
{
  if (use_velocity_system(sys)) {
    s->LS = vel_solver_create(sys, s->ctx, c, &s->A);
    if (!s->LS) return tb_fail(sys, TB_SIM_ENOMEM, -1, -1, "the velocity-system solver: out of memory");
    return TB_SIM_OK;
  }
  const int n = state_size(sys);
  s->A = SUNSparseMatrix(n, n, sys->model.pattern.nnz, CSC_MAT, s->ctx);
  if (!s->A) return tb_fail(sys, TB_SIM_ENOMEM, -1, -1, "out of memory");
  tb_fast_sparse_ops(s->A);
  s->LS = timed_klu_create(s->y, s->A, s->ctx, c);
  if (!s->LS) return tb_fail(sys, TB_SIM_ENOMEM, -1, -1, "SUNLinSol_KLU failed (out of memory)");
  return TB_SIM_OK;
}

static ARKODE_DIRKTableID dirk_table(const tb_system *sys);

static int solver_create(tb_system *sys, const tb_run_options *o, tb_solver *s, tb_run_ctx *c, double t0,
                         const double *y0)
{
  const int n = state_size(sys);
  int status;
  if (SUNContext_Create(NULL, &s->ctx)) return tb_fail(sys, TB_SIM_ENOMEM, -1, -1, "SUNDIALS context: out of memory");
  s->y = N_VNew_Serial(n, s->ctx);
  s->atol = N_VNew_Serial(n, s->ctx);
  if (!s->y || !s->atol) return tb_fail(sys, TB_SIM_ENOMEM, -1, -1, "out of memory");
  tb_fast_nvector_ops(s->y); /* SUNDIALS clones its work vectors from y */
  tb_fast_nvector_ops(s->atol);
  memcpy(N_VGetArrayPointer(s->y), y0, (size_t)n * sizeof(double));
  fill_atol(sys, o->rtol, N_VGetArrayPointer(s->atol));
  int flag;
  if (o->integrator == TB_INTEGRATOR_ERK) {
    s->erk = ERKStepCreate(rhs_cb, t0, s->y, s->ctx);
    if (!s->erk) return tb_fail(sys, TB_SIM_ENOMEM, -1, -1, "ERKStepCreate failed (out of memory)");
    flag = ERKStepSetErrHandlerFn(s->erk, err_cb, c);
    flag |= ERKStepSetUserData(s->erk, c);
    flag |= ERKStepSVtolerances(s->erk, o->rtol, s->atol);
    flag |= set_erk_table(sys, s->erk);
    flag |= ERKStepSetMaxNumSteps(s->erk, -1);
    if (flag) return tb_fail(sys, TB_SIM_EINTEGRATE, -1, -1, "ARKODE set-up failed: %s", c->sundials_message);
    c->mem = s->erk;
    return TB_SIM_OK;
  }
  if (o->integrator == TB_INTEGRATOR_DIRK) {
    /* An ESDIRK of order 5, A- and L-stable, stiffly accurate (dirk_table);
     * Newton iterations with the analytic Jacobian. */
    s->ark = ARKStepCreate(NULL, rhs_cb, t0, s->y, s->ctx);
    if (!s->ark) return tb_fail(sys, TB_SIM_ENOMEM, -1, -1, "ARKStepCreate failed (out of memory)");
    if ((status = newton_solver_create(sys, s, c)) != TB_SIM_OK) return status;
    flag = ARKStepSetErrHandlerFn(s->ark, err_cb, c);
    flag |= ARKStepSetUserData(s->ark, c);
    flag |= ARKStepSVtolerances(s->ark, o->rtol, s->atol);
    flag |= ARKStepSetTableNum(s->ark, (ARKODE_DIRKTableID)c->dirk_table, ARKODE_ERK_NONE);
    flag |= ARKStepSetMaxNumSteps(s->ark, -1);
    flag |= ARKStepSetLinearSolver(s->ark, s->LS, s->A);
    flag |= c->vel ? ARKStepSetLinSysFn(s->ark, ark_linsys_cb) : ARKStepSetJacFn(s->ark, jac_cb);
    /* Stage equations solved to 0.003 of the error weights, not ARKODE's
     * 0.1: the embedded error estimate differences the stage values, so a
     * looser Newton residual enters it as noise and holds the steps small
     * (the 100-bead chain of bench/work_precision.py at rtol 1e-7: 4980
     * steps an orbit at 0.1, 931 at 0.003). Each stage's f is evaluated,
     * not deduced from the Newton iterate (ARKStepSetDeduceImplicitRhs):
     * deduced, it was 14 % cheaper at matched error on that chain, but the
     * error stopped following rtol on the cases: with 0.03, wg2-bowed-tether's
     * line.bow_out 6.3e-7 from the reference at rtol 1e-10 (3.6e-8
     * evaluated); with 0.003, wg3-massless 1.05e-4 at both rtol 1e-6 and
     * 1e-8 (the report's work-precision test). The variable-order
     * interpolant predicts each stage closer to its solution, so Newton
     * needs fewer iterations for that accuracy. */
    flag |= ARKStepSetNonlinConvCoef(s->ark, 0.003);
    flag |= ARKStepSetPredictorMethod(s->ark, 2);
    if (flag) return tb_fail(sys, TB_SIM_EINTEGRATE, -1, -1, "ARKODE set-up failed: %s", c->sundials_message);
    c->mem = s->ark;
    return TB_SIM_OK;
  }
  s->cvode = CVodeCreate(o->integrator == TB_INTEGRATOR_BDF ? CV_BDF : CV_ADAMS, s->ctx);
  if (!s->cvode) return tb_fail(sys, TB_SIM_ENOMEM, -1, -1, "CVodeCreate failed (out of memory)");
  flag = CVodeSetErrHandlerFn(s->cvode, err_cb, c);
  flag |= CVodeInit(s->cvode, rhs_cb, t0, s->y);
  flag |= CVodeSetUserData(s->cvode, c);
  flag |= CVodeSVtolerances(s->cvode, o->rtol, s->atol);
  flag |= CVodeSetMaxNumSteps(s->cvode, -1);
  if (o->max_order > 0) flag |= CVodeSetMaxOrd(s->cvode, o->max_order);
  if (flag) return tb_fail(sys, TB_SIM_EINTEGRATE, -1, -1, "CVODE set-up failed: %s", c->sundials_message);
  if (o->integrator == TB_INTEGRATOR_BDF) {
    if ((status = newton_solver_create(sys, s, c)) != TB_SIM_OK) return status;
    flag = CVodeSetLinearSolver(s->cvode, s->LS, s->A);
    flag |= c->vel ? CVodeSetLinSysFn(s->cvode, cv_linsys_cb) : CVodeSetJacFn(s->cvode, jac_cb);
  } else {
    /* Adams on a non-stiff problem: fixed-point iteration, no Jacobian. */
    s->NLS = SUNNonlinSol_FixedPoint(s->y, 0, s->ctx);
    if (!s->NLS) return tb_fail(sys, TB_SIM_ENOMEM, -1, -1, "SUNNonlinSol_FixedPoint failed (out of memory)");
    flag = CVodeSetNonlinearSolver(s->cvode, s->NLS);
  }
  if (flag)
    return tb_fail(sys, TB_SIM_EINTEGRATE, -1, -1, "CVODE linear/nonlinear solver set-up failed: %s", c->sundials_message);
  /* The terminators: the thermal model's heating jumps there (an abrupt
   * shadow), so the run stops at each and restarts from it. */
  c->nslack = slack_roots(sys) ? sys->nsegments : 0;
  c->nshadow = sys->has_env && sys->env.thermal && sys->env.shadow_width == 0 ? sys->nsegments : 0;
  if (c->nslack + c->nshadow) {
    c->roots_found = malloc((size_t)(c->nslack + c->nshadow) * sizeof *c->roots_found);
    if (!c->roots_found || CVodeRootInit(s->cvode, c->nslack + c->nshadow, slack_cb))
      return tb_fail(sys, TB_SIM_ENOMEM, -1, -1, "CVODE root finding set-up failed: %s", c->sundials_message);
  }
  c->mem = s->cvode;
  return TB_SIM_OK;
}

/* ---- failures ---- */

/* CVODE's and ARKODE's return flags share their values for what is used here. */
static const char *flag_name(tb_integrator integ, int flag)
{
  const bool ark = integ == TB_INTEGRATOR_ERK || integ == TB_INTEGRATOR_DIRK;
  switch (flag) {
  case CV_TOO_MUCH_WORK: return ark ? "ARK_TOO_MUCH_WORK" : "CV_TOO_MUCH_WORK";
  case CV_TOO_MUCH_ACC: return ark ? "ARK_TOO_MUCH_ACC" : "CV_TOO_MUCH_ACC";
  case CV_ERR_FAILURE: return ark ? "ARK_ERR_FAILURE" : "CV_ERR_FAILURE";
  case CV_CONV_FAILURE: return ark ? "ARK_CONV_FAILURE" : "CV_CONV_FAILURE";
  case CV_LINIT_FAIL: return ark ? "ARK_LINIT_FAIL" : "CV_LINIT_FAIL";
  case CV_LSETUP_FAIL: return ark ? "ARK_LSETUP_FAIL" : "CV_LSETUP_FAIL";
  case CV_LSOLVE_FAIL: return ark ? "ARK_LSOLVE_FAIL" : "CV_LSOLVE_FAIL";
  case CV_RHSFUNC_FAIL: return ark ? "ARK_RHSFUNC_FAIL" : "CV_RHSFUNC_FAIL";
  case CV_FIRST_RHSFUNC_ERR: return ark ? "ARK_FIRST_RHSFUNC_ERR" : "CV_FIRST_RHSFUNC_ERR";
  case CV_REPTD_RHSFUNC_ERR: return ark ? "ARK_REPTD_RHSFUNC_ERR" : "CV_REPTD_RHSFUNC_ERR";
  case CV_UNREC_RHSFUNC_ERR: return ark ? "ARK_UNREC_RHSFUNC_ERR" : "CV_UNREC_RHSFUNC_ERR";
  case CV_MEM_FAIL: return ark ? "ARK_MEM_FAIL" : "CV_MEM_FAIL";
  case CV_ILL_INPUT: return ark ? "ARK_ILL_INPUT" : "CV_ILL_INPUT";
  case CV_TOO_CLOSE: return ark ? "ARK_TOO_CLOSE" : "CV_TOO_CLOSE";
  case CV_VECTOROP_ERR: return ark ? "ARK_VECTOROP_ERR" : "CV_VECTOROP_ERR";
  }
  if (!ark && flag == CV_NLS_FAIL) return "CV_NLS_FAIL";
  return NULL;
}

/* The failure of an integration step at time t as a message: what failed,
 * the flag, and what to try. */
static int integration_failed(tb_system *sys, const tb_run_options *o, const tb_run_ctx *c, int flag, double t)
{
  const char *integ = tb_integrator_name(o->integrator);
  if (c->stopped)
    return tb_fail(sys, TB_SIM_ESTOPPED, -1, -1, "run stopped by the progress callback at t = %.6g s", c->t_reported);
  const char *name = flag_name(o->integrator, flag);
  char unknown[32];
  if (!name) {
    snprintf(unknown, sizeof unknown, "SUNDIALS flag %d", flag);
    name = unknown;
  }
  const double rtol = o->rtol;
  if (c->nonfinite) {
    /* The last evaluation met NaN or infinity: that is the cause, whichever
     * flag the integrator gave up with (a failed fixed-point iteration, the
     * repeated recoverable RHS error, ...). */
    if (c->nonfinite_t == 0.0)
      return tb_fail(sys, TB_SIM_EINTEGRATE, -1, -1,
                     "%s failed at t = %.6g s: the initial state or its derivative is not finite (NaN or infinity) "
                     "(%s): check the initial conditions",
                     integ, t, name);
    return tb_fail(sys, TB_SIM_EINTEGRATE, -1, -1,
                   "%s failed at t = %.6g s: the state became non-finite (NaN or infinity) near t = %.6g s and "
                   "smaller steps did not help (%s): the motion diverged; check the initial conditions, masses "
                   "and stiffness, or try a tighter rtol",
                   integ, t, c->nonfinite_t, name);
  }
  switch (flag) {
  case CV_TOO_MUCH_ACC:
    return tb_fail(sys, TB_SIM_EINTEGRATE, -1, -1,
                   "%s failed at t = %.6g s: more accuracy was requested than double precision can give (%s): "
                   "rtol %g is below the round-off of the state; use a larger rtol (1e-14 or above)",
                   integ, t, name, rtol);
  case CV_ERR_FAILURE:
    return tb_fail(sys, TB_SIM_EINTEGRATE, -1, -1,
                   "%s failed at t = %.6g s: the error test failed repeatedly with the step at its minimum (%s): "
                   "the solution changes faster than rtol %g allows; %s",
                   integ, t, name, rtol,
                   o->integrator == TB_INTEGRATOR_BDF ? "try a looser rtol or another integrator"
                                                      : "try a looser rtol, or bdf for a stiff or damped tether");
  case CV_CONV_FAILURE:
  case CV_NLS_FAIL:
    if (o->integrator == TB_INTEGRATOR_ADAMS)
      return tb_fail(sys, TB_SIM_EINTEGRATE, -1, -1,
                     "%s failed at t = %.6g s: the fixed-point iteration did not converge, even with the step at its "
                     "minimum (%s): the tether is too stiff for adams; use bdf",
                     integ, t, name);
    return tb_fail(sys, TB_SIM_EINTEGRATE, -1, -1,
                   "%s failed at t = %.6g s: the Newton iteration did not converge, even with the step at its minimum "
                   "(%s): the tether forces change too abruptly (segments going slack and taut?); try a looser rtol, "
                   "damping, or another integrator",
                   integ, t, name);
  case CV_LSETUP_FAIL:
  case CV_LSOLVE_FAIL:
    return tb_fail(sys, TB_SIM_EINTEGRATE, -1, -1,
                   "%s failed at t = %.6g s: the sparse linear solver (KLU) could not %s the Newton system (%s): the "
                   "Jacobian is singular or not finite (a diverging state, or stiffness beyond double precision?); "
                   "check the masses and EA, or try adams or erk",
                   integ, t, flag == CV_LSETUP_FAIL ? "factor" : "solve", name);
  case CV_TOO_MUCH_WORK:
    return tb_fail(sys, TB_SIM_EINTEGRATE, -1, -1,
                   "%s failed at t = %.6g s: too many steps before the next output time (%s): use a smaller dt_out "
                   "or a looser rtol",
                   integ, t, name);
  default:
    break;
  }
  return tb_fail(sys, TB_SIM_EINTEGRATE, -1, -1, "%s failed at t = %.6g s (%s)%s%s", integ, t, name,
                 c->sundials_message[0] ? ": " : "", c->sundials_message);
}

/* Integrates to tout. CVODE's root finding reports each slack/taut
 * transition (a kink: the tension's derivative jumps) and the integration
 * goes on: the error test already shortens the steps over a kink. A
 * restart at each transition, from the interpolated state or with the step
 * redone to it, was measured less accurate at the same rtol and the same
 * cost (run::slack_phases_converge_in_rtol, docs/simulator.md). The
 * one-step methods do not report them: ARKODE 6.4's root finding, restarted
 * where g is exactly zero (every piece of an unstretched start), reports
 * the same root at each step of ~2e-11 s. */
static int advance(tb_system *sys, const tb_run_options *o, tb_solver *s, tb_run_ctx *c, double tout)
{
  double t = tout;
  int flag;
  if (o->integrator == TB_INTEGRATOR_ERK) {
    /* Stop exactly at each output time: no interpolation error in the output. */
    ERKStepSetStopTime(s->erk, tout);
    flag = ERKStepEvolve(s->erk, tout, s->y, &t, ARK_NORMAL);
  } else if (o->integrator == TB_INTEGRATOR_DIRK) {
    ARKStepSetStopTime(s->ark, tout);
    flag = ARKStepEvolve(s->ark, tout, s->y, &t, ARK_NORMAL);
  } else {
    do {
      flag = CVode(s->cvode, tout, s->y, &t, CV_NORMAL);
      if (flag != CV_ROOT_RETURN) break;
      bool terminator = false;
      CVodeGetRootInfo(s->cvode, c->roots_found);
      for (int k = 0; k < c->nslack; k++) c->transitions += c->roots_found[k] != 0;
      for (int k = 0; k < c->nshadow; k++) terminator |= c->roots_found[c->nslack + k] != 0;
      if (terminator) {
        /* a restart at order 1 from the state there: no history across the jump */
        long v = 0;
        CVodeGetNumSteps(s->cvode, &v), c->steps0 += v;
        CVodeGetNumRhsEvals(s->cvode, &v), c->rhs0 += v;
        if (o->integrator == TB_INTEGRATOR_BDF && CVodeGetNumJacEvals(s->cvode, &v) == 0) c->jac0 += v;
        if (CVodeReInit(s->cvode, t, s->y)) return integration_failed(sys, o, c, CV_ILL_INPUT, t);
        c->restarts++;
      }
    } while (t < tout);
  }
  if (flag < 0) return integration_failed(sys, o, c, flag, t);
  c->t_at = tout;
  return TB_SIM_OK;
}

static void collect_stats(const tb_run_options *o, const tb_solver *s, const tb_run_ctx *c, tb_run_stats *st)
{
  long v = 0;
  if (o->integrator == TB_INTEGRATOR_ERK) {
    if (!s->erk) return;
    ERKStepGetNumSteps(s->erk, &st->steps);
    ERKStepGetNumRhsEvals(s->erk, &st->rhs_evals);
    st->jac_evals = 0;
    st->last_order = 6;
    st->steps += c->steps0, st->rhs_evals += c->rhs0;
    return;
  }
  if (o->integrator == TB_INTEGRATOR_DIRK) {
    long fe = 0;
    if (!s->ark) return;
    ARKStepGetNumSteps(s->ark, &st->steps);
    ARKStepGetNumRhsEvals(s->ark, &fe, &st->rhs_evals);
    if (ARKStepGetNumJacEvals(s->ark, &v) == 0) st->jac_evals = v;
    st->last_order = 5;
    st->steps += c->steps0, st->rhs_evals += c->rhs0, st->jac_evals += c->jac0;
    return;
  }
  if (!s->cvode) return;
  CVodeGetNumSteps(s->cvode, &st->steps);
  CVodeGetNumRhsEvals(s->cvode, &st->rhs_evals);
  CVodeGetLastOrder(s->cvode, &st->last_order);
  st->jac_evals = 0;
  if (o->integrator == TB_INTEGRATOR_BDF && CVodeGetNumJacEvals(s->cvode, &v) == 0) st->jac_evals = v;
  /* and the counts before the terminators' restarts and the bead passes' */
  st->steps += c->steps0, st->rhs_evals += c->rhs0, st->jac_evals += c->jac0;
}

/* CVODE interpolates the rows from steps past them: held at the next bead
 * pass, so that the state there is a step's, not an interpolant's. */
static void stop_at_pass(const tb_run_options *o, tb_solver *s, double t_pass)
{
  if ((o->integrator == TB_INTEGRATOR_BDF || o->integrator == TB_INTEGRATOR_ADAMS) && isfinite(t_pass))
    CVodeSetStopTime(s->cvode, t_pass);
}

/* A bead pass at t (tb_crawl_pass): integrated exactly to t, the state
 * changed there and a new integrator started from it, with the new
 * Jacobian pattern (no history across the jump). */
static int pass_bead(tb_system *sys, const tb_run_options *o, tb_solver *s, tb_run_ctx *c, double t)
{
  int status = TB_SIM_OK;
  if (t > c->t_at && (status = advance(sys, o, s, c, t)) != TB_SIM_OK) return status;
  double *y = malloc((size_t)c->n * sizeof *y);
  if (!y) return tb_fail(sys, TB_SIM_ENOMEM, -1, -1, "out of memory");
  memcpy(y, N_VGetArrayPointer(s->y), (size_t)c->n * sizeof *y);
  status = tb_crawl_pass(sys, t, y);
  if (status == TB_SIM_OK) {
    tb_run_stats st = {0};
    const long steps0 = c->steps0, rhs0 = c->rhs0, jac0 = c->jac0;
    c->steps0 = c->rhs0 = c->jac0 = 0;
    collect_stats(o, s, c, &st);
    c->steps0 = steps0 + st.steps, c->rhs0 = rhs0 + st.rhs_evals, c->jac0 = jac0 + st.jac_evals;
    solver_free(s);
    memset(s, 0, sizeof *s);
    free(c->roots_found);
    c->roots_found = NULL;
    c->vel = NULL;
    c->mem = NULL;
    status = solver_create(sys, o, s, c, t, y);
    c->passes++;
  }
  free(y);
  return status;
}

/* A row written, its CPU time added to the output's (tb_run_stats.output_seconds). */
static int timed_row(tb_system *sys, tb_output *out, double t, const double *y, double *seconds)
{
  const double t0 = cpu_seconds();
  const int status = tb_output_row(sys, out, t, y);
  *seconds += cpu_seconds() - t0;
  return status;
}

static const char *method_name(const tb_run_ctx *c, tb_integrator integrator)
{
  switch (integrator) {
  case TB_INTEGRATOR_BDF: return "BDF";
  case TB_INTEGRATOR_ADAMS: return "Adams-Moulton";
  case TB_INTEGRATOR_ERK: return "Verner 6(5)";
  case TB_INTEGRATOR_DIRK: return c->dirk_table == ARKODE_ESDIRK547L2SA_7_4_5 ? "ESDIRK5(4)7L[2]SA" : "ARK5(4)8L[2]SA";
  default: return "";
  }
}

int tb_system_run(tb_system *sys, const tb_run_options *options, const char *csv_path, tb_progress_fn progress,
                  void *user, tb_run_stats *stats)
{
  if (!sys) return TB_SIM_EINVAL;
  tb_clear_error(sys);
  if (stats) memset(stats, 0, sizeof *stats);
  int status = tb_check_run_options(sys, options);
  if (status != TB_SIM_OK) return status;
  if (!csv_path) return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "csv_path missing (NULL)");
  status = tb_system_prepare(sys);
  if (status != TB_SIM_OK) return status;
  tb_run_options resolved = *options;
  if (resolved.integrator == TB_INTEGRATOR_AUTO) resolved.integrator = tb_system_choose_integrator(sys, resolved.rtol, resolved.t_end, resolved.dt_out);
  const tb_run_options *o = &resolved;
  if (stats) stats->integrator = o->integrator;

  const long rows = tb_output_last_row(o);
  tb_output out;
  tb_solver s = {0};
  if ((status = tb_output_open(sys, &out, csv_path)) != TB_SIM_OK) return status;
  tb_run_ctx c = {.model = &sys->model,
                  .n = state_size(sys),
                  .integrator = o->integrator,
                  .progress = progress,
                  .user = user,
                  .t_end = (double)rows * o->dt_out,
                  .time_split = sys->time_split,
                  .dirk_table = dirk_table(sys)};
  if (stats) stats->method = method_name(&c, o->integrator);
  double output_s = 0;
  c.c0 = c.last_report = cpu_seconds();
  tb_segment *saved = NULL;
  status = tb_crawl_pass_begin(sys, &saved);
  if (status == TB_SIM_OK) status = solver_create(sys, o, &s, &c, 0.0, sys->y0);
  const double h0 = cpu_seconds();
  if (status == TB_SIM_OK) status = tb_output_header(sys, &out);
  output_s += cpu_seconds() - h0;
  if (status == TB_SIM_OK) status = timed_row(sys, &out, 0.0, sys->y0, &output_s);
  double t_pass = tb_crawl_next_pass(sys);
  if (status == TB_SIM_OK) stop_at_pass(o, &s, t_pass);
  for (long k = 1; k <= rows && status == TB_SIM_OK; k++) {
    const double tout = (double)k * o->dt_out;
    while (status == TB_SIM_OK && t_pass <= tout) {
      status = pass_bead(sys, o, &s, &c, t_pass);
      t_pass = tb_crawl_next_pass(sys);
      if (status == TB_SIM_OK) stop_at_pass(o, &s, t_pass);
    }
    if (status == TB_SIM_OK && tout > c.t_at) status = advance(sys, o, &s, &c, tout);
    if (status == TB_SIM_OK) status = timed_row(sys, &out, tout, N_VGetArrayPointer(s.y), &output_s);
    if (status == TB_SIM_OK && progress && !report(&c, tout))
      status = tb_fail(sys, TB_SIM_ESTOPPED, -1, -1, "run stopped by the progress callback at t = %.6g s", tout);
  }
  if (stats) {
    stats->cpu_seconds = cpu_seconds() - c.c0;
    stats->rhs_seconds = c.rhs_s;
    stats->jacobian_seconds = c.jac_s;
    stats->factor_seconds = c.factor_s;
    stats->solve_seconds = c.solve_s;
    stats->output_seconds = output_s;
    stats->slack_transitions = c.transitions;
    stats->bead_passes = c.passes;
    collect_stats(o, &s, &c, stats);
  }
  solver_free(&s);
  free(c.roots_found);
  tb_crawl_pass_end(sys, saved, c.passes > 0 || status != TB_SIM_OK);
  const int close_status = tb_output_close(sys, &out, status == TB_SIM_OK);
  return status != TB_SIM_OK ? status : close_status;
}

/* ---- the automatic choice ---- */

/* An upper estimate of the chain's fastest mode (rad/s): each segment as a
 * spring between its two bodies, doubled for the neighbours' share
 * (Gershgorin's bound on the stiffness over the mass). */
static double fastest_mode(const tb_system *sys)
{
  double w2 = 0;
  for (int k = 0; k < sys->nsegments; k++) {
    const tb_segment *g = &sys->segments[k];
    const double m0 = sys->bodies[g->lower].mass, m1 = sys->bodies[g->lower + 1].mass;
    const double inv = (isfinite(m0) ? 1 / m0 : 0) + (isfinite(m1) ? 1 / m1 : 0);
    w2 = fmax(w2, 2 * g->EA / g->length * inv);
  }
  return sqrt(w2);
}

/* dirk's table (docs/simulator.md, "The two dirk tables"): ARK5(4)8L[2]SA
 * unless tb_system_set_dirk_stages asks for the 7-stage ESDIRK5(4)7L[2]SA,
 * whose estimate is the more pessimistic (its error about rtol / 80 on the
 * work-precision chain, the 8-stage's rtol / 2): at a given rtol it was the
 * dearer on every built-in case tried (1.01 to 2.5 times the CPU), at a
 * given error it is the cheaper on quiet chains of few beads. */
static ARKODE_DIRKTableID dirk_table(const tb_system *sys)
{
  return sys->dirk_stages == 7 ? ARKODE_ESDIRK547L2SA_7_4_5 : ARKODE_ARK548L2SA_DIRK_8_4_5;
}

/* How loudly the start rings the longitudinal modes (m): each segment's
 * departure from its quasi-static length at t = 0 (an unstretched release,
 * a stretch, a longitudinal ring) and its ends' closing speed over its own
 * spring-mass frequency (an impulse along the line), summed end to end. A
 * rigid turn of the chain at any rate has no closing speed, and the tilted
 * start has the tilted attitude's quasi-static stretch, so a quiet start
 * gives 0 (a lateral ring: second order in its slopes). Negative: the
 * quasi-static lengths could not be found. */
static double start_ring(const tb_system *sys)
{
  const int nb = sys->nbodies, ns = sys->nsegments;
  const tb_model *m = &sys->model;
  double *qs = malloc((size_t)ns * sizeof *qs), *x = malloc((size_t)nb * sizeof *x);
  tb_segment *at0 = malloc((size_t)ns * sizeof *at0);
  int status = qs && x && at0 ? TB_SIM_OK : TB_SIM_ENOMEM;
  if (status == TB_SIM_OK) {
    /* the quasi-static lengths of the start's attitude, as prepare solves
     * them for every start but an unstretched one */
    tb_attitude a = sys->attitude;
    a.unstretched = 0;
    for (int k = 0; k < ns; k++) {
      at0[k] = sys->segments[k];
      at0[k].length = tb_segment_l0(&sys->segments[k], 0.0, NULL);
      at0[k].crawl = 0;
    }
    tb_equilibrium eq;
    status = tb_equilibrium_solve(nb, sys->bodies, ns, at0, &m->gravity, &sys->orbit, &a, qs, x, &eq);
  }
  double ring = -1;
  if (status == TB_SIM_OK) {
    ring = 0;
    for (int k = 0; k < ns; k++) {
      const int i = sys->segments[k].lower, j = i + 1;
      const double *p = sys->y0 + body_offset(i), *q = sys->y0 + body_offset(j);
      /* positions and velocities from the reference configuration's */
      const double d[3] = {q[0] - p[0] + m->eq_offset[j] - m->eq_offset[i], q[1] - p[1], q[2] - p[2]};
      const double v[3] = {q[3] - p[3], q[4] - p[4] + m->orbit_rate * (m->eq_offset[j] - m->eq_offset[i]), q[5] - p[5]};
      const double l = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      const double closing = (d[0] * v[0] + d[1] * v[1] + d[2] * v[2]) / l;
      const double mi = sys->bodies[i].mass, mj = sys->bodies[j].mass;
      const double inv = (isfinite(mi) ? 1 / mi : 0) + (isfinite(mj) ? 1 / mj : 0);
      const double w = sqrt(sys->segments[k].EA / at0[k].length * inv);
      ring += fabs(l - qs[k]) + fabs(closing) / w;
    }
  }
  free(qs);
  free(x);
  free(at0);
  return ring;
}

/* How loudly the crawl rings them (m): a law that steps its acceleration
 * at its start (MHT and MIMCL are dl = 0 before it, dl'' > 0 after; RE is
 * smooth through it) drives the crawler's longitudinal mode as a step of
 * force, which leaves it ringing at a0 / omega^2, omega that of the crawler
 * between the two crawling segments. */
static double crawl_ring(const tb_system *sys)
{
  double k = 0, a0 = 0;
  for (int q = 0; q < sys->nsegments; q++) {
    const tb_segment *g = &sys->segments[q];
    if (g->crawl != 1 && g->crawl != -1) continue;
    k += g->EA / tb_segment_l0(g, 0.0, NULL);
    tb_crawl_summary sum;
    if (g->law.kind != TB_CRAWL_RE && tb_crawl_summarize(&g->law, &sum) == TB_ANALYTIC_OK) a0 = fabs(sum.start_acceleration);
  }
  const int crawler = tb_system_crawler(sys);
  if (!(a0 > 0) || !(k > 0)) return 0;
  const double m = crawler >= 0 ? sys->bodies[crawler].mass : INFINITY;
  return isfinite(m) ? a0 * m / k : 0;
}

/* How loudly the Sun rings them (m): with the thermal model each terminator
 * crossing steps a segment's heating by up to absorptivity S d l (the Sun
 * across it), so its unstretched length's rate steps by l0 |expansion| times
 * that over its heat capacity; like a closing speed, such a step leaves its
 * spring-mass mode ringing at the rate over the mode's frequency. */
static double thermal_ring(const tb_system *sys)
{
  const tb_environment *e = &sys->env;
  if (!sys->has_env || !e->thermal) return 0;
  const double heating = e->absorptivity * e->solar_constant * e->tether_diameter /
                         (e->heat_capacity * e->tether_density * 0.25 * M_PI * e->tether_diameter * e->tether_diameter);
  double ring = 0;
  for (int k = 0; k < sys->nsegments; k++) {
    const tb_segment *g = &sys->segments[k];
    const double l0 = tb_segment_l0(g, 0.0, NULL);
    const double w = sqrt(g->EA / l0 * (sys->bodies[g->lower].inv_mass + sys->bodies[g->upper].inv_mass));
    if (w > 0) ring += l0 * fabs(e->expansion) * heating / w;
  }
  return isfinite(ring) ? ring : 0;
}

/* The fastest decay rate the damping adds (1/s): a Kelvin-Voigt segment's
 * damping over its mass, a damper's dashpot relaxing its spring (and, in
 * series, the tether's). */
static double damping_rate(const tb_system *sys)
{
  double rate = 0;
  for (int k = 0; k < sys->nsegments; k++) {
    const tb_segment *g = &sys->segments[k];
    const double l0 = tb_segment_l0(g, 0.0, NULL);
    if (g->damping > 0)
      rate = fmax(rate, g->damping / l0 * (sys->bodies[g->lower].inv_mass + sys->bodies[g->upper].inv_mass));
    if (g->damper_k > 0) rate = fmax(rate, (g->damper_k + (g->damper_series ? g->EA / l0 : 0)) / g->damper_c);
  }
  return rate;
}

/* The slowest decay rate of the segments' longitudinal two-body modes
 * (1/s), each on its own spring between its two bodies: a Kelvin-Voigt
 * segment's damping / (2 l0 m_r) (its slow root when overdamped), a
 * damper's from its cubic (tb_analytic.h);
 * 0 where a segment is undamped. */
static double slowest_decay(const tb_system *sys)
{
  double slowest = INFINITY;
  for (int k = 0; k < sys->nsegments; k++) {
    const tb_segment *g = &sys->segments[k];
    const double inv = sys->bodies[g->lower].inv_mass + sys->bodies[g->upper].inv_mass;
    if (!(inv > 0)) continue;
    const double l0 = tb_segment_l0(g, 0.0, NULL), stiffness = g->EA / l0;
    double decay = 0, omega;
    if (g->damper_k > 0) {
      const int status = g->damper_series ? tb_damper_series_mode(stiffness, g->damper_k, g->damper_c, 1 / inv, &decay, &omega)
                                          : tb_damper_mode(stiffness, g->damper_k, g->damper_c, 1 / inv, &decay, &omega);
      if (status != TB_ANALYTIC_OK) decay = 0;
    } else if (g->damping > 0) {
      /* sigma = c / (2 l0 m_r); overdamped, the slow root w0^2 / (sigma + sqrt(sigma^2 - w0^2)) */
      const double sigma = g->damping * inv / (2 * l0), w0 = sqrt(stiffness * inv);
      decay = sigma <= w0 ? sigma : w0 * w0 / (sigma + sqrt(sigma * sigma - w0 * w0));
    }
    slowest = fmin(slowest, decay);
  }
  return isfinite(slowest) ? slowest : 0;
}

/* The rule (docs/simulator.md, "Choosing the integrator"), from the
 * built-in cases and the TSS-like chain of bench/work_precision.py: a chain
 * of beads on undamped segments whose fastest mode is far quicker than the
 * output (more than 100 radians of it between rows: it is not the motion of
 * interest) is stiff with undamped modes on the imaginary axis, where BDF of
 * order 3 to 5 is not stable; the A-stable ESDIRK then takes the steps the
 * slow motion needs, down to rtol 1e-10. Otherwise, a start that rings the
 * undamped longitudinal modes at more than 100 times the offsets' absolute
 * tolerance makes every method follow the ringing: at order 5 a step may
 * then turn the mode by at most (1/100)^(1/6) = 0.46 rad, below BDF's bound
 * on the imaginary axis, so accuracy sets the steps, and Adams (orders up
 * to 12, fixed-point steps with no Jacobian or factorisation) takes fewer
 * and cheaper ones; so too where damped segments drain the ring, as long
 * as it stays loud for half the run or more and the damping decays no
 * faster than twice the fastest mode (there Adams' fixed-point iteration
 * would bind before the ring does). The ring may come
 * from the start, the crawl law or the Sun (the thermal strain stepped at
 * each terminator crossing). Everything else (a quiet start: the
 * quasi-static stretch, where BDF steps over the unexcited modes; tighter
 * rtol on a stiff chain) is cheapest or as cheap with BDF. */
tb_integrator tb_system_choose_integrator(tb_system *sys, double rtol, double t_end, double dt_out)
{
  if (!sys || tb_system_prepare(sys) != TB_SIM_OK) return TB_INTEGRATOR_BDF;
  bool damped = false;
  for (int k = 0; k < sys->nsegments; k++) damped |= sys->segments[k].damping > 0 || sys->segments[k].damper_k > 0;
  const bool stiff = fastest_mode(sys) * dt_out > 100;
  if (sys->nbodies > 3 && !damped && stiff && rtol >= 1e-10) return TB_INTEGRATOR_DIRK;
  /* Adams' fixed-point iteration converges while h times the fastest decay
   * rate stays below about 1; a loud ring already holds h omega_max below
   * 0.46, so damping slower than 2 omega_max costs Adams no steps. */
  if (damped && damping_rate(sys) >= 2 * fastest_mode(sys)) return TB_INTEGRATOR_BDF;
  const double ring = start_ring(sys) + crawl_ring(sys) + thermal_ring(sys), loud = 100 * in_plane_atol(sys, rtol);
  if (!(ring > loud)) return TB_INTEGRATOR_BDF;
  /* Damping drains the ring to the loud threshold in log(ring / loud) over
   * the slowest decay rate; the motion is quiet after that, where BDF's
   * steps are the longer, so adams only while the ring lasts for half the
   * run or more. */
  const double decay = slowest_decay(sys);
  return decay > 0 && log(ring / loud) / decay < 0.5 * t_end ? TB_INTEGRATOR_BDF : TB_INTEGRATOR_ADAMS;
}

/* ---- tests ---- */

int tb_system_velocity_solve(tb_system *sys, double t, const double *y, double gamma, const double *b, double *x)
{
  if (!sys) return TB_SIM_EINVAL;
  tb_clear_error(sys);
  int status = tb_system_prepare(sys);
  if (status != TB_SIM_OK) return status;
  if (!y || !b || !x) return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "velocity solve: y, b or x is NULL");
  if (state_size(sys) != 6 * sys->nbodies)
    return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "velocity solve: the system has dampers, temperatures or a CM feedback");
  const int n = state_size(sys);
  tb_run_ctx c = {.model = &sys->model, .n = n};
  tb_solver s = {0};
  if (SUNContext_Create(NULL, &s.ctx)) return tb_fail(sys, TB_SIM_ENOMEM, -1, -1, "out of memory");
  s.y = N_VNew_Serial(n, s.ctx);
  s.atol = N_VNew_Serial(n, s.ctx); /* the right-hand side b */
  N_Vector xv = N_VNew_Serial(n, s.ctx);
  if (s.y && s.atol && xv) s.LS = vel_solver_create(sys, s.ctx, &c, &s.A);
  status = s.LS ? TB_SIM_OK : tb_fail(sys, TB_SIM_ENOMEM, -1, -1, "out of memory");
  if (status == TB_SIM_OK) {
    memcpy(N_VGetArrayPointer(s.y), y, (size_t)n * sizeof *y);
    memcpy(N_VGetArrayPointer(s.atol), b, (size_t)n * sizeof *b);
    int jcur = 0;
    if (SUNLinSolInitialize(s.LS) || vs_linsys(&c, t, s.y, 0, &jcur, gamma) || SUNLinSolSetup(s.LS, s.A) ||
        SUNLinSolSolve(s.LS, s.A, xv, s.atol, 0.0))
      status = tb_fail(sys, TB_SIM_EINTEGRATE, -1, -1, "velocity solve: KLU failed");
    else
      memcpy(x, N_VGetArrayPointer(xv), (size_t)n * sizeof *x);
  }
  if (xv) N_VDestroy(xv);
  solver_free(&s);
  return status;
}
