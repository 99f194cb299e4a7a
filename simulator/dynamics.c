/*
 * State equations and their analytic sparse Jacobian.
 *
 * Reference: the point R_ref(t) = R (cos nt, sin nt, 0) of the circle the
 * relative equilibrium turns on, and the reference configuration
 * c_i(t) = Q(t) (x_i, 0, 0) of every body about it (Q the rotation by nt
 * about z). The state is each body's departure delta_i from c_i(t) and its
 * rate, so that an oscillation of 1 mm on a 20 km tether is integrated to
 * the relative accuracy asked for, not to that of 20 km. With d = c + delta
 * the offset from R_ref,
 *   delta'' = [g(R_ref + d) - g(R_ref)] + [g(R_ref) + n^2 R_ref] + n^2 c + F/m,
 * each bracket formed without cancelling large terms (see gravity.c and
 * reference_accel below). F are the tether forces. The Jacobian is
 * block-sparse (3x3 blocks): each body couples to its chain neighbours
 * only, so its cost grows linearly with the number of bodies.
 *
 * Depends on model.c only; returns status codes and writes no message
 * (system_impl.h: the layers).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "system_impl.h"

static inline int blk_d(int i) { return 2 * i; }
static inline int blk_v(int i) { return 2 * i + 1; }

/*
 * g(R_ref) + n^2 R_ref, the pull that the circle's own curvature does not
 * balance: zero for the point mass up to n2_excess (the O((L/R)^2) difference
 * of the equilibrium's rate), plus what the zonal terms add away from the
 * start point (with an inclined orbit).
 */
static void reference_accel(const tb_model *m, const double R[3], double a[3])
{
  double az[3] = {0, 0, 0};
  if (tb_gravity_has_zonal(&m->gravity)) {
    double full[3], r3 = pow(m->radius, 3);
    tb_gravity_acceleration(&m->gravity, R, full);
    /* full - point mass = the zonal part, exactly as the model sums it. */
    for (int j = 0; j < 3; j++) az[j] = full[j] + m->gravity.mu / r3 * R[j];
  }
  /* g0/R R_ref with g0 = mu/R^2 - node_zonal cancels the point mass exactly. */
  const double k = m->n2_excess - m->node_zonal / m->radius;
  for (int j = 0; j < 3; j++) a[j] = az[j] + k * R[j];
}

/* ---- the environment (docs/environment.md) ---- */

void tb_env_sun(const tb_model *m, double t, double sun[3], double *flux)
{
  double u[3], au;
  tb_sun_position(m->env->epoch_jd + t / 86400.0, u, &au, NULL);
  const double *M = m->eq_to_comp;
  for (int j = 0; j < 3; j++) sun[j] = M[3 * j] * u[0] + M[3 * j + 1] * u[1] + M[3 * j + 2] * u[2];
  *flux = m->env->solar_constant / (au * au);
}

/* The air's velocity relative to a point at r moving at v: v - w p x r. */
static void relative_air(const tb_model *m, const double r[3], const double v[3], double out[3])
{
  const double w = m->env->earth_rate, *p = m->gravity.pole;
  out[0] = v[0] - w * (p[1] * r[2] - p[2] * r[1]);
  out[1] = v[1] - w * (p[2] * r[0] - p[0] * r[2]);
  out[2] = v[2] - w * (p[0] * r[1] - p[1] * r[0]);
}

static double density_at(const tb_model *m, double t, const double r[3])
{
  const tb_environment *e = m->env;
  const double h = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]) - m->gravity.Re;
  if (!e->harris_priester) return tb_exponential_density(h, e->density, e->altitude, e->scale_height);
  /* the bulge follows the Sun: r on the equatorial axes (the transpose of eq_to_comp) */
  double u[3], au, rd[2];
  tb_sun_position(e->epoch_jd + t / 86400.0, u, &au, rd);
  const double *M = m->eq_to_comp;
  const double re[3] = {M[0] * r[0] + M[3] * r[1] + M[6] * r[2], M[1] * r[0] + M[4] * r[1] + M[7] * r[2],
                        M[2] * r[0] + M[5] * r[1] + M[8] * r[2]};
  return tb_harris_priester_density(h, re, rd[0], rd[1], e->hp_exponent);
}

