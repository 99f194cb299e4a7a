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

void tb_body_offset(const tb_model *m, const tb_turn *tq, const double *y, int i, double d[3], double v[3])
{
  const double n = tq->n, c = tq->c, s = tq->s, x = m->eq_offset[i];
  const double *q = y + body_offset(i);
  d[0] = x * c + q[0], d[1] = x * s + q[1], d[2] = q[2];
  v[0] = -n * x * s + q[3], v[1] = n * x * c + q[4], v[2] = q[5];
}

double tb_segment_vectors(const tb_model *m, const tb_turn *tq, const double *y, int k, double r[3],
                          double w[3])
{
  const tb_segment *sg = &m->segments[k];
  const double n = tq->n, c = tq->c, s = tq->s;
  const double dx = m->eq_length[k]; /* = eq_offset[upper] - eq_offset[lower], unrounded */
  const double *qa = y + body_offset(sg->lower), *qb = y + body_offset(sg->upper);
  const double e[3] = {qb[0] - qa[0], qb[1] - qa[1], qb[2] - qa[2]};
  r[0] = dx * c + e[0], r[1] = dx * s + e[1], r[2] = e[2];
  w[0] = -n * dx * s + (qb[3] - qa[3]), w[1] = n * dx * c + (qb[4] - qa[4]), w[2] = qb[5] - qa[5];
  /* l^2 = dx^2 + 2 dx p + e.e with p = e along the turned segment, so
   * l - dx = (2 dx p + e.e)/(l + dx); dx - l0 is the equilibrium stretch. */
  const double p = c * e[0] + s * e[1], ee = e[0] * e[0] + e[1] * e[1] + e[2] * e[2];
  const double l = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  /* A crawling segment: l0(t) - l0(0) is the law's dl, formed apart. */
  const double l00 = sg->crawl ? tb_segment_l0(sg, 0.0, NULL) : sg->length;
  const double dl0 = (sg->crawl ? tb_segment_l0(sg, tq->t, NULL) - l00 : 0.0) + (sg->control >= 0 ? y[sg->control] : 0.0);
  const double stretch = (dx - l00) - dl0 + (2.0 * dx * p + ee) / (l + dx);
  if (sg->thermal < 0) return stretch;
  /* the thermal strain lengthens the unstretched segment by l0 alpha (T - T0) */
  return stretch - (l00 + dl0) * m->env->expansion * (y[sg->thermal] - m->env->temperature0);
}

bool tb_segment_tension_rw(const tb_segment *s, double t, const double *y, const double r[3], const double w[3],
                           double stretch, double damper_force, double u[3], double *l, double *T)
{
  *l = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  for (int i = 0; i < 3; i++) u[i] = r[i] / *l;
  *T = 0.0;
  if (!(stretch > 0) && !s->pushes) return false; /* slack: a tether does not push */
  double l0_rate;
  const double l0 = tb_segment_l0_y(s, t, y, &l0_rate);
  const double strain = stretch / l0;
  const double rate = ((u[0] * w[0] + u[1] * w[1] + u[2] * w[2]) - *l * l0_rate / l0) / l0;
  const double T_ = s->EA * strain + s->damping * rate + damper_force;
  if (T_ <= 0 && !s->pushes) return false;
  *T = T_;
  return true;
}

bool tb_segment_tension(const tb_segment *s, const double *da, const double *va, const double *db,
                        const double *vb, double u[3], double *l, double *T)
{
  const double r[3] = {db[0] - da[0], db[1] - da[1], db[2] - da[2]};
  const double w[3] = {vb[0] - va[0], vb[1] - va[1], vb[2] - va[2]};
  return tb_segment_tension_rw(s, 0.0, NULL, r, w, sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]) - tb_segment_l0(s, 0.0, NULL),
                               0.0, u, l, T);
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
