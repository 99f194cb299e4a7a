/*
 * crawl_pass.c - a crawler passing the beads of massive tethers
 * (docs/elevator-scenarios.md, "Passing beads").
 *
 * The beads stay at their material coordinates and only the pieces next to
 * the crawler crawl, so the shortening piece's unstretched length l0 falls
 * towards zero as the crawler nears a bead, and its stiffness EA/l0 grows
 * without bound. At l0 = gap (tb_system_set_crawl_pass_gap) the bead changes
 * side: the crawler c and the bead b exchange places on the line between
 * them about their common centre of mass (r = d_b - d_c turns to -r), their
 * common velocity kept, and the three pieces around them are rewired:
 *
 *   before   a -L- c -S- b -N- e     L lengthens, S shortens (l0 = gap)
 *   after    a -L- b -S- c -N- e     L fixed, S lengthens from gap, N shortens
 *
 * with the unstretched lengths moved so that each tether keeps its material:
 * L keeps l0_L - gap, N gains gap. S's length and its rate are set to carry
 * L's strain and strain rate, those of the side the bead joins, as on the
 * continuous tether. Conserved exactly: every mass, the linear momentum and
 * the centre of mass (the pair's common velocity and centre kept), and each
 * tether's unstretched length. The bead's material coordinate moves by
 * 2 gap, the pair's separation by gap (T_L - T_S)/EA, their relative speed
 * along the line by the crawl speed times the strain difference, and L's and
 * N's stretch by about gap times the strain: the scheme's error, first order
 * in gap (tests/simulator/test_elevator.c measures it).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "system_impl.h"
#include "tb_simulator_internal.h"

static int role_segment(const tb_system *sys, int role)
{
  for (int k = 0; k < sys->nsegments; k++)
    if (sys->segments[k].crawl == role) return k;
  return -1;
}

static int other_end(const tb_segment *s, int body) { return s->lower == body ? s->upper : s->lower; }

/* The segment other than k that ends at body, or -1. */
static int other_segment(const tb_system *sys, int body, int k)
{
  for (int q = 0; q < sys->nsegments; q++)
    if (q != k && (sys->segments[q].lower == body || sys->segments[q].upper == body)) return q;
  return -1;
}

static double law_dl(const tb_segment *s, double t)
{
  double dl = 0, v = 0;
  tb_crawl_eval(&s->law, t - s->crawl_start, &dl, &v, NULL);
  return dl;
}

double tb_crawl_next_pass(const tb_system *sys)
{
  const int S = role_segment(sys, -1);
  if (S < 0) return INFINITY;
  const tb_segment *s = &sys->segments[S];
  /* l0_S = length - dl(t - start) reaches the gap where dl = length - gap */
  const double level = s->length - sys->pass_gap;
  if (!(level < s->law.distance)) return INFINITY;
  if (!(level > 0)) return s->crawl_start; /* shorter than the gap when the crawl starts */
  double t;
  if (tb_crawl_time_at(&s->law, level, &t) != TB_ANALYTIC_OK) return INFINITY;
  return s->crawl_start + t;
}