void tb_env_body_drag(const tb_model *m, const tb_turn *q, const double *y, int i, double F[3])
{
  F[0] = F[1] = F[2] = 0;
  const double cda = m->bodies[i].cd_area;
  if (!m->env || !m->env->drag || cda == 0) return;
  double R[3], V[3], d[3], v[3], r[3], vi[3], vr[3];
  tb_reference_point(m, q, R, V);
  tb_body_offset(m, q, y, i, d, v);
  for (int j = 0; j < 3; j++) r[j] = R[j] + d[j], vi[j] = V[j] + v[j];
  relative_air(m, r, vi, vr);
  const double k = -0.5 * density_at(m, q->t, r) * cda * sqrt(vr[0] * vr[0] + vr[1] * vr[1] + vr[2] * vr[2]);
  for (int j = 0; j < 3; j++) F[j] = k * vr[j];
}

/* Segment k's midpoint (position, inertial velocity), unit vector and length. */
static void segment_midpoint(const tb_model *m, const tb_turn *q, const double *y, int k, double rm[3],
                             double vm[3], double u[3], double *l)
{
  const tb_segment *sg = &m->segments[k];
  double R[3], V[3], da[3], va[3], db[3], vb[3];
  tb_reference_point(m, q, R, V);
  tb_body_offset(m, q, y, sg->lower, da, va);
  tb_body_offset(m, q, y, sg->upper, db, vb);
  tb_segment_state st;
  tb_segment_eval(m, q, y, k, &st);
  *l = st.l;
  for (int j = 0; j < 3; j++) {
    rm[j] = R[j] + 0.5 * (da[j] + db[j]);
    vm[j] = V[j] + 0.5 * (va[j] + vb[j]);
    u[j] = st.u[j];
  }
}

void tb_env_segment_drag(const tb_model *m, const tb_turn *q, const double *y, int k, double F[3])
{
  F[0] = F[1] = F[2] = 0;
  const tb_environment *e = m->env;
  if (!e || !e->drag || e->tether_cd == 0) return;
  double rm[3], vm[3], u[3], l, vr[3];
  segment_midpoint(m, q, y, k, rm, vm, u, &l);
  relative_air(m, rm, vm, vr);
  const double along = vr[0] * u[0] + vr[1] * u[1] + vr[2] * u[2];
  double vn[3];
  for (int j = 0; j < 3; j++) vn[j] = vr[j] - along * u[j];
  const double c = -0.5 * density_at(m, q->t, rm) * e->tether_cd * e->tether_diameter * l *
                   sqrt(vn[0] * vn[0] + vn[1] * vn[1] + vn[2] * vn[2]);
  for (int j = 0; j < 3; j++) F[j] = c * vn[j];
}

/* Segment k's heat balance: T' (K/s) at (t, y), the Sun's direction and flux given. */
static double segment_heating(const tb_model *m, const tb_turn *q, const double *y, int k, const double sun[3],
                              double flux)
{
  const tb_environment *e = m->env;
  const tb_segment *sg = &m->segments[k];
  double rm[3], vm[3], u[3], l;
  segment_midpoint(m, q, y, k, rm, vm, u, &l);
  const double lit = tb_cylindrical_shadow(rm, sun, m->gravity.Re, e->shadow_width);
  const double us = u[0] * sun[0] + u[1] * sun[1] + u[2] * sun[2];
  const double rn = sqrt(rm[0] * rm[0] + rm[1] * rm[1] + rm[2] * rm[2]);
  const double f = m->gravity.Re * m->gravity.Re / (rn * rn);
  const double zenith = (rm[0] * sun[0] + rm[1] * sun[1] + rm[2] * sun[2]) / rn;
  const double dl = e->tether_diameter * l, T = y[sg->thermal], T2 = T * T;
  /* the Sun on the projected area d l sin(angle), the Earth's infrared and
   * albedo on d l (docs/environment.md), emission from the whole surface */
  const double in = e->absorptivity * flux * dl * (sqrt(fmax(0.0, 1.0 - us * us)) + e->albedo * f * fmax(0.0, zenith)) * lit +
                    e->emissivity * e->earth_ir * f * dl;
  const double out = e->emissivity * TB_STEFAN_BOLTZMANN * M_PI * dl * T2 * T2;
  const double C = e->heat_capacity * e->tether_density * 0.25 * M_PI * e->tether_diameter * e->tether_diameter *
                   tb_segment_l0(sg, q->t, NULL);
  return (in - out) / C;
}

