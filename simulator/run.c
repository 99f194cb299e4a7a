/* Integration with SUNDIALS and the uniform CSV output. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <arkode/arkode_erkstep.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "system_impl.h"

#ifndef TB_VERSION
#define TB_VERSION "unknown"
#endif

/* ---- SUNDIALS callbacks ---- */

static int rhs_cb(sunrealtype t, N_Vector y, N_Vector ydot, void *user)
{
  tb_rhs_eval(user, t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  return 0;
}

static int jac_cb(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix J, void *user, N_Vector t1,
                  N_Vector t2, N_Vector t3)
{
  (void)fy, (void)t1, (void)t2, (void)t3;
  const tb_system *sys = user;
  const tb_pattern *p = &sys->pattern;
  /* CVODE may hand back a matrix it has modified; restore the fixed pattern. */
  sunindextype *cp = SUNSparseMatrix_IndexPointers(J), *ri = SUNSparseMatrix_IndexValues(J);
  const int n = state_size(sys);
  for (int c = 0; c <= n; c++) cp[c] = p->colptr[c];
  for (int q = 0; q < p->nnz; q++) ri[q] = p->rowind[q];
  tb_jacobian_fill(sys, t, N_VGetArrayPointer(y), SUNSparseMatrix_Data(J));
  return 0;
}

/* ---- output ---- */

typedef struct {
  FILE *f;
  char *tmp_path;
  const char *path;
} tb_output;

static int output_open(tb_system *sys, tb_output *out, const char *path)
{
  out->path = path;
  size_t n = strlen(path) + 16;
  out->tmp_path = malloc(n);
  if (!out->tmp_path) return tb_fail(sys, TB_SIM_ENOMEM, "out of memory");
  snprintf(out->tmp_path, n, "%s.tmpXXXXXX", path);
  int fd = mkstemp(out->tmp_path);
  if (fd < 0 || !(out->f = fdopen(fd, "w"))) {
    if (fd >= 0) close(fd);
    free(out->tmp_path);
    out->tmp_path = NULL;
    return tb_fail(sys, TB_SIM_EIO, "%s: cannot create the output file", path);
  }
  return TB_SIM_OK;
}

static int output_close(tb_system *sys, tb_output *out, bool keep)
{
  int status = TB_SIM_OK;
  if (!out->f) return status;
  bool ok = fflush(out->f) == 0 && !ferror(out->f) && fsync(fileno(out->f)) == 0;
  ok = fclose(out->f) == 0 && ok;
  out->f = NULL;
  if (keep && ok && rename(out->tmp_path, out->path) == 0) {
    /* written */
  } else {
    remove(out->tmp_path);
    if (keep) status = tb_fail(sys, TB_SIM_EIO, "%s: cannot write the output file", out->path);
  }
  free(out->tmp_path);
  out->tmp_path = NULL;
  return status;
}

static void write_header(const tb_system *sys, FILE *f)
{
  const tb_gravity_model *g = &sys->gravity;
  fprintf(f, "# tetherbench-csv: 1\n# case: %s\n# generator: tetherbench %s\n", sys->id, TB_VERSION);
  fprintf(f, "# mu: %.17g\n# Re: %.17g\n# J2: %.17g\n# J3: %.17g\n# J4: %.17g\n", g->mu, g->Re, g->J2,
          g->J3, g->J4);
  fprintf(f, "# orbit_rate: %.17g\n", sys->orbit_rate);
  for (int i = 0; i < sys->nbodies; i++)
    fprintf(f, "# body.%s.mass: %.17g\n", sys->bodies[i].name, sys->bodies[i].mass);
  fputs("t,cm.rx,cm.ry,cm.rz,cm.vx,cm.vy,cm.vz", f);
  static const char *q[6] = {"x", "y", "z", "vx", "vy", "vz"};
  for (int i = 0; i < sys->nbodies; i++)
    for (int j = 0; j < 6; j++) fprintf(f, ",%s.%s", sys->bodies[i].name, q[j]);
  for (int k = 0; k < sys->nsegments; k++)
    fprintf(f, ",%s.tension,%s.length", sys->segments[k].name, sys->segments[k].name);
  fputs(",line.theta,line.phi\n", f);
}

static double dot3(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

static void cross3(const double *a, const double *b, double *c)
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

static void normalise(double *a)
{
  double n = sqrt(dot3(a, a));
  for (int j = 0; j < 3; j++) a[j] /= n;
}

/* One output row: the CM from the offsets (no large numbers are subtracted),
 * then everything relative to it on the orbital-frame axes. */
static void write_row(const tb_system *sys, FILE *f, double t, const double *y)
{
  double dcm[3] = {0}, vcm[3] = {0}, W = 0, R[3], V[3];
  bool any_inf = false;
  const tb_turn tq = tb_turn_at(sys, t);
  tb_reference_point(sys, &tq, R, V);
  for (int i = 0; i < sys->nbodies; i++) any_inf |= sys->bodies[i].inv_mass == 0;
  for (int i = 0; i < sys->nbodies; i++) {
    double w = any_inf ? (sys->bodies[i].inv_mass == 0) : sys->bodies[i].mass, d[3], v[3];
    tb_body_offset(sys, &tq, y, i, d, v);
    for (int j = 0; j < 3; j++) {
      dcm[j] += w * d[j];
      vcm[j] += w * v[j];
    }
    W += w;
  }
  double Rcm[3], Vcm[3];
  for (int j = 0; j < 3; j++) {
    dcm[j] /= W;
    vcm[j] /= W;
    Rcm[j] = R[j] + dcm[j];
    Vcm[j] = V[j] + vcm[j];
  }
  double ex[3] = {Rcm[0], Rcm[1], Rcm[2]}, ez[3], ey[3];
  normalise(ex);
  cross3(Rcm, Vcm, ez);
  normalise(ez);
  cross3(ez, ex, ey);
  /* The CM on the planet's inertial axes: rotate the orbit frame of the
   * computation back by the inclination about the node line (x). */
  const double ci = cos(sys->orbit.inclination), si = sin(sys->orbit.inclination);
  const double Ri[3] = {Rcm[0], ci * Rcm[1] - si * Rcm[2], si * Rcm[1] + ci * Rcm[2]};
  const double Vi[3] = {Vcm[0], ci * Vcm[1] - si * Vcm[2], si * Vcm[1] + ci * Vcm[2]};
  fprintf(f, "%.17g", t);
  for (int j = 0; j < 3; j++) fprintf(f, ",%.17g", Ri[j]);
  for (int j = 0; j < 3; j++) fprintf(f, ",%.17g", Vi[j]);
  double first[3] = {0}, last[3] = {0};
  for (int i = 0; i < sys->nbodies; i++) {
    double d[3], v[3], rho[3], nu[3];
    tb_body_offset(sys, &tq, y, i, d, v);
    for (int j = 0; j < 3; j++) {
      rho[j] = d[j] - dcm[j];
      nu[j] = v[j] - vcm[j];
    }
    double p[3] = {dot3(rho, ex), dot3(rho, ey), dot3(rho, ez)};
    fprintf(f, ",%.17g,%.17g,%.17g,%.17g,%.17g,%.17g", p[0], p[1], p[2], dot3(nu, ex), dot3(nu, ey),
            dot3(nu, ez));
    if (i == 0) memcpy(first, p, sizeof p);
    if (i == sys->nbodies - 1) memcpy(last, p, sizeof p);
  }
  for (int k = 0; k < sys->nsegments; k++) {
    double r[3], w[3], u[3], l, T;
    const double stretch = tb_segment_vectors(sys, &tq, y, k, r, w);
    tb_segment_tension_rw(&sys->segments[k], r, w, stretch, u, &l, &T);
    fprintf(f, ",%.17g,%.17g", T, l);
  }
  double line[3] = {last[0] - first[0], last[1] - first[1], last[2] - first[2]};
  fprintf(f, ",%.17g,%.17g\n", atan2(line[1], line[0]), asin(line[2] / sqrt(dot3(line, line))));
}

/* ---- the run ---- */

typedef struct {
  SUNContext ctx;
  N_Vector y, atol;
  SUNMatrix A;
  SUNLinearSolver LS;
  SUNNonlinearSolver NLS;
  void *cvode, *erk;
} tb_solver;

static void solver_free(tb_solver *s)
{
  if (s->cvode) CVodeFree(&s->cvode);
  if (s->erk) ERKStepFree(&s->erk);
  if (s->LS) SUNLinSolFree(s->LS);
  if (s->NLS) SUNNonlinSolFree(s->NLS);
  if (s->A) SUNMatDestroy(s->A);
  if (s->y) N_VDestroy(s->y);
  if (s->atol) N_VDestroy(s->atol);
  if (s->ctx) SUNContext_Free(&s->ctx);
}

/* Absolute tolerances: rtol times the scale of the departure from the
 * reference configuration (tb_system_prepare) and the speed at which the
 * frame sweeps it. */
static void fill_atol(const tb_system *sys, double rtol, double *atol)
{
  /* Never below 64 ulps of the longest segment: tensions are formed from
   * segment vectors, and asking for less makes the steps chase round-off. */
  double longest = 0;
  for (int k = 0; k < sys->nsegments; k++) longest = fmax(longest, sys->eq_length[k]);
  const double L = fmax(rtol * sys->atol_length, 64 * DBL_EPSILON * longest) / rtol;
  const double vL = sys->frame_rate * L;
  for (int i = 0; i < sys->nbodies; i++)
    for (int j = 0; j < 3; j++) {
      atol[body_offset(i) + j] = rtol * L;
      atol[body_offset(i) + 3 + j] = rtol * vL;
    }
}

static int solver_create(tb_system *sys, const tb_run_options *o, tb_solver *s)
{
  const int n = state_size(sys);
  if (SUNContext_Create(NULL, &s->ctx)) return tb_fail(sys, TB_SIM_ENOMEM, "SUNDIALS context");
  s->y = N_VNew_Serial(n, s->ctx);
  s->atol = N_VNew_Serial(n, s->ctx);
  if (!s->y || !s->atol) return tb_fail(sys, TB_SIM_ENOMEM, "out of memory");
  memcpy(N_VGetArrayPointer(s->y), sys->y0, (size_t)n * sizeof(double));
  fill_atol(sys, o->rtol, N_VGetArrayPointer(s->atol));
  int flag;
  if (o->integrator == TB_INTEGRATOR_ERK) {
    s->erk = ERKStepCreate(rhs_cb, 0.0, s->y, s->ctx);
    if (!s->erk) return tb_fail(sys, TB_SIM_ENOMEM, "ERKStepCreate failed");
    flag = ERKStepSetUserData(s->erk, sys);
    flag |= ERKStepSVtolerances(s->erk, o->rtol, s->atol);
    flag |= ERKStepSetTableNum(s->erk, ARKODE_VERNER_8_5_6);
    flag |= ERKStepSetMaxNumSteps(s->erk, -1);
    if (flag) return tb_fail(sys, TB_SIM_EINTEGRATE, "ARKODE set-up failed");
    return TB_SIM_OK;
  }
  s->cvode = CVodeCreate(o->integrator == TB_INTEGRATOR_BDF ? CV_BDF : CV_ADAMS, s->ctx);
  if (!s->cvode) return tb_fail(sys, TB_SIM_ENOMEM, "CVodeCreate failed");
  flag = CVodeInit(s->cvode, rhs_cb, 0.0, s->y);
  flag |= CVodeSetUserData(s->cvode, sys);
  flag |= CVodeSVtolerances(s->cvode, o->rtol, s->atol);
  flag |= CVodeSetMaxNumSteps(s->cvode, -1);
  if (flag) return tb_fail(sys, TB_SIM_EINTEGRATE, "CVODE set-up failed");
  if (o->integrator == TB_INTEGRATOR_BDF) {
    s->A = SUNSparseMatrix(n, n, sys->pattern.nnz, CSC_MAT, s->ctx);
    if (!s->A) return tb_fail(sys, TB_SIM_ENOMEM, "out of memory");
    s->LS = SUNLinSol_KLU(s->y, s->A, s->ctx);
    if (!s->LS) return tb_fail(sys, TB_SIM_ENOMEM, "SUNLinSol_KLU failed");
    flag = CVodeSetLinearSolver(s->cvode, s->LS, s->A);
    flag |= CVodeSetJacFn(s->cvode, jac_cb);
  } else {
    /* Adams on a non-stiff problem: fixed-point iteration, no Jacobian. */
    s->NLS = SUNNonlinSol_FixedPoint(s->y, 0, s->ctx);
    if (!s->NLS) return tb_fail(sys, TB_SIM_ENOMEM, "SUNNonlinSol_FixedPoint failed");
    flag = CVodeSetNonlinearSolver(s->cvode, s->NLS);
  }
  if (flag) return tb_fail(sys, TB_SIM_EINTEGRATE, "CVODE linear/nonlinear solver set-up failed");
  return TB_SIM_OK;
}

static int advance(tb_system *sys, const tb_run_options *o, tb_solver *s, double tout)
{
  double t;
  int flag;
  if (o->integrator == TB_INTEGRATOR_ERK) {
    /* Stop exactly at each output time: no interpolation error in the output. */
    ERKStepSetStopTime(s->erk, tout);
    flag = ERKStepEvolve(s->erk, tout, s->y, &t, ARK_NORMAL);
  } else {
    flag = CVode(s->cvode, tout, s->y, &t, CV_NORMAL);
  }
  if (flag < 0)
    return tb_fail(sys, TB_SIM_EINTEGRATE, "%s failed at t = %.6g s (SUNDIALS flag %d)",
                   tb_integrator_name(o->integrator), t, flag);
  return TB_SIM_OK;
}

static void collect_stats(const tb_run_options *o, const tb_solver *s, tb_run_stats *st)
{
  long v = 0;
  if (o->integrator == TB_INTEGRATOR_ERK) {
    ERKStepGetNumSteps(s->erk, &st->steps);
    ERKStepGetNumRhsEvals(s->erk, &st->rhs_evals);
    st->jac_evals = 0;
    return;
  }
  CVodeGetNumSteps(s->cvode, &st->steps);
  CVodeGetNumRhsEvals(s->cvode, &st->rhs_evals);
  st->jac_evals = 0;
  if (o->integrator == TB_INTEGRATOR_BDF && CVodeGetNumJacEvals(s->cvode, &v) == 0) st->jac_evals = v;
}

int tb_system_run(tb_system *sys, const tb_run_options *o, const char *csv_path, tb_progress_fn progress,
                  void *user, tb_run_stats *stats)
{
  if (!(o->rtol > 0 && o->rtol < 1)) return tb_fail(sys, TB_SIM_EINVAL, "rtol must be in (0, 1)");
  if (!(o->t_end > 0) || !isfinite(o->t_end)) return tb_fail(sys, TB_SIM_EINVAL, "t_end must be positive");
  if (!(o->dt_out > 0) || !(o->dt_out <= o->t_end))
    return tb_fail(sys, TB_SIM_EINVAL, "dt_out must be positive and at most t_end");
  if (tb_integrator_name(o->integrator)[0] == 'u') return tb_fail(sys, TB_SIM_EINVAL, "unknown integrator");
  int status = tb_system_prepare(sys);
  if (status != TB_SIM_OK) return status;

  tb_output out = {0};
  tb_solver s = {0};
  if ((status = output_open(sys, &out, csv_path)) != TB_SIM_OK) return status;
  clock_t c0 = clock();
  status = solver_create(sys, o, &s);
  if (status == TB_SIM_OK) {
    write_header(sys, out.f);
    write_row(sys, out.f, 0.0, sys->y0);
    /* Output times k dt_out; rounding of t_end / dt_out tolerated to 1e-9. */
    const long rows = (long)floor(o->t_end / o->dt_out * (1 + 1e-12) + 1e-9);
    for (long k = 1; k <= rows && status == TB_SIM_OK; k++) {
      const double tout = (double)k * o->dt_out;
      status = advance(sys, o, &s, tout);
      if (status == TB_SIM_OK) write_row(sys, out.f, tout, N_VGetArrayPointer(s.y));
      if (status == TB_SIM_OK && progress && progress(tout, rows * o->dt_out, user))
        status = tb_fail(sys, TB_SIM_EINTEGRATE, "stopped at t = %.6g s", tout);
    }
  }
  if (stats) {
    memset(stats, 0, sizeof *stats);
    stats->cpu_seconds = (double)(clock() - c0) / CLOCKS_PER_SEC;
    if (status == TB_SIM_OK) collect_stats(o, &s, stats);
  }
  solver_free(&s);
  int close_status = output_close(sys, &out, status == TB_SIM_OK);
  return status != TB_SIM_OK ? status : close_status;
}
