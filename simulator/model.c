/*
 * model.c - the prepared model's geometry: the reference configuration
 * turning at the equilibrium's rate, each body's offset from the reference
 * point, the segments' vectors, stretch and tension. Pure functions of a
 * tb_model and the state (system_impl.h: the layers). A segment's whole
 * evaluation, tb_segment_eval, is inline there: once per segment and
 * right-hand side, a call cost a sixth of the evaluation.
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

double tb_segment_vectors(const tb_model *m, const tb_turn *tq, const double *y, int k, double r[3],
                          double w[3])
{
  double l, l0, l0_rate;
  return tb_segment_geometry(m, tq, y, k, r, w, &l, &l0, &l0_rate);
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
  const double T_ = tb_kelvin_voigt(s, *l, stretch, u[0] * w[0] + u[1] * w[1] + u[2] * w[2], l0, l0_rate, 0.0);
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