void tb_shadow_functions(const tb_model *m, double t, const double *y, double *g)
{
  const tb_turn q = tb_turn_at(m, t);
  double sun[3], flux;
  tb_env_sun(m, t, sun, &flux);
  for (int k = 0; k < m->nsegments; k++) {
    double rm[3], vm[3], u[3], l;
    segment_midpoint(m, &q, y, k, rm, vm, u, &l);
    const double along = rm[0] * sun[0] + rm[1] * sun[1] + rm[2] * sun[2];
    const double r2 = rm[0] * rm[0] + rm[1] * rm[1] + rm[2] * rm[2];
    g[k] = along < 0 ? sqrt(fmax(r2 - along * along, 0.0)) - m->gravity.Re : sqrt(r2) - m->gravity.Re + along;
  }
}

/* The environment's part of the state equations: drag accelerations, the
 * temperatures' rates. */
static void environment_rhs(const tb_model *m, const tb_turn *q, const double *y, double *ydot)
{
  const tb_environment *e = m->env;
  if (e->drag) {
    double F[3];
    for (int i = 0; i < m->nbodies; i++) {
      tb_env_body_drag(m, q, y, i, F);
      double *a = ydot + body_offset(i) + 3;
      for (int j = 0; j < 3; j++) a[j] += F[j] * m->bodies[i].inv_mass;
    }
    for (int k = 0; k < m->nsegments; k++) {
      const tb_segment *sg = &m->segments[k];
      tb_env_segment_drag(m, q, y, k, F);
      double *aa = ydot + body_offset(sg->lower) + 3, *ab = ydot + body_offset(sg->upper) + 3;
      const double ha = 0.5 * m->bodies[sg->lower].inv_mass, hb = 0.5 * m->bodies[sg->upper].inv_mass;
      for (int j = 0; j < 3; j++) aa[j] += ha * F[j], ab[j] += hb * F[j];
    }
  }
  if (e->thermal) {
    double sun[3], flux;
    tb_env_sun(m, q->t, sun, &flux);
    for (int k = 0; k < m->nsegments; k++) ydot[m->segments[k].thermal] = segment_heating(m, q, y, k, sun, flux);
  }
}

void tb_rhs_eval(const tb_model *m, double t, const double *y, double *ydot)
{
  double R[3], V[3], a0[3];
  const tb_turn tq = tb_turn_at(m, t);
  tb_reference_point(m, &tq, R, V);
  reference_accel(m, R, a0);
  tb_tidal_point ref;
  tb_gravity_tidal_prepare(&m->gravity, R, &ref);
  const double n2 = tq.n * tq.n, c = tq.c, s = tq.s;
  for (int i = 0; i < m->nbodies; i++) {
    const double *q = y + body_offset(i);
    double *dq = ydot + body_offset(i), d[3], v[3], g[3];
    tb_body_offset(m, &tq, y, i, d, v); /* inline: v is not formed */
    tb_gravity_tidal_at(&m->gravity, &ref, d, g);
    const double nx = n2 * m->eq_offset[i];
    dq[0] = q[3], dq[1] = q[4], dq[2] = q[5];
    dq[3] = g[0] + (a0[0] + nx * c);
    dq[4] = g[1] + (a0[1] + nx * s);
    dq[5] = g[2] + a0[2];
  }
  for (int k = 0; k < m->nsegments; k++) {
    const tb_segment *sg = &m->segments[k];
    tb_segment_state st;
    const bool taut = tb_segment_eval(m, &tq, y, k, &st);
    /* The dashpot yields to its spring's force whether or not the segment
     * pulls (a slack segment's damper relaxes); a series unit's dashpot to
     * the tension less its spring's force (slack: T = 0, it relaxes). */
    if (sg->damper >= 0) {
      const double sign = sg->series_flipped ? -1.0 : 1.0;
      ydot[sg->damper] = (sg->damper_series ? sign * (st.T - sg->damper_k * y[sg->damper]) : st.fd) / sg->damper_c;
    }
    if (!taut) continue;
    double *aa = ydot + body_offset(sg->lower) + 3, *ab = ydot + body_offset(sg->upper) + 3;
    const double fa = st.T * m->bodies[sg->lower].inv_mass, fb = st.T * m->bodies[sg->upper].inv_mass;
    const double u0 = st.u[0], u1 = st.u[1], u2 = st.u[2];
    aa[0] += fa * u0, aa[1] += fa * u1, aa[2] += fa * u2;
    ab[0] -= fb * u0, ab[1] -= fb * u1, ab[2] -= fb * u2;
  }
  if (m->env) environment_rhs(m, &tq, y, ydot);
  if (m->feedback) ydot[m->control] = tb_feedback_rate(m, &tq, y);
}

