/*
 * model.c - the prepared model's geometry: the reference configuration
 * turning at the equilibrium's rate, each body's offset from the reference
 * point, the segments' vectors, stretch and tension. Pure functions of a
 * tb_model and the state (system_impl.h: the layers).
 */
#include <math.h>

#include "system_impl.h"

tb_turn tb_turn_at(const tb_model *m, double t)
{
  const double n = m->orbit_rate;
  return (tb_turn){n, cos(n * t), sin(n * t), t};
}

double tb_segment_l0(const tb_segment *s, double t, double *rate)
{
  if (!s->crawl) {
    if (rate) *rate = 0.0;
    return s->length;
  }
  double dl = 0, v = 0;
  tb_crawl_eval(&s->law, t - s->crawl_start, &dl, &v, NULL); /* checked by tb_system_set_crawl */
  if (rate) *rate = s->crawl_factor * v;
  return s->length + s->crawl_factor * dl;
}

void tb_reference_point(const tb_model *m, const tb_turn *q, double R[3], double V[3])
{
  const double n = q->n, c = q->c, s = q->s, r = m->radius;
  R[0] = r * c, R[1] = r * s, R[2] = 0;
  V[0] = -n * r * s, V[1] = n * r * c, V[2] = 0;
}

/*
 * Segment k's vector r and rate w at (t, y), its length l = |r|, its
 * unstretched length l0(t) (with the feedback's part) and the feed-forward's
 * rate, and its stretch l - l0 (returned): what tb_segment_vectors and
 * tb_segment_eval share, l0(t) formed once for both the stretch and the
 * tension.
 */
static inline double segment_geometry(const tb_model *m, const tb_turn *tq, const double *y, int k, double r[3],
                                      double w[3], double *l_out, double *l0_out, double *l0_rate)
{
  const tb_segment *sg = &m->segments[k];
  const double n = tq->n, c = tq->c, s = tq->s;
  const double dx = m->eq_length[k]; /* = eq_offset[upper] - eq_offset[lower], unrounded */
  const double *qa = y + body_offset(sg->lower), *qb = y + body_offset(sg->upper);
  const double e[3] = {qb[0] - qa[0], qb[1] - qa[1], qb[2] - qa[2]};
  const double r0 = dx * c + e[0], r1 = dx * s + e[1], r2 = e[2];
  r[0] = r0, r[1] = r1, r[2] = r2;
  w[0] = -n * dx * s + (qb[3] - qa[3]), w[1] = n * dx * c + (qb[4] - qa[4]), w[2] = qb[5] - qa[5];
  /* l^2 = dx^2 + 2 dx p + e.e with p = e along the turned segment, so
   * l - dx = (2 dx p + e.e)/(l + dx); dx - l0 is the equilibrium stretch. */
  const double p = c * e[0] + s * e[1], ee = e[0] * e[0] + e[1] * e[1] + e[2] * e[2];
  const double l = sqrt(r0 * r0 + r1 * r1 + r2 * r2);
  const double control = sg->control >= 0 ? y[sg->control] : 0.0;
  double l00 = sg->length, dl0 = 0.0 + control, l0 = sg->length + control;
  *l0_rate = 0.0;
  if (sg->crawl) {
    /* A crawling segment: l0(t) - l0(0) is the law's dl, formed apart. */
    const double l0t = tb_segment_l0(sg, tq->t, l0_rate);
    l00 = tb_segment_l0(sg, 0.0, NULL);
    dl0 = (l0t - l00) + control;
    l0 = l0t + control;
  }
  *l_out = l;
  *l0_out = l0;
  const double stretch = (dx - l00) - dl0 + (2.0 * dx * p + ee) / (l + dx);
  if (sg->thermal < 0) return stretch;
  /* the thermal strain lengthens the unstretched segment by l0 alpha (T - T0) */
  return stretch - (l00 + dl0) * m->env->expansion * (y[sg->thermal] - m->env->temperature0);
}

double tb_segment_vectors(const tb_model *m, const tb_turn *tq, const double *y, int k, double r[3],
                          double w[3])
{
  double l, l0, l0_rate;
  return segment_geometry(m, tq, y, k, r, w, &l, &l0, &l0_rate);
}

/* Kelvin-Voigt tension EA e + c e' + the damper's force, with the strain
 * e = stretch/l0 and its rate e' = (l' l0 - l l0')/l0^2, l' = u.w. */
static inline double kelvin_voigt(const tb_segment *s, double l, double stretch, double uw, double l0,
                                  double l0_rate, double damper_force)
{
  const double strain = stretch / l0;
  const double rate = (uw - l * l0_rate / l0) / l0;
  return s->EA * strain + s->damping * rate + damper_force;
}

