/*
 * State equations and their analytic sparse Jacobian.
 *
 * State: reference particle R, V (moving in the full gravity field), then per
 * body its offset d = r - R and velocity offset v. Equations:
 *   R' = V,  V' = g(R),  d' = v,  v' = [g(R + d) - g(R)] + F / m,
 * F the tether forces. The Jacobian is block-sparse (3x3 blocks): each body
 * couples to its chain neighbours and to R, so its cost grows linearly with
 * the number of bodies.
 */
#include <stdlib.h>
#include <string.h>

#include "system_impl.h"

enum { BLK_R = 0, BLK_V = 1 };
static inline int blk_d(int i) { return 2 + 2 * i; }
static inline int blk_v(int i) { return 3 + 2 * i; }

void tb_rhs_eval(const tb_system *sys, const double *y, double *ydot)
{
  const double *R = y, *V = y + 3;
  memcpy(ydot, V, 3 * sizeof *ydot);
  tb_gravity_accel(&sys->gravity, R, ydot + 3);
  for (int i = 0; i < sys->nbodies; i++) {
    const double *d = y + body_offset(i);
    double *dd = ydot + body_offset(i);
    memcpy(dd, d + 3, 3 * sizeof *dd);
    tb_gravity_tidal(&sys->gravity, R, d, dd + 3);
  }
  for (int k = 0; k < sys->nsegments; k++) {
    const tb_segment *s = &sys->segments[k];
    const double *da = y + body_offset(s->lower), *db = y + body_offset(s->upper);
    double u[3], l, T;
    if (!tb_segment_tension(s, da, da + 3, db, db + 3, u, &l, &T)) continue;
    double *aa = ydot + body_offset(s->lower) + 3, *ab = ydot + body_offset(s->upper) + 3;
    const double fa = T * sys->bodies[s->lower].inv_mass, fb = T * sys->bodies[s->upper].inv_mass;
    for (int j = 0; j < 3; j++) {
      aa[j] += fa * u[j];
      ab[j] -= fb * u[j];
    }
  }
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

int tb_pattern_build(tb_system *sys)
{
  tb_pattern *p = &sys->pattern;
  const int nb = sys->nbodies, n = state_size(sys), nblk = n / 3;
  /* Diagonal blocks are kept (zero where the physics has none) so that
   * I - gamma J never needs new entries. */
  bool ok = add_block(p, BLK_R, BLK_R) >= 0 && add_block(p, BLK_R, BLK_V) >= 0 &&
            add_block(p, BLK_V, BLK_R) >= 0 && add_block(p, BLK_V, BLK_V) >= 0;
  for (int i = 0; ok && i < nb; i++)
    ok = add_block(p, blk_d(i), blk_d(i)) >= 0 && add_block(p, blk_d(i), blk_v(i)) >= 0 &&
         add_block(p, blk_v(i), blk_d(i)) >= 0 && add_block(p, blk_v(i), blk_v(i)) >= 0 &&
         add_block(p, blk_v(i), BLK_R) >= 0;
  for (int k = 0; ok && k < sys->nsegments; k++) {
    int a = sys->segments[k].lower, b = sys->segments[k].upper;
    ok = add_block(p, blk_v(a), blk_d(b)) >= 0 && add_block(p, blk_v(b), blk_d(a)) >= 0 &&
         add_block(p, blk_v(a), blk_v(b)) >= 0 && add_block(p, blk_v(b), blk_v(a)) >= 0;
  }
  sys->body_blocks = malloc((size_t)nb * sizeof *sys->body_blocks);
  sys->segment_blocks = malloc((size_t)(sys->nsegments ? sys->nsegments : 1) * sizeof *sys->segment_blocks);
  p->colptr = malloc((size_t)(n + 1) * sizeof *p->colptr);
  p->nnz = 9 * p->nblocks;
  p->rowind = malloc((size_t)p->nnz * sizeof *p->rowind);
  if (!ok || !sys->body_blocks || !sys->segment_blocks || !p->colptr || !p->rowind)
    return tb_fail(sys, TB_SIM_ENOMEM, "out of memory");

  qsort(p->blocks, (size_t)p->nblocks, sizeof *p->blocks, cmp_block);
  int offset = 0;
  for (int first = 0; first < p->nblocks;) {
    int cb = p->blocks[first].col_block, last = first;
    while (last < p->nblocks && p->blocks[last].col_block == cb) last++;
    const int count = last - first, stride = 3 * count;
    for (int c = 0; c < 3; c++) p->colptr[3 * cb + c] = offset + c * stride;
    for (int b = first; b < last; b++) {
      tb_block *blk = &p->blocks[b];
      blk->base = offset + 3 * (b - first);
      blk->stride = stride;
      for (int c = 0; c < 3; c++)
        for (int r = 0; r < 3; r++) p->rowind[blk->base + c * stride + r] = 3 * blk->row_block + r;
    }
    offset += 9 * count;
    first = last;
  }
  p->colptr[n] = offset;
  (void)nblk;

  sys->RR = find_block(p, BLK_R, BLK_R);
  sys->RV = find_block(p, BLK_R, BLK_V);
  sys->VR = find_block(p, BLK_V, BLK_R);
  sys->VV = find_block(p, BLK_V, BLK_V);
  for (int i = 0; i < nb; i++)
    sys->body_blocks[i] = (tb_body_blocks){
      .dd = find_block(p, blk_d(i), blk_d(i)), .dv = find_block(p, blk_d(i), blk_v(i)),
      .vd = find_block(p, blk_v(i), blk_d(i)), .vv = find_block(p, blk_v(i), blk_v(i)),
      .vR = find_block(p, blk_v(i), BLK_R)};
  for (int k = 0; k < sys->nsegments; k++) {
    int a = sys->segments[k].lower, b = sys->segments[k].upper;
    sys->segment_blocks[k] = (tb_segment_blocks){
      .va_db = find_block(p, blk_v(a), blk_d(b)), .vb_da = find_block(p, blk_v(b), blk_d(a)),
      .va_vb = find_block(p, blk_v(a), blk_v(b)), .vb_va = find_block(p, blk_v(b), blk_v(a))};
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

void tb_jacobian_fill(const tb_system *sys, const double *y, double *values)
{
  const tb_pattern *p = &sys->pattern;
  memset(values, 0, (size_t)p->nnz * sizeof *values);
  const double *R = y;
  double GR[9];
  tb_gravity_gradient(&sys->gravity, R, GR);
  put(p, values, sys->RV, identity, 1.0);
  put(p, values, sys->VR, GR, 1.0);
  for (int i = 0; i < sys->nbodies; i++) {
    const double *d = y + body_offset(i);
    double r[3] = {R[0] + d[0], R[1] + d[1], R[2] + d[2]}, G[9];
    tb_gravity_gradient(&sys->gravity, r, G);
    put(p, values, sys->body_blocks[i].dv, identity, 1.0);
    put(p, values, sys->body_blocks[i].vd, G, 1.0);
    /* d(v')/dR = G(R + d) - G(R): the reference particle's own pull cancels. */
    put(p, values, sys->body_blocks[i].vR, G, 1.0);
    put(p, values, sys->body_blocks[i].vR, GR, -1.0);
  }
  for (int k = 0; k < sys->nsegments; k++) {
    const tb_segment *s = &sys->segments[k];
    const double *da = y + body_offset(s->lower), *db = y + body_offset(s->upper);
    double u[3], l, T;
    if (!tb_segment_tension(s, da, da + 3, db, db + 3, u, &l, &T)) continue;
    /*
     * Force on the lower body T u, with r = d_b - d_a, w = v_b - v_a:
     * d(Tu)/dr = u (dT/dr)^T + (T/l)(I - u u^T), dT/dr = (EA/l0) u + (c/l0)(w - (u.w)u)/l,
     * d(Tu)/dw = (c/l0) u u^T.
     */
    double w[3], uw = 0;
    for (int j = 0; j < 3; j++) {
      w[j] = db[3 + j] - da[3 + j];
      uw += u[j] * w[j];
    }
    const double kl = s->EA / s->length, cl = s->damping / s->length;
    double dTdr[3], Kr[9], Kw[9];
    for (int j = 0; j < 3; j++) dTdr[j] = kl * u[j] + cl * (w[j] - uw * u[j]) / l;
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) {
        Kr[3 * a + b] = u[a] * dTdr[b] + T / l * ((a == b) - u[a] * u[b]);
        Kw[3 * a + b] = cl * u[a] * u[b];
      }
    const double ia = sys->bodies[s->lower].inv_mass, ib = sys->bodies[s->upper].inv_mass;
    const tb_segment_blocks *sb = &sys->segment_blocks[k];
    put(p, values, sys->body_blocks[s->lower].vd, Kr, -ia);
    put(p, values, sb->va_db, Kr, ia);
    put(p, values, sys->body_blocks[s->upper].vd, Kr, -ib);
    put(p, values, sb->vb_da, Kr, ib);
    put(p, values, sys->body_blocks[s->lower].vv, Kw, -ia);
    put(p, values, sb->va_vb, Kw, ia);
    put(p, values, sys->body_blocks[s->upper].vv, Kw, -ib);
    put(p, values, sb->vb_va, Kw, ib);
  }
}

int tb_system_rhs(tb_system *sys, double t, const double *y, double *ydot)
{
  (void)t;
  int status = tb_system_prepare(sys);
  if (status != TB_SIM_OK) return status;
  tb_rhs_eval(sys, y, ydot);
  return TB_SIM_OK;
}

int tb_system_jacobian_dense(tb_system *sys, double t, const double *y, double *J)
{
  (void)t;
  int status = tb_system_prepare(sys);
  if (status != TB_SIM_OK) return status;
  const tb_pattern *p = &sys->pattern;
  const int n = state_size(sys);
  double *values = malloc((size_t)p->nnz * sizeof *values);
  if (!values) return tb_fail(sys, TB_SIM_ENOMEM, "out of memory");
  tb_jacobian_fill(sys, y, values);
  memset(J, 0, (size_t)n * (size_t)n * sizeof *J);
  for (int c = 0; c < n; c++)
    for (int q = p->colptr[c]; q < p->colptr[c + 1]; q++) J[(size_t)p->rowind[q] * n + c] += values[q];
  free(values);
  return TB_SIM_OK;
}