/* ---- pattern ---- */

static int add_block(tb_pattern *p, int rb, int cb)
{
  for (int b = 0; b < p->nblocks; b++)
    if (p->blocks[b].row_block == rb && p->blocks[b].col_block == cb) return b;
  if (p->nblocks == p->cap) {
    int cap = p->cap ? 2 * p->cap : 64;
    tb_block *nb = realloc(p->blocks, (size_t)cap * sizeof *nb);
    if (!nb) return -1;
    p->blocks = nb;
    p->cap = cap;
  }
  p->blocks[p->nblocks] = (tb_block){rb, cb, 0, 0};
  return p->nblocks++;
}

static int cmp_block(const void *a, const void *b)
{
  const tb_block *x = a, *y = b;
  if (x->col_block != y->col_block) return x->col_block - y->col_block;
  return x->row_block - y->row_block;
}

void tb_pattern_free(tb_pattern *p)
{
  free(p->blocks);
  free(p->colptr);
  free(p->rowind);
  free(p->body_blocks);
  free(p->segment_blocks);
  memset(p, 0, sizeof *p);
}

/* Index of block (rb, cb) in the sorted list; -1 if absent. */
static int find_block(const tb_pattern *p, int rb, int cb)
{
  int lo = 0, hi = p->nblocks - 1;
  while (lo <= hi) {
    int mid = (lo + hi) / 2;
    const tb_block *m = &p->blocks[mid];
    int c = m->col_block != cb ? m->col_block - cb : m->row_block - rb;
    if (c == 0) return mid;
    if (c < 0) lo = mid + 1;
    else hi = mid - 1;
  }
  return -1;
}

/* Damped segments that touch body i (their dashpot rows depend on d_i). */
static int dampers_at(int i, int nsegments, const tb_segment *segments)
{
  int n = 0;
  for (int k = 0; k < nsegments; k++) n += segments[k].damper >= 0 && (segments[k].lower == i || segments[k].upper == i);
  return n;
}