int tb_crawl_pass(tb_system *sys, double t, double *y)
{
  tb_model *m = &sys->model;
  const int L = role_segment(sys, 1), S = role_segment(sys, -1);
  tb_segment *ss = &sys->segments[S];
  if (L < 0)
    return tb_fail(sys, TB_SIM_EINVAL, -1, S, "crawl: at t = %.10g s '%s' is used up to the pass gap", t, ss->name);
  tb_segment *sl = &sys->segments[L];
  const int c = sl->upper == ss->lower || sl->upper == ss->upper ? sl->upper : sl->lower;
  const int b = other_end(ss, c), N = other_segment(sys, b, S);
  if (!(sys->pass_gap > 0))
    return tb_fail(sys, TB_SIM_EINVAL, b, S,
                   "crawl: at t = %.10g s the crawler meets '%s', a bead of '%s': a crawl passes beads only with a "
                   "pass gap (tb_system_set_crawl_pass_gap)",
                   t, sys->bodies[b].name, ss->span_name ? ss->span_name : ss->name);
  if (!sl->span_name || !ss->span_name || N < 0 || N < ss->span_first || N > ss->span_last)
    return tb_fail(sys, TB_SIM_EINVAL, b, S, "crawl: at t = %.10g s the crawler reaches '%s', the end of '%s'", t,
                   sys->bodies[b].name, ss->span_name ? ss->span_name : ss->name);
  tb_segment *sn = &sys->segments[N];
  if (sl->damper >= 0 || ss->damper >= 0 || sn->damper >= 0)
    return tb_fail(sys, TB_SIM_EINVAL, b, S, "crawl: passing a bead of a tether with a damper is not modelled");
  if (!(sys->bodies[b].inv_mass > 0) || !(sys->bodies[c].inv_mass > 0))
    return tb_fail(sys, TB_SIM_EINVAL, b, S, "crawl: the crawler and the bead it passes need finite masses");

  /* The exchange about the pair's centre of mass, velocities kept. */
  const tb_turn q = tb_turn_at(m, t);
  double dc[3], vc[3], db[3], vb[3];
  tb_body_offset(m, &q, y, c, dc, vc);
  tb_body_offset(m, &q, y, b, db, vb);
  const double mc = sys->bodies[c].mass, mb = sys->bodies[b].mass, M = mc + mb;
  const double r[3] = {db[0] - dc[0], db[1] - dc[1], db[2] - dc[2]};
  const double lS = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  /* S's new length: the elastic tension of L, the side the bead joins
   * (stretch EA_L/EA_S l0_S/l0_L times L's), so that the bead starts
   * balanced between its new neighbours as on the continuous tether; kept at
   * S's own, the bead would start with the difference of the two tethers'
   * tensions unbalanced (the crawler's weight in the gravity gradient, 19 N
   * on the elevator) and ring S at that amplitude for any gap. */
  double rs[3], ws[3], rl[3], wl[3], rate;
  const double dl = law_dl(ss, t), gap = ss->length + ss->crawl_factor * dl;
  const double l0_L = tb_segment_l0(sl, t, &rate);
  const double stretch_S = tb_segment_vectors(m, &q, y, S, rs, ws), stretch_L = tb_segment_vectors(m, &q, y, L, rl, wl);
  const double lnew = lS - stretch_S + sl->EA / ss->EA * gap / l0_L * stretch_L;
  /* and its length rate L's strain rate e' = (l' l0 - l l0')/l0^2 at S's
   * l0 = gap, l0' = the crawl's rate (a mismatch of the crawl speed times
   * the strain difference would ring it too): the pair's relative velocity
   * along the line set to that, their common velocity kept */
  const double lL = sqrt(rl[0] * rl[0] + rl[1] * rl[1] + rl[2] * rl[2]);
  const double eL_rate = ((rl[0] * wl[0] + rl[1] * wl[1] + rl[2] * wl[2]) / lL * l0_L - lL * rate) / (l0_L * l0_L);
  const double lnew_rate = eL_rate * gap + lnew * rate / gap;
  double X[3], V[3], e[3], u[3];
  for (int j = 0; j < 3; j++) e[j] = -r[j] / lS, u[j] = vb[j] - vc[j]; /* e: the new line, c to b */
  const double along = e[0] * u[0] + e[1] * u[1] + e[2] * u[2];
  for (int j = 0; j < 3; j++) {
    X[j] = (mc * dc[j] + mb * db[j]) / M, V[j] = (mc * vc[j] + mb * vb[j]) / M;
    const double rn = e[j] * lnew, un = u[j] + (lnew_rate - along) * e[j];
    dc[j] = X[j] - mb / M * rn, db[j] = X[j] + mc / M * rn;
    vc[j] = V[j] - mb / M * un, vb[j] = V[j] + mc / M * un;
  }
  /* The bead's reference offset moves to its new side of the crawler, so
   * that its departure stays as small as the crawler's and S's vector is
   * formed from small quantities (tb_segment_vectors). */
  const double side = m->eq_offset[b] > m->eq_offset[c] ? 1.0 : -1.0;
  m->eq_offset[b] = m->eq_offset[c] - side * lnew;
  const int moved[2] = {c, b};
  const double *dn[2] = {dc, db}, *vn[2] = {vc, vb};
  for (int h = 0; h < 2; h++) {
    const double x = m->eq_offset[moved[h]];
    double *qy = y + body_offset(moved[h]);
    qy[0] = dn[h][0] - x * q.c, qy[1] = dn[h][1] - x * q.s, qy[2] = dn[h][2];
    qy[3] = vn[h][0] + q.n * x * q.s, qy[4] = vn[h][1] - q.n * x * q.c, qy[5] = vn[h][2];
  }

  /* The pieces rewired, each tether's material kept. */
  if (sl->lower == c) sl->lower = b;
  else sl->upper = b;
  const int lo = ss->lower;
  ss->lower = ss->upper, ss->upper = lo;
  if (sn->lower == b) sn->lower = c;
  else sn->upper = c;
  sn->law = ss->law, sn->crawl_start = ss->crawl_start;
  sl->crawl = 0, sl->crawl_factor = 0, sl->length = l0_L - gap;
  ss->crawl = 1, ss->crawl_factor = 1, ss->length = gap - dl;
  sn->crawl = -1, sn->crawl_factor = -1, sn->length = sn->length + gap + dl;
  /* the tethers' spans: S joins L's, and leaves its own to N */
  char *nl = sl->span_name, *ns = ss->span_name;
  const int f1 = sl->span_first, l1 = sl->span_last, f2 = ss->span_first, l2 = ss->span_last;
  sl->span_name = NULL;
  ss->span_name = nl, ss->span_first = f1 < S ? f1 : S, ss->span_last = l1 > S ? l1 : S;
  sn->span_name = ns, sn->span_first = S == f2 ? f2 + 1 : f2, sn->span_last = S == l2 ? l2 - 1 : l2;
  const int rewired[3] = {L, S, N};
  for (int h = 0; h < 3; h++) {
    const tb_segment *g = &sys->segments[rewired[h]];
    m->eq_length[rewired[h]] = m->eq_offset[g->upper] - m->eq_offset[g->lower];
  }
  /* the Jacobian's pattern follows the new neighbours */
  tb_pattern_free(&m->pattern);
  memset(&m->pattern, 0, sizeof m->pattern);
  if (tb_pattern_build(&m->pattern, sys->nbodies, sys->nsegments, sys->segments) != TB_SIM_OK)
    return tb_fail(sys, TB_SIM_ENOMEM, -1, -1, "out of memory");
  return TB_SIM_OK;
}

