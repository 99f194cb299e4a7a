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
  if (!(stretch > 0)) return false; /* slack: a tether does not push */
  double l0_rate;
  const double l0 = tb_segment_l0_y(s, t, y, &l0_rate);
  const double strain = stretch / l0;
  const double rate = ((u[0] * w[0] + u[1] * w[1] + u[2] * w[2]) - *l * l0_rate / l0) / l0;
  const double T_ = s->EA * strain + s->damping * rate + damper_force;
  if (T_ <= 0) return false;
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

void tb_feedback_error(const tb_model *m, const tb_turn *q, const double *y, double *e, double *rate)
{
  /* Linear in the state: the departures' mass-weighted mean q_cm, and the
   * reference configuration's offsets x (from the CM: their mean is 0 to
   * round-off, kept). */
  const tb_cm_feedback *f = m->feedback;
  double W = 0, xc = 0, qc[6] = {0};
  for (int i = 0; i < m->nbodies; i++) {
    const double w = m->bodies[i].mass, *qi = y + body_offset(i);
    W += w;
    xc += w * m->eq_offset[i];
    for (int j = 0; j < 6; j++) qc[j] += w * qi[j];
  }
  const double *qs = y + body_offset(f->body);
  double p[6];
  for (int j = 0; j < 6; j++) p[j] = qs[j] - qc[j] / W;
  const double n = q->n, c = q->c, s = q->s;
  *e = (m->eq_offset[f->body] - xc / W) + c * p[0] + s * p[1] - f->e0;
  *rate = n * (-s * p[0] + c * p[1]) + c * p[3] + s * p[4];
}

double tb_feedback_rate(const tb_model *m, const tb_turn *q, const double *y)
{
  const tb_cm_feedback *f = m->feedback;
  double e, rate;
  tb_feedback_error(m, q, y, &e, &rate);
  return (-y[m->control] - f->gain / f->plant * (e + f->lead * rate)) / f->lag;
}