int tb_pattern_build(tb_pattern *p, int nb, int nsegments, const tb_segment *segments)
{
  int nd = 0, nt = 0, ntd = 0, control = -1, cseg = -1;
  for (int k = 0; k < nsegments; k++) {
    nd += segments[k].damper >= 0;
    nt += segments[k].thermal >= 0;
    ntd += segments[k].thermal >= 0 && segments[k].damper >= 0;
    if (segments[k].control >= 0) control = segments[k].control, cseg = k;
  }
  const int nc = control >= 0;
  const int n = 6 * nb + nd + nt + nc;
  /* Diagonal blocks are kept (zero where the physics has none) so that
   * I - gamma J never needs new entries. */
  bool ok = true;
  for (int i = 0; ok && i < nb; i++)
    ok = add_block(p, blk_d(i), blk_d(i)) >= 0 && add_block(p, blk_d(i), blk_v(i)) >= 0 &&
         add_block(p, blk_v(i), blk_d(i)) >= 0 && add_block(p, blk_v(i), blk_v(i)) >= 0;
  for (int k = 0; ok && k < nsegments; k++) {
    int a = segments[k].lower, b = segments[k].upper;
    ok = add_block(p, blk_v(a), blk_d(b)) >= 0 && add_block(p, blk_v(b), blk_d(a)) >= 0 &&
         add_block(p, blk_v(a), blk_v(b)) >= 0 && add_block(p, blk_v(b), blk_v(a)) >= 0;
  }
  p->body_blocks = malloc((size_t)nb * sizeof *p->body_blocks);
  p->segment_blocks = malloc((size_t)(nsegments ? nsegments : 1) * sizeof *p->segment_blocks);
  p->colptr = malloc((size_t)(n + 1) * sizeof *p->colptr);
  /* Blocks, then per damper: its row in the 3 + 3 columns of d_a and d_b,
   * and its own column (v_a, v_b, z). */
  /* The CM feedback: its row in every body's 6 columns, its column (v_a,
   * v_b, itself). */
  p->nnz = 9 * p->nblocks + 13 * nd + 7 * nt + ntd + nc * (6 * nb + 7);
  p->rowind = malloc((size_t)p->nnz * sizeof *p->rowind);
  if (!ok || !p->body_blocks || !p->segment_blocks || !p->colptr || !p->rowind) return TB_SIM_ENOMEM;
  for (int k = 0; k < nsegments; k++)
    p->segment_blocks[k] = (tb_segment_blocks){.za = -1, .zb = -1, .zcol = -1, .tcol = -1, .ccol = -1};
  for (int i = 0; i < nb; i++) p->body_blocks[i] = (tb_body_blocks){.cd = -1, .cv = -1};

  qsort(p->blocks, (size_t)p->nblocks, sizeof *p->blocks, cmp_block);
  int offset = 0;
  for (int first = 0; first < p->nblocks;) {
    int cb = p->blocks[first].col_block, last = first;
    while (last < p->nblocks && p->blocks[last].col_block == cb) last++;
    /* A position column block also holds the rows of the dashpots at that
     * body, after the blocks' rows (their indices are larger: sorted). */
    const int count = last - first, extra = cb % 2 == 0 ? dampers_at(cb / 2, nsegments, segments) : 0;
    /* and, last (the largest index), the CM feedback's row */
    const int stride = 3 * count + extra + nc;
    for (int c = 0; c < 3; c++) p->colptr[3 * cb + c] = offset + c * stride;
    for (int b = first; b < last; b++) {
      tb_block *blk = &p->blocks[b];
      blk->base = offset + 3 * (b - first);
      blk->stride = stride;
      for (int c = 0; c < 3; c++)
        for (int r = 0; r < 3; r++) p->rowind[blk->base + c * stride + r] = 3 * blk->row_block + r;
    }
    if (extra) {
      const int i = cb / 2;
      int j = 0;
      for (int k = 0; k < nsegments; k++) {
        const tb_segment *sg = &segments[k];
        if (sg->damper < 0 || (sg->lower != i && sg->upper != i)) continue;
        const int at = offset + 3 * count + j++;
        for (int c = 0; c < 3; c++) p->rowind[at + c * stride] = sg->damper;
        tb_segment_blocks *sb = &p->segment_blocks[k];
        if (sg->lower == i) sb->za = at, sb->za_stride = stride;
        else sb->zb = at, sb->zb_stride = stride;
      }
    }
    if (nc) {
      const int at = offset + 3 * count + extra;
      for (int c = 0; c < 3; c++) p->rowind[at + c * stride] = control;
      tb_body_blocks *bb = &p->body_blocks[cb / 2];
      if (cb % 2 == 0) bb->cd = at, bb->cd_stride = stride;
      else bb->cv = at, bb->cv_stride = stride;
    }
    offset += 3 * stride;
    first = last;
  }
  /* The dashpots' columns, in segment order (= state order). */
  for (int k = 0; k < nsegments; k++) {
    const tb_segment *sg = &segments[k];
    if (sg->damper < 0) continue;
    p->colptr[sg->damper] = offset;
    p->segment_blocks[k].zcol = offset;
    for (int r = 0; r < 3; r++) {
      p->rowind[offset + r] = 3 * blk_v(sg->lower) + r;
      p->rowind[offset + 3 + r] = 3 * blk_v(sg->upper) + r;
    }
    p->rowind[offset + 6] = sg->damper;
    offset += 7;
  }
  /* The temperatures' columns, in segment order (= state order): the
   * thermal strain's pull on both ends, the dashpot's, and the cooling. The
   * temperature's own row has no entries in the bodies' columns (the
   * heating's dependence on the geometry is left out of the iteration
   * matrix: docs/environment.md). */
  for (int k = 0; k < nsegments; k++) {
    const tb_segment *sg = &segments[k];
    if (sg->thermal < 0) continue;
    p->colptr[sg->thermal] = offset;
    p->segment_blocks[k].tcol = offset;
    for (int r = 0; r < 3; r++) {
      p->rowind[offset + r] = 3 * blk_v(sg->lower) + r;
      p->rowind[offset + 3 + r] = 3 * blk_v(sg->upper) + r;
    }
    offset += 6;
    if (sg->damper >= 0) p->rowind[offset++] = sg->damper;
    p->rowind[offset++] = sg->thermal;
  }
  /* The CM feedback's column: the balancing segment's tension on both
   * ends, and the controller's own lag. */
  if (nc) {
    const tb_segment *sg = &segments[cseg];
    p->colptr[control] = offset;
    p->segment_blocks[cseg].ccol = offset;
    for (int r = 0; r < 3; r++) {
      p->rowind[offset + r] = 3 * blk_v(sg->lower) + r;
      p->rowind[offset + 3 + r] = 3 * blk_v(sg->upper) + r;
    }
    p->rowind[offset + 6] = control;
    offset += 7;
  }
  p->colptr[n] = offset;

  for (int i = 0; i < nb; i++) {
    tb_body_blocks *bb = &p->body_blocks[i];
    bb->dd = find_block(p, blk_d(i), blk_d(i)), bb->dv = find_block(p, blk_d(i), blk_v(i));
    bb->vd = find_block(p, blk_v(i), blk_d(i)), bb->vv = find_block(p, blk_v(i), blk_v(i));
  }
  for (int k = 0; k < nsegments; k++) {
    int a = segments[k].lower, b = segments[k].upper;
    tb_segment_blocks *sb = &p->segment_blocks[k];
    sb->va_db = find_block(p, blk_v(a), blk_d(b)), sb->vb_da = find_block(p, blk_v(b), blk_d(a));
    sb->va_vb = find_block(p, blk_v(a), blk_v(b)), sb->vb_va = find_block(p, blk_v(b), blk_v(a));
  }
  return TB_SIM_OK;
}