int tb_crawl_pass_begin(tb_system *sys, tb_segment **saved)
{
  *saved = NULL;
  if (tb_crawl_next_pass(sys) == INFINITY) return TB_SIM_OK;
  *saved = malloc((size_t)sys->nsegments * sizeof **saved);
  if (!*saved) return tb_fail(sys, TB_SIM_ENOMEM, -1, -1, "out of memory");
  memcpy(*saved, sys->segments, (size_t)sys->nsegments * sizeof **saved);
  return TB_SIM_OK;
}

void tb_crawl_pass_end(tb_system *sys, tb_segment *saved, bool passed)
{
  if (!saved) return;
  /* the builder's segments back (the span names are the same strings,
   * moved between pieces); the prepared model is redone by the next use */
  memcpy(sys->segments, saved, (size_t)sys->nsegments * sizeof *saved);
  free(saved);
  if (passed) tb_unprepare(sys);
}

/* ---- for the unit tests (tb_simulator_internal.h) ---- */

int tb_system_crawl_pass(tb_system *sys, double t, double *y)
{
  if (!sys) return TB_SIM_EINVAL;
  int status = tb_system_prepare(sys);
  if (status != TB_SIM_OK) return status;
  if (!y) return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "crawl pass: y is NULL");
  if (role_segment(sys, -1) < 0) return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "crawl pass: no crawl");
  return tb_crawl_pass(sys, t, y);
}

int tb_system_body_offset(tb_system *sys, double t, const double *y, int body, double d[3], double v[3])
{
  if (!sys) return TB_SIM_EINVAL;
  int status = tb_system_prepare(sys);
  if (status != TB_SIM_OK) return status;
  if (!y || body < 0 || body >= sys->nbodies) return tb_fail(sys, TB_SIM_EINVAL, body, -1, "body offset: no such body");
  const tb_turn q = tb_turn_at(&sys->model, t);
  tb_body_offset(&sys->model, &q, y, body, d, v);
  return TB_SIM_OK;
}

int tb_system_segment_state(tb_system *sys, double t, const double *y, int k, double *l0, double *stretch,
                            int *lower, int *upper)
{
  if (!sys) return TB_SIM_EINVAL;
  int status = tb_system_prepare(sys);
  if (status != TB_SIM_OK) return status;
  if (!y || k < 0 || k >= sys->nsegments) return tb_fail(sys, TB_SIM_EINVAL, -1, k, "segment state: no such segment");
  const tb_turn q = tb_turn_at(&sys->model, t);
  double r[3], w[3];
  *stretch = tb_segment_vectors(&sys->model, &q, y, k, r, w);
  *l0 = tb_segment_l0(&sys->segments[k], t, NULL);
  *lower = sys->segments[k].lower;
  *upper = sys->segments[k].upper;
  return TB_SIM_OK;
}