bool tb_segment_eval(const tb_model *m, const tb_turn *q, const double *y, int k, tb_segment_state *st)
{
  const tb_segment *sg = &m->segments[k];
  double r[3], w[3], l, l0, l0_rate;
  const double stretch = segment_geometry(m, q, y, k, r, w, &l, &l0, &l0_rate);
  const double u[3] = {r[0] / l, r[1] / l, r[2] / l};
  const double fd = tb_damper_force(sg, y, stretch);
  double T = 0.0;
  bool taut = false;
  /* slack: a tether does not push */
  if (stretch > 0 || sg->pushes) {
    T = kelvin_voigt(sg, l, stretch, u[0] * w[0] + u[1] * w[1] + u[2] * w[2], l0, l0_rate, fd);
    taut = T > 0 || sg->pushes;
    if (!taut) T = 0.0;
  }
  *st = (tb_segment_state){.r = {r[0], r[1], r[2]},
                           .w = {w[0], w[1], w[2]},
                           .u = {u[0], u[1], u[2]},
                           .l = l,
                           .stretch = stretch,
                           .l0 = l0,
                           .l0_rate = l0_rate,
                           .fd = fd,
                           .T = T,
                           .taut = taut};
  return taut;
}

bool tb_segment_tension(const tb_segment *s, const double *da, const double *va, const double *db,
                        const double *vb, double u[3], double *l, double *T)
{
  const double r[3] = {db[0] - da[0], db[1] - da[1], db[2] - da[2]};
  const double w[3] = {vb[0] - va[0], vb[1] - va[1], vb[2] - va[2]};
  double l0_rate;
  const double l0 = tb_segment_l0(s, 0.0, &l0_rate);
  *l = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  const double stretch = *l - l0;
  for (int i = 0; i < 3; i++) u[i] = r[i] / *l;
  *T = 0.0;
  if (!(stretch > 0) && !s->pushes) return false; /* slack: a tether does not push */
  const double T_ = kelvin_voigt(s, *l, stretch, u[0] * w[0] + u[1] * w[1] + u[2] * w[2], l0, l0_rate, 0.0);
  if (T_ <= 0 && !s->pushes) return false;
  *T = T_;
  return true;
}

void tb_feedback_geometry_at(const tb_model *m, const tb_turn *q, const double *y, tb_feedback_geometry *g)
{
  /* The CM's offset from the reference point and its velocity from the
   * bodies' offsets (as the output's row_values forms them), the held
   * body's rho and nu relative to it, the CM's local vertical ex. */
  const tb_cm_feedback *f = m->feedback;
  double R[3], V[3], dcm[3] = {0}, vcm[3] = {0}, W = 0, rho[3], nu[3];
  tb_reference_point(m, q, R, V);
  for (int i = 0; i < m->nbodies; i++) {
    double d[3], v[3];
    tb_body_offset(m, q, y, i, d, v);
    for (int j = 0; j < 3; j++) dcm[j] += m->bodies[i].mass * d[j], vcm[j] += m->bodies[i].mass * v[j];
    W += m->bodies[i].mass;
  }
  double ds[3], vs[3], Rc[3], Vc[3];
  tb_body_offset(m, q, y, f->body, ds, vs);
  for (int j = 0; j < 3; j++) {
    dcm[j] /= W, vcm[j] /= W;
    rho[j] = ds[j] - dcm[j], nu[j] = vs[j] - vcm[j];
    Rc[j] = R[j] + dcm[j], Vc[j] = V[j] + vcm[j];
  }
  const double A = sqrt(Rc[0] * Rc[0] + Rc[1] * Rc[1] + Rc[2] * Rc[2]);
  double *ex = g->ex;
  for (int j = 0; j < 3; j++) ex[j] = Rc[j] / A;
  const double a = rho[0] * ex[0] + rho[1] * ex[1] + rho[2] * ex[2];
  const double b = Vc[0] * ex[0] + Vc[1] * ex[1] + Vc[2] * ex[2];
  const double cn = nu[0] * ex[0] + nu[1] * ex[1] + nu[2] * ex[2];
  const double rv = rho[0] * Vc[0] + rho[1] * Vc[1] + rho[2] * Vc[2];
  double Prho[3], PV[3], Pnu[3];
  for (int j = 0; j < 3; j++) Prho[j] = rho[j] - a * ex[j], PV[j] = Vc[j] - b * ex[j], Pnu[j] = nu[j] - cn * ex[j];
  g->e = a - f->e0;
  /* e' = nu.ex + rho.P Vcm / A (ex' = P Vcm / A) */
  g->rate = cn + (rho[0] * PV[0] + rho[1] * PV[1] + rho[2] * PV[2]) / A;
  /* d/dRcm of e' at fixed rho, nu: P nu / A - (rho.Vcm) ex / A^2 - (b P rho + a P Vcm) / A^2 + a b ex / A^2 */
  for (int j = 0; j < 3; j++) {
    g->Prho_A[j] = Prho[j] / A;
    g->PV_A[j] = PV[j] / A;
    g->G[j] = Pnu[j] / A + ((a * b - rv) * ex[j] - b * Prho[j] - a * PV[j]) / (A * A);
  }
}

double tb_feedback_rate(const tb_model *m, const tb_turn *q, const double *y)
{
  const tb_cm_feedback *f = m->feedback;
  tb_feedback_geometry g;
  tb_feedback_geometry_at(m, q, y, &g);
  return (-y[m->control] - f->gain / f->plant * (g.e + f->lead * g.rate)) / f->lag;
}