/* ---- values ---- */

static void put(const tb_pattern *p, double *values, int block, const double M[9], double scale)
{
  const tb_block *b = &p->blocks[block];
  for (int r = 0; r < 3; r++)
    for (int c = 0; c < 3; c++) values[b->base + c * b->stride + r] += scale * M[3 * r + c];
}

static const double identity[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};

void tb_jacobian_fill(const tb_model *m, double t, const double *y, double *values)
{
  const tb_pattern *p = &m->pattern;
  memset(values, 0, (size_t)p->nnz * sizeof *values);
  double R[3], V[3];
  const tb_turn tq = tb_turn_at(m, t);
  tb_reference_point(m, &tq, R, V);
  for (int i = 0; i < m->nbodies; i++) {
    double d[3], v[3], G[9];
    tb_body_offset(m, &tq, y, i, d, v);
    double r[3] = {R[0] + d[0], R[1] + d[1], R[2] + d[2]};
    tb_gravity_gradient(&m->gravity, r, G);
    put(p, values, p->body_blocks[i].dv, identity, 1.0);
    put(p, values, p->body_blocks[i].vd, G, 1.0);
  }
  if (m->feedback) {
    /* z' = (-z - (gain/plant)(e + lead e'))/lag: e and e' through the
     * bodies' share in the CM and the held body's own (tb_feedback_geometry) */
    const tb_cm_feedback *f = m->feedback;
    tb_feedback_geometry fg;
    tb_feedback_geometry_at(m, &tq, y, &fg);
    double W = 0;
    for (int i = 0; i < m->nbodies; i++) W += m->bodies[i].mass;
    const double g = -f->gain / (f->plant * f->lag);
    for (int i = 0; i < m->nbodies; i++) {
      const tb_body_blocks *bb = &p->body_blocks[i];
      const double w = m->bodies[i].mass / W, sw = (i == f->body) - w;
      for (int j = 0; j < 3; j++) {
        const double de = sw * fg.ex[j] + w * fg.Prho_A[j], dr = sw * fg.PV_A[j] + w * fg.G[j];
        values[bb->cd + j * bb->cd_stride] = g * (de + f->lead * dr);
        values[bb->cv + j * bb->cv_stride] = g * f->lead * de;
      }
    }
    values[p->segment_blocks[f->segment].ccol + 6] = -1.0 / f->lag;
  }
  for (int k = 0; k < m->nsegments; k++) {
    const tb_segment *s = &m->segments[k];
    tb_segment_state st;
    const bool taut = tb_segment_eval(m, &tq, y, k, &st);
    const double *u = st.u, *w = st.w, l = st.l, T = st.T, stretch = st.stretch;
    const tb_segment_blocks *sb = &p->segment_blocks[k];
    if (s->damper >= 0 && s->damper_series) {
      /* c z' = T - kd z with T = (EA/l0)(l - l0 - z) while taut: dT/dd_b =
       * (EA/l0) u = -dT/dd_a, dT/dz = -EA/l0; slack, T = 0: z' = -kd z/c.
       * The tension's pull on the ends, T u on the lower body, -T u on the
       * upper, has the column of z. */
      const double ke = s->EA / st.l0, ic = (s->series_flipped ? -1.0 : 1.0) / s->damper_c;
      values[sb->zcol + 6] = -(s->damper_k + (taut ? ke : 0.0)) * ic;
      if (taut) {
        for (int c = 0; c < 3; c++) {
          values[sb->zb + c * sb->zb_stride] += ke * ic * u[c];
          values[sb->za + c * sb->za_stride] -= ke * ic * u[c];
        }
        for (int r3 = 0; r3 < 3; r3++) {
          values[sb->zcol + r3] = -m->bodies[s->lower].inv_mass * ke * u[r3];
          values[sb->zcol + 3 + r3] = m->bodies[s->upper].inv_mass * ke * u[r3];
        }
      }
    } else if (s->damper >= 0) {
      /* z' = kd (l - l0 - z)/c: dl/dd_b = u, dl/dd_a = -u, whether or not
       * the segment pulls; its force kd (l - l0 - z) pulls only when taut. */
      const double g = s->damper_k / s->damper_c;
      for (int c = 0; c < 3; c++) {
        values[sb->zb + c * sb->zb_stride] += g * u[c];
        values[sb->za + c * sb->za_stride] -= g * u[c];
      }
      values[sb->zcol + 6] = -g;
      if (taut)
        for (int r3 = 0; r3 < 3; r3++) {
          values[sb->zcol + r3] = -m->bodies[s->lower].inv_mass * s->damper_k * u[r3];
          values[sb->zcol + 3 + r3] = m->bodies[s->upper].inv_mass * s->damper_k * u[r3];
        }
    }
    if (s->thermal >= 0) {
      /* T' = (in - eps sigma pi d l T^4)/C: the cooling's derivative; the
       * thermal strain: d(stretch)/dT = -l0 alpha, so the tension changes
       * by -(EA/l0 + kd) l0 alpha per kelvin (while taut), the dashpot's
       * rate by -(kd/c) l0 alpha. */
      const tb_environment *e = m->env;
      const double l0T = tb_segment_l0(s, t, NULL), Tk = y[s->thermal];
      const double C = e->heat_capacity * e->tether_density * 0.25 * M_PI * e->tether_diameter * e->tether_diameter * l0T;
      const double dstretch = -l0T * e->expansion;
      int at = sb->tcol + 6;
      if (s->damper >= 0) values[at++] = s->damper_k / s->damper_c * dstretch;
      values[at] = -4.0 * e->emissivity * TB_STEFAN_BOLTZMANN * M_PI * e->tether_diameter * l * Tk * Tk * Tk / C;
      if (taut) {
        const double dT = (s->EA / l0T + (s->damper >= 0 ? s->damper_k : 0.0)) * dstretch;
        for (int r3 = 0; r3 < 3; r3++) {
          values[sb->tcol + r3] = m->bodies[s->lower].inv_mass * dT * u[r3];
          values[sb->tcol + 3 + r3] = -m->bodies[s->upper].inv_mass * dT * u[r3];
        }
      }
    }
    if (!taut) continue;
    /*
     * Force on the lower body T u, with r = d_b - d_a, w = v_b - v_a:
     * d(Tu)/dr = u (dT/dr)^T + (T/l)(I - u u^T), dT/dr = (EA/l0) u + (c/l0)(w - (u.w)u)/l,
     * d(Tu)/dw = (c/l0) u u^T; a crawling segment's l0(t) adds
     * -(c l0'/l0^2) u to dT/dr (the strain rate's -l l0'/l0^2 term), a
     * damper kd u (its force kd (l - l0 - z)).
     */
    double uw = 0;
    for (int j = 0; j < 3; j++) uw += u[j] * w[j];
    const double l0 = st.l0, l0_rate = st.l0_rate;
    if (sb->ccol >= 0) {
      /* the feedback's z: l0 + z and the stretch - z, so dT/dz = -(EA/l0)(1 + stretch/l0) */
      const double dTz = -s->EA / l0 * (1.0 + stretch / l0);
      const double ia = m->bodies[s->lower].inv_mass, ib = m->bodies[s->upper].inv_mass;
      for (int r3 = 0; r3 < 3; r3++) {
        values[sb->ccol + r3] = ia * dTz * u[r3];
        values[sb->ccol + 3 + r3] = -ib * dTz * u[r3];
      }
    }
    const double kl = s->EA / l0, cl = s->damping / l0;
    const double kc = kl - cl * l0_rate / l0 + (s->damper >= 0 && !s->damper_series ? s->damper_k : 0.0);
    double dTdr[3], Kr[9], Kw[9];
    for (int j = 0; j < 3; j++) dTdr[j] = kc * u[j] + cl * (w[j] - uw * u[j]) / l;
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) {
        Kr[3 * a + b] = u[a] * dTdr[b] + T / l * ((a == b) - u[a] * u[b]);
        Kw[3 * a + b] = cl * u[a] * u[b];
      }
    const double ia = m->bodies[s->lower].inv_mass, ib = m->bodies[s->upper].inv_mass;
    put(p, values, p->body_blocks[s->lower].vd, Kr, -ia);
    put(p, values, sb->va_db, Kr, ia);
    put(p, values, p->body_blocks[s->upper].vd, Kr, -ib);
    put(p, values, sb->vb_da, Kr, ib);
    put(p, values, p->body_blocks[s->lower].vv, Kw, -ia);
    put(p, values, sb->va_vb, Kw, ia);
    put(p, values, p->body_blocks[s->upper].vv, Kw, -ib);
    put(p, values, sb->vb_va, Kw, ib);
  }
}

