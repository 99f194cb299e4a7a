/*
 * equilibrium.c - the relative equilibrium of a chain on the local vertical,
 * as a pure function of its bodies, segments, gravity, orbit and attitude:
 * no tb_system, no messages (system_impl.h: the layers).
 */
#include <math.h>
#include <stdlib.h>

#include "system_impl.h"

/*
 * Relative equilibrium: the chain stretched along the local vertical, every
 * body on a circular orbit of the same rate n. With x_i the radial offsets
 * from the CM, the net outward specific force besides tension is
 * f_i = t_i + n^2 x_i - <t>, t_i the radial tidal acceleration at x_i and <t>
 * its mass average (this is n^2 R - g(R) exactly, formed without cancelling
 * two 9 m/s^2 terms). Tensions follow from the free end, lengths from the
 * tensions; the fixed point converges at a rate ~ 3 n^2 m / k per pass.
 * The stretch is that of the tilted attitude (see kappa below), or none for
 * an unstretched start; the chain is then laid along the tilted line by
 * tb_system_prepare.
 */
int tb_equilibrium_solve(int nb, const tb_body *bodies, int ns, const tb_segment *segments,
                         const tb_gravity *gravity, const tb_orbit *orbit, const tb_attitude *at,
                         double *lengths, double *x, tb_equilibrium *out)
{
  out->n2 = NAN;
  out->n2_excess = NAN;
  out->compressed = -1;
  out->scale = 1.0;
  if (nb < 2 || ns != nb - 1) return TB_SIM_EINVAL;
  const double R = orbit->radius;
  const double Rv[3] = {R, 0, 0};
  double g0v[3];
  tb_gravity_acceleration(gravity, Rv, g0v);
  const double g0 = -g0v[0];
  int ninf = 0, inf_body = -1;
  for (int i = 0; i < nb; i++)
    if (bodies[i].inv_mass == 0) {
      ninf++;
      inf_body = i;
    }
  if (ninf > 1 || (ninf && inf_body != 0 && inf_body != nb - 1)) return TB_SIM_EINVAL;
  double *t = malloc((size_t)nb * sizeof *t), *s = malloc((size_t)nb * sizeof *s);
  int *below = malloc((size_t)nb * sizeof *below); /* the segment below body i >= 1 */
  if (!t || !s || !below) {
    free(t);
    free(s);
    free(below);
    return TB_SIM_ENOMEM;
  }
  int status = TB_SIM_OK;
  for (int i = 1; i < nb && status == TB_SIM_OK; i++) {
    int k = 0;
    while (k < ns && segments[k].upper != i) k++;
    if (k == ns) status = TB_SIM_EINVAL;
    below[i] = k;
  }
  for (int k = 0; k < ns; k++) lengths[k] = segments[k].length;
  if (status == TB_SIM_OK) status = TB_SIM_EEQUILIBRIUM; /* until it converges */
  double n2 = g0 / R;
  for (int pass = 0; status == TB_SIM_EEQUILIBRIUM && out->compressed < 0 && pass < 2000; pass++) {
    /* Positions along the vertical, CM (or the infinite mass) at 0. */
    s[0] = 0.0;
    for (int i = 1; i < nb; i++) s[i] = s[i - 1] + lengths[below[i]];
    double c = 0.0, W = 0.0;
    for (int i = 0; i < nb; i++) {
      double w = ninf ? (i == inf_body) : bodies[i].mass;
      c += w * s[i];
      W += w;
    }
    c /= W;
    double tmean = 0.0, rmean = 0.0;
    for (int i = 0; i < nb; i++) {
      x[i] = s[i] - c;
      double dv[3] = {x[i], 0, 0}, a[3];
      tb_gravity_tidal(gravity, Rv, dv, a);
      t[i] = a[0];
      double w = ninf ? (i == inf_body) : bodies[i].mass;
      tmean += w * t[i] / W;
      rmean += w * x[i] / W;
    }
    n2 = (g0 - tmean) / (R + rmean);
    out->n2_excess = -(tmean * R + g0 * rmean) / (R * (R + rmean)); /* n2 - g0/R, no cancellation */
    /* Tilted start: the along-line specific force per unit length of a
     * rigid line at (theta, phi) with the given rates, kappa, over its value
     * on the vertical at rest, scales the tensions so that the longitudinal
     * mode starts at rest (quasi-static stretch). */
    const double w = sqrt(n2 * (1.0 + orbit->eccentricity)), cp = cos(at->phi), ct = cos(at->theta);
    const double kappa = at->phi_rate * at->phi_rate + cp * cp * (at->theta_rate + w) * (at->theta_rate + w) +
                         n2 * (3.0 * cp * cp * ct * ct - 1.0);
    const double scale = kappa / (w * w + 2.0 * n2);
    out->scale = scale;
    /* An unstretched start keeps l0: the pass above gave n^2 for it. */
    if (at->unstretched) {
      status = TB_SIM_OK;
      break;
    }
    double change = 0.0;
    /* Tensions summed from the end that has no infinite mass. */
    bool from_top = !(ninf && inf_body == nb - 1);
    double sum = 0.0;
    for (int step = 0; step < nb - 1; step++) {
      int i = from_top ? nb - 1 - step : step;      /* body whose force is added */
      double f = scale * (t[i] + n2 * x[i] - tmean);
      sum += bodies[i].mass * f;
      const int k = below[from_top ? i : i + 1];
      double T = from_top ? sum : -sum;
      if (!(T > 0)) {
        out->compressed = k;
        break;
      }
      /* a series damper's unit (tb_system_set_series_damper) adds its
       * static deformation T/kd */
      double l = segments[k].length * (1.0 + T / segments[k].EA) +
                 (segments[k].damper_series && segments[k].damper_k > 0 ? T / segments[k].damper_k : 0.0);
      change = fmax(change, fabs(l - lengths[k]) / l);
      lengths[k] = l;
    }
    if (out->compressed < 0 && change <= 4e-16) status = TB_SIM_OK;
  }
  out->n2 = n2;
  free(t);
  free(s);
  free(below);
  return status;
}