/* A strain of 1e-13 is 2e-9 m on 20 km: far below any physical slack. */
#define SLACK_STRAIN_OFFSET 1e-13

void tb_slack_functions(const tb_model *m, double t, const double *y, double *g)
{
  const tb_turn tq = tb_turn_at(m, t);
  for (int k = 0; k < m->nsegments; k++) {
    const tb_segment *s = &m->segments[k];
    tb_segment_state st;
    tb_segment_eval(m, &tq, y, k, &st);
    const double *r = st.r, *w = st.w, l = st.l, l0 = st.l0, l0_rate = st.l0_rate, stretch = st.stretch;
    /* The strain is offset by SLACK_STRAIN_OFFSET: an unstretched start
     * holds it at exactly 0 for microseconds, a zero that root finding
     * cannot bracket (CVODE fails with "root found at and very near t"). */
    const double elastic = s->EA * (tb_elastic_stretch(s, y, stretch) / l0 + SLACK_STRAIN_OFFSET);
    const double viscous = s->damping * ((r[0] * w[0] + r[1] * w[1] + r[2] * w[2]) / l - l * l0_rate / l0) / l0;
    /* continuous, and positive where tb_segment_eval pulls */
    g[k] = fmin(elastic, elastic + viscous + st.fd);
  }
}
