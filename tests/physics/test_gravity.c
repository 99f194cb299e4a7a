/*
 * test_gravity.c - the shared gravity model (physics/tb_physics.h):
 * acceleration = -grad potential, textbook values, the cancellation-free tidal
 * difference against an extended-precision reference, and the gradient
 * (Jacobian) against differences of the acceleration.
 */
#include "physics_test.h"

#include "tb_physics.h"

/* A model with the pole left at its default (+z). */
static tb_gravity model(double J2, double J3, double J4)
{
  const tb_gravity g = {.mu = T_MU, .Re = T_RE, .J2 = J2, .J3 = J3, .J4 = J4};
  return g;
}

static const tb_gravity point_mass = {.mu = T_MU, .Re = T_RE};

/* Points at r = 7e6 m and several latitudes (deg) and longitudes. */
static void point_at(double r, double lat_deg, double lon_deg, double p[3])
{
  const double lat = lat_deg * M_PI / 180, lon = lon_deg * M_PI / 180;
  p[0] = r * cos(lat) * cos(lon);
  p[1] = r * cos(lat) * sin(lon);
  p[2] = r * sin(lat);
}

static const double latitudes[] = {0.0, 12.5, -27.0, 45.0, -63.0, 80.0, 89.5};
#define NLAT (sizeof latitudes / sizeof latitudes[0])

/* ---- an independent extended-precision model ----
 * U = -mu/r + sum_n mu J_n Re^n P_n(s) / r^(n+1), s = z/r, so that
 * -grad U_n = -mu J_n Re^n [-(n+1) P_n x_i / r^(n+3) + P_n'(s) (delta_i3 / r - z x_i / r^3) / r^(n+1)].
 * Written from the Legendre polynomials, not from the simulator's
 * expanded formulas, so that a wrong coefficient there shows up. */
typedef long double ld;

static void legendre(int n, ld s, ld *P, ld *dP)
{
  switch (n) {
  case 2: *P = (3 * s * s - 1) / 2; *dP = 3 * s; break;
  case 3: *P = (5 * s * s * s - 3 * s) / 2; *dP = (15 * s * s - 3) / 2; break;
  default: *P = (35 * s * s * s * s - 30 * s * s + 3) / 8; *dP = (35 * s * s * s - 15 * s) / 2; break;
  }
}

/* The model's pole (all zeros: +z). */
static void pole_of(const tb_gravity *g, ld p[3])
{
  const bool unset = g->pole[0] == 0 && g->pole[1] == 0 && g->pole[2] == 0;
  for (int i = 0; i < 3; i++) p[i] = unset ? (i == 2) : g->pole[i];
}

/* s = r.p / r, ds/dr_i = p_i / r - (r.p) r_i / r^3. */
static void zonal_ref(const tb_gravity *g, const ld r[3], ld a[3])
{
  const ld J[5] = {0, 0, g->J2, g->J3, g->J4};
  ld p[3];
  pole_of(g, p);
  const ld rn = sqrtl(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]), z = r[0] * p[0] + r[1] * p[1] + r[2] * p[2];
  const ld s = z / rn;
  a[0] = a[1] = a[2] = 0;
  for (int n = 2; n <= 4; n++) {
    if (J[n] == 0) continue;
    ld P, dP;
    legendre(n, s, &P, &dP);
    const ld c = (ld)g->mu * J[n] * powl(g->Re, n), rp = powl(rn, n + 1);
    for (int i = 0; i < 3; i++) {
      const ld ds = p[i] / rn - z * r[i] / (rn * rn * rn);
      const ld grad = c * (-(n + 1) * P * r[i] / (rp * rn * rn) + dP * ds / rp);
      a[i] -= grad;
    }
  }
}

/* Point-mass tidal difference -mu [(R + d)/|R + d|^3 - R/R^3] in long double
 * without cancellation: |R + d|^-3 = R^-3 (1 + q)^-1.5, q = (2 R.d + d.d)/R^2,
 * and (1 + q)^-1.5 - 1 = expm1(-1.5 log1p(q)). */
static void tidal_ref(const tb_gravity *g, const double R[3], const double d[3], ld a[3])
{
  const ld R2 = (ld)R[0] * R[0] + (ld)R[1] * R[1] + (ld)R[2] * R[2];
  const ld Rd = (ld)R[0] * d[0] + (ld)R[1] * d[1] + (ld)R[2] * d[2];
  const ld dd = (ld)d[0] * d[0] + (ld)d[1] * d[1] + (ld)d[2] * d[2];
  const ld q = (2 * Rd + dd) / R2, R3 = R2 * sqrtl(R2);
  const ld f = powl(1 + q, -1.5L), m = expm1l(-1.5L * log1pl(q));
  ld zr[3] = {0, 0, 0};
  if (tb_gravity_has_zonal(g)) {
    const ld rr[3] = {(ld)R[0] + d[0], (ld)R[1] + d[1], (ld)R[2] + d[2]}, r0[3] = {R[0], R[1], R[2]};
    ld a1[3], a0[3];
    zonal_ref(g, rr, a1);
    zonal_ref(g, r0, a0);
    for (int i = 0; i < 3; i++) zr[i] = a1[i] - a0[i];
  }
  for (int i = 0; i < 3; i++) a[i] = -(ld)g->mu * (d[i] * f / R3 + R[i] * m / R3) + zr[i];
}

/* ---- acceleration and potential ---- */

Test(gravity, has_zonal)
{
  cr_assert(!tb_gravity_has_zonal(&point_mass));
  tb_gravity g = point_mass;
  g.J3 = T_J3;
  cr_assert(tb_gravity_has_zonal(&g));
  g = point_mass;
  g.J4 = T_J4;
  cr_assert(tb_gravity_has_zonal(&g));
}

Test(gravity, point_mass_is_mu_over_r_squared)
{
  for (size_t k = 0; k < NLAT; k++) {
    double p[3], a[3];
    point_at(7e6, latitudes[k], 33.0 * (double)k - 100.0, p);
    tb_gravity_acceleration(&point_mass, p, a);
    const double r = norm3(p);
    /* A handful of correctly rounded operations: 4 ulp. */
    assert_rel(norm3(a), T_MU / (r * r), 4 * DBL_EPSILON);
    for (int i = 0; i < 3; i++) assert_rel(a[i], -T_MU * p[i] / (r * r * r), 4 * DBL_EPSILON);
    /* potential -mu/r, one division: 2 ulp */
    assert_rel(tb_gravity_potential(&point_mass, p), -T_MU / r, 2 * DBL_EPSILON);
  }
  /* on an axis the value is mu/r^2 to the last bit but one */
  const double p[3] = {7e6, 0, 0};
  double a[3];
  tb_gravity_acceleration(&point_mass, p, a);
  assert_rel(a[0], -T_MU / (7e6 * 7e6), 2 * DBL_EPSILON);
  cr_assert(a[1] == 0 && a[2] == 0, "off-axis components %g %g must be exactly 0", a[1], a[2]);
}

Test(gravity, j2_textbook_equator_and_pole)
{
  const tb_gravity g = model(T_J2, 0, 0);
  const double r = 7e6, q = T_RE / r;
  /* Equator: a_r = -mu/r^2 (1 + 1.5 J2 (Re/r)^2), no other component. */
  double p[3] = {r, 0, 0}, a[3], a0[3];
  tb_gravity_acceleration(&g, p, a);
  tb_gravity_acceleration(&point_mass, p, a0);
  /* sum of two terms each a few roundings: 4 ulp */
  assert_rel(a[0], -T_MU / (r * r) * (1 + 1.5 * T_J2 * q * q), 4 * DBL_EPSILON);
  cr_assert(a[1] == 0 && a[2] == 0);
  /* the extra term alone: a - a0 keeps ~13 digits of the 1e-2 m/s^2 term
   * (the ulp of 8 m/s^2 is 1.8e-15): 1e-12 relative */
  assert_rel(a[0] - a0[0], -T_MU / (r * r) * 1.5 * T_J2 * q * q, 1e-12);
  /* an equatorial point off the axes: the same radial value, purely radial */
  point_at(r, 0.0, 141.0, p);
  tb_gravity_acceleration(&g, p, a);
  assert_rel(norm3(a), T_MU / (r * r) * (1 + 1.5 * T_J2 * q * q), 4 * DBL_EPSILON);
  cr_assert(a[2] == 0, "a_z = %g at the equator", a[2]);
  /* Pole: a_r = -mu/r^2 (1 - 3 J2 (Re/r)^2). */
  const double pole[3] = {0, 0, r};
  tb_gravity_acceleration(&g, pole, a);
  assert_rel(a[2], -T_MU / (r * r) * (1 - 3 * T_J2 * q * q), 4 * DBL_EPSILON);
  cr_assert(a[0] == 0 && a[1] == 0);
}

/* -(U(p + h e_i) - U(p - h e_i)) / (2h) against a_i. */
static void check_gradient_of_potential(const tb_gravity *g, double h, double extra_tol,
                                        const char *label)
{
  for (size_t k = 0; k < NLAT; k++) {
    double p[3], a[3];
    point_at(7e6, latitudes[k], 17.0 + 40.0 * (double)k, p);
    tb_gravity_acceleration(g, p, a);
    const double U = fabs(tb_gravity_potential(g, p)), r = norm3(p);
    /* Rounding: U (~6e7 J/kg) is good to a few ulp, 4 eps U each; the
     * difference divided by 2h gives 4 eps U / h. Truncation: h^2/6 |U'''|,
     * |U'''| <= 6 mu/r^4 (1 + zonal) < 12 mu/r^4. */
    const double tol = 4 * DBL_EPSILON * U / h + h * h / 6 * 12 * g->mu / (r * r * r * r) + extra_tol;
    for (int i = 0; i < 3; i++) {
      double pp[3] = {p[0], p[1], p[2]}, pm[3] = {p[0], p[1], p[2]};
      pp[i] += h;
      pm[i] -= h;
      const double fd = -(tb_gravity_potential(g, pp) - tb_gravity_potential(g, pm)) / (pp[i] - pm[i]);
      cr_assert(fabs(fd - a[i]) <= tol, "%s, lat %g, component %d: -dU/dx = %.15e, a = %.15e (diff %.3e > %.3e)",
                label, latitudes[k], i, fd, a[i], fabs(fd - a[i]), tol);
    }
  }
}

Test(gravity, accel_is_minus_grad_potential_earth)
{
  /* h = 1 m: the rounding term 4 eps U / h = 5e-8 m/s^2 dominates; truncation
   * is 2e-13. That resolves the J2 term (1e-2 m/s^2) to 5e-6 and J3, J4
   * (~2e-5) to a few 1e-3: enough to catch a wrong formula, and the
   * Legendre reference and exaggerated-J tests below pin them down further. */
  const double h = 1.0;
  check_gradient_of_potential(&point_mass, h, 0, "point mass");
  const tb_gravity j2 = model(T_J2, 0, 0), j3 = model(0, T_J3, 0), j4 = model(0, 0, T_J4),
                         all = model(T_J2, T_J3, T_J4);
  check_gradient_of_potential(&j2, h, 0, "J2");
  check_gradient_of_potential(&j3, h, 0, "J3");
  check_gradient_of_potential(&j4, h, 0, "J4");
  check_gradient_of_potential(&all, h, 0, "J2+J3+J4");
}

Test(gravity, accel_is_minus_grad_potential_exaggerated_zonal)
{
  /* The formulas are linear in each J_n: with J_n of order 0.1 every zonal
   * term is comparable to the central one, so the same 1 m differences check
   * each term to ~1e-8 of itself. */
  const tb_gravity j2 = model(0.3, 0, 0), j3 = model(0, 0.2, 0), j4 = model(0, 0, 0.1),
                         all = model(0.3, -0.2, 0.1);
  check_gradient_of_potential(&j2, 1.0, 0, "J2 = 0.3");
  check_gradient_of_potential(&j3, 1.0, 0, "J3 = 0.2");
  check_gradient_of_potential(&j4, 1.0, 0, "J4 = 0.1");
  check_gradient_of_potential(&all, 1.0, 0, "J2, J3, J4 = 0.3, -0.2, 0.1");
}

Test(gravity, zonal_terms_match_legendre_reference)
{
  /* Each zonal term alone: a(J_n) - a(point mass) against the long double
   * Legendre form. The difference carries the rounding of the 8 m/s^2 total,
   * 2 ulp = 3.6e-15 m/s^2; the zonal expression itself a few eps of its
   * size (8 eps). */
  const tb_gravity models[] = {model(T_J2, 0, 0), model(0, T_J3, 0), model(0, 0, T_J4),
                                     model(T_J2, T_J3, T_J4)};
  for (size_t m = 0; m < sizeof models / sizeof models[0]; m++)
    for (size_t k = 0; k < NLAT; k++) {
      double p[3], a[3], a0[3];
      point_at(7e6, latitudes[k], -71.0 + 23.0 * (double)k, p);
      tb_gravity_acceleration(&models[m], p, a);
      tb_gravity_acceleration(&point_mass, p, a0);
      const ld pl[3] = {p[0], p[1], p[2]};
      ld z[3];
      zonal_ref(&models[m], pl, z);
      const double zn = sqrt((double)(z[0] * z[0] + z[1] * z[1] + z[2] * z[2]));
      cr_assert(zn > 0);
      for (int i = 0; i < 3; i++) {
        const double tol = 4 * DBL_EPSILON * norm3(a0) + 8 * DBL_EPSILON * zn;
        cr_assert(fabs((a[i] - a0[i]) - (double)z[i]) <= tol,
                  "model %zu, lat %g, component %d: zonal %.15e, reference %.15e (diff %.3e > %.3e)", m,
                  latitudes[k], i, a[i] - a0[i], (double)z[i], fabs((a[i] - a0[i]) - (double)z[i]), tol);
      }
    }
}

/* ---- tidal difference ---- */

static const double tidal_R[3] = {4.1e6, -3.7e6, 3.9e6}; /* |R| = 6.77e6 m, latitude 35 deg */

static void tidal_dirs(double d[4][3])
{
  /* radial, along a horizontal, along another horizontal, oblique */
  const double r = norm3(tidal_R);
  for (int i = 0; i < 3; i++) d[0][i] = tidal_R[i] / r;
  const double e1[3] = {tidal_R[1], -tidal_R[0], 0}; /* horizontal, east-west */
  const double n1 = norm3(e1);
  for (int i = 0; i < 3; i++) d[1][i] = e1[i] / n1;
  double e2[3] = {d[0][1] * d[1][2] - d[0][2] * d[1][1], d[0][2] * d[1][0] - d[0][0] * d[1][2],
                  d[0][0] * d[1][1] - d[0][1] * d[1][0]};
  for (int i = 0; i < 3; i++) d[2][i] = e2[i];
  const double o[3] = {0.48, -0.6, 0.64}; /* unit */
  for (int i = 0; i < 3; i++) d[3][i] = o[i];
}

static double rel_vec_err(const double a[3], const ld ref[3])
{
  ld e = 0, n = 0;
  for (int i = 0; i < 3; i++) {
    e += (a[i] - ref[i]) * (a[i] - ref[i]);
    n += ref[i] * ref[i];
  }
  return (double)sqrtl(e / n);
}

Test(gravity, tidal_point_mass_matches_extended_reference)
{
  double dirs[4][3], worst = 0, best_plain = INFINITY;
  tidal_dirs(dirs);
  for (int k = 0; k < 4; k++)
    for (double mag = 1e-3; mag <= 1.0001e5; mag *= 10) {
      double d[3], a[3];
      for (int i = 0; i < 3; i++) d[i] = mag * dirs[k][i];
      tb_gravity_tidal(&point_mass, tidal_R, d, a);
      ld ref[3];
      tidal_ref(&point_mass, tidal_R, d, ref);
      /* Encke's form has no cancellation of large terms: about ten rounded
       * operations (two square roots among them), and its two terms (d/r^3
       * and the R term) cancel at most by a factor 3 (radial: 1 - 3 = -2),
       * so at most ~30 eps = 7e-15: bound 1e-14 (measured 4e-16). The
       * reference is good to ~1e-18. */
      const double e = rel_vec_err(a, ref);
      worst = fmax(worst, e);
      cr_assert(e <= 1e-14, "dir %d, |d| = %g m: relative error %.3e > 1e-14", k, mag, e);
      /* plain double subtraction g(R + d) - g(R): R + d loses the low bits of
       * d (ulp of 7e6 m is 9e-10 m) and the 9 m/s^2 values cancel; at 1 mm
       * that is ~1e-6 relative. Show that it is far worse below 1 m. */
      if (mag <= 1.0) {
        double rr[3], g1[3], g0[3], plain[3];
        for (int i = 0; i < 3; i++) rr[i] = tidal_R[i] + d[i];
        tb_gravity_acceleration(&point_mass, rr, g1);
        tb_gravity_acceleration(&point_mass, tidal_R, g0);
        for (int i = 0; i < 3; i++) plain[i] = g1[i] - g0[i];
        const double ep = rel_vec_err(plain, ref);
        best_plain = fmin(best_plain, ep * mag);
        /* at 1 m the lost digits are ~7e6 / 1 of 1e-16: > 1e-11 expected;
         * scaled for smaller d */
        cr_assert(ep > 1e-12 / mag && ep > 1000 * e,
                  "dir %d, |d| = %g m: plain subtraction error %.3e should be far worse than %.3e", k, mag, ep, e);
      }
    }
  cr_log_info("tidal, point mass: worst relative error %.2e; plain subtraction at least %.2e m / |d|", worst, best_plain);
  /* d = 0: exactly no tidal acceleration */
  const double z[3] = {0, 0, 0};
  double a[3];
  tb_gravity_tidal(&point_mass, tidal_R, z, a);
  cr_assert(a[0] == 0 && a[1] == 0 && a[2] == 0, "tidal(R, 0) = %g %g %g", a[0], a[1], a[2]);
}

Test(gravity, tidal_point_mass_textbook_small_offset)
{
  /* Radial d: +2 n^2 d outward; horizontal: -n^2 d (first order, error
   * O(d/R) = 1.5e-7 relative at 1 km). */
  const double R[3] = {7e6, 0, 0}, n2 = T_MU / (7e6 * 7e6 * 7e6), d = 1000.0;
  double a[3];
  const double dr[3] = {d, 0, 0}, dt[3] = {0, d, 0}, dn[3] = {0, 0, d};
  tb_gravity_tidal(&point_mass, R, dr, a);
  /* next term: -3 n^2 d^2 / R relative to 2 n^2 d: 1.5 d/R = 2.1e-4 */
  assert_rel(a[0], 2 * n2 * d, 2.5e-4);
  cr_assert(a[1] == 0 && a[2] == 0);
  tb_gravity_tidal(&point_mass, R, dt, a);
  /* next term: 1.5 (d/R)^2 = 3e-8 relative */
  assert_rel(a[1], -n2 * d, 5e-8);
  tb_gravity_tidal(&point_mass, R, dn, a);
  assert_rel(a[2], -n2 * d, 5e-8);
}

Test(gravity, tidal_with_zonal_matches_extended_reference)
{
  const tb_gravity g = model(T_J2, T_J3, T_J4);
  double dirs[4][3], a0[3], az[3];
  tidal_dirs(dirs);
  tb_gravity_acceleration(&g, tidal_R, a0);
  tb_gravity_acceleration(&point_mass, tidal_R, az);
  const double zonal = diff3(a0, az); /* size of the zonal acceleration, ~1e-2 m/s^2 */
  for (int k = 0; k < 4; k++)
    for (double mag = 1e-3; mag <= 1.0001e5; mag *= 10) {
      double d[3], a[3];
      for (int i = 0; i < 3; i++) d[i] = mag * dirs[k][i];
      tb_gravity_tidal(&g, tidal_R, d, a);
      ld ref[3];
      tidal_ref(&g, tidal_R, d, ref);
      /* The zonal part is differenced plainly (gravity.c): its two ~1e-2 m/s^2
       * values each carry ~2 ulp, 4 eps |a_zonal| = 1e-17 m/s^2 absolute,
       * on top of the central term's 1e-14 relative. (At 1 mm that absolute
       * floor is ~1e-9 of the tidal acceleration; at tether scales, >= 10 m,
       * below 1e-12.) */
      ld en = 0, rn = 0;
      for (int i = 0; i < 3; i++) {
        en += (a[i] - ref[i]) * (a[i] - ref[i]);
        rn += ref[i] * ref[i];
      }
      const double err = (double)sqrtl(en), tol = 1e-14 * (double)sqrtl(rn) + 4 * DBL_EPSILON * zonal;
      cr_assert(err <= tol, "dir %d, |d| = %g m: error %.3e > %.3e (|tidal| %.3e)", k, mag, err, tol,
                (double)sqrtl(rn));
    }
}

/* ---- gradient ---- */

static void check_gradient(const tb_gravity *g, const char *label)
{
  for (size_t k = 0; k < NLAT; k++) {
    double p[3], G[9], a[3];
    point_at(7e6, latitudes[k], 55.0 - 31.0 * (double)k, p);
    tb_gravity_gradient(g, p, G);
    tb_gravity_acceleration(g, p, a);
    const double r = norm3(p), h = 10.0;
    /* size of the largest single term of the gradient: 2 mu/r^3 for the
     * point mass, at most ~30 J_n mu/r^3 for a zonal one (n <= 4, Re < r) */
    const double gmax = g->mu / (r * r * r) * (2 + 30 * (fabs(g->J2) + fabs(g->J3) + fabs(g->J4)));
    /* Rounding: each component of a (<= |a|, ~8 m/s^2) to 2 ulp, 4 eps |a| / (2h);
     * truncation h^2/6 |a'''| with |a'''| <= 24 mu/r^5 (1 + zonal) < 48 mu/r^5.
     * For the exaggerated-J models |a| bounds the terms the same way. */
    const double tol = 4 * DBL_EPSILON * norm3(a) / (2 * h) * 2 + h * h / 6 * 48 * g->mu / pow(r, 5) * 4;
    for (int j = 0; j < 3; j++) {
      double pp[3] = {p[0], p[1], p[2]}, pm[3] = {p[0], p[1], p[2]}, ap[3], am[3];
      pp[j] += h;
      pm[j] -= h;
      tb_gravity_acceleration(g, pp, ap);
      tb_gravity_acceleration(g, pm, am);
      for (int i = 0; i < 3; i++) {
        const double fd = (ap[i] - am[i]) / (pp[j] - pm[j]);
        cr_assert(fabs(fd - G[3 * i + j]) <= tol,
                  "%s, lat %g: G[%d][%d] = %.15e, differences %.15e (diff %.3e > %.3e)", label, latitudes[k], i,
                  j, G[3 * i + j], fd, fabs(fd - G[3 * i + j]), tol);
      }
    }
    /* A potential field: the gradient is symmetric (Hessian of U), and
     * outside the planet U is harmonic, so the trace is zero. Both to a few
     * roundings of the largest term (the complex step is exact). */
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < i; j++)
        cr_assert(fabs(G[3 * i + j] - G[3 * j + i]) <= 8 * DBL_EPSILON * gmax, "%s, lat %g: G not symmetric (%d,%d): %.3e",
                  label, latitudes[k], i, j, G[3 * i + j] - G[3 * j + i]);
    const double tr = G[0] + G[4] + G[8];
    cr_assert(fabs(tr) <= 16 * DBL_EPSILON * gmax, "%s, lat %g: trace %.3e, not 0 (Laplace)", label, latitudes[k], tr);
  }
}

Test(gravity, gradient_matches_differences_of_accel)
{
  check_gradient(&point_mass, "point mass");
  const tb_gravity all = model(T_J2, T_J3, T_J4);
  check_gradient(&all, "J2+J3+J4");
  /* exaggerated: each zonal term's gradient large enough that the
   * differences resolve it to ~1e-9 of itself */
  const tb_gravity big = model(0.3, -0.2, 0.1), b3 = model(0, 0.2, 0), b4 = model(0, 0, 0.1);
  check_gradient(&big, "J2, J3, J4 = 0.3, -0.2, 0.1");
  check_gradient(&b3, "J3 = 0.2");
  check_gradient(&b4, "J4 = 0.1");
}

Test(gravity, gradient_point_mass_closed_form)
{
  /* On the x axis: diag(2, -1, -1) mu/r^3, to 4 ulp. */
  const double p[3] = {7e6, 0, 0};
  double G[9];
  tb_gravity_gradient(&point_mass, p, G);
  const double n2 = T_MU / (7e6 * 7e6 * 7e6);
  assert_rel(G[0], 2 * n2, 4 * DBL_EPSILON);
  assert_rel(G[4], -n2, 4 * DBL_EPSILON);
  assert_rel(G[8], -n2, 4 * DBL_EPSILON);
  for (int i = 0; i < 9; i++)
    if (i % 4) cr_assert(G[i] == 0, "G[%d] = %g off the diagonal", i, G[i]);
}

/* ---- a tilted pole ---- */

/* Orthonormal Q = [e1 e2 p] with third column the pole p. */
static void frame_of_pole(const double p[3], double e1[3], double e2[3])
{
  const double x[3] = {1, 0, 0};
  double c[3] = {p[1] * x[2] - p[2] * x[1], p[2] * x[0] - p[0] * x[2], p[0] * x[1] - p[1] * x[0]};
  const double n = norm3(c);
  for (int i = 0; i < 3; i++) e1[i] = c[i] / n;
  e2[0] = p[1] * e1[2] - p[2] * e1[1];
  e2[1] = p[2] * e1[0] - p[0] * e1[2];
  e2[2] = p[0] * e1[1] - p[1] * e1[0];
}

Test(gravity, tilted_pole_is_rotated_field)
{
  /* A model whose pole is p gives at r the +z model's values at Q^T r,
   * rotated back: U_p(r) = U_z(Q^T r), a_p(r) = Q a_z(Q^T r), G_p = Q G_z Q^T. */
  const double pole[3] = {0.36, -0.48, 0.8}; /* unit */
  double e1[3], e2[3];
  frame_of_pole(pole, e1, e2);
  tb_gravity gp = model(T_J2, T_J3, T_J4), gz = model(T_J2, T_J3, T_J4);
  for (int i = 0; i < 3; i++) gp.pole[i] = pole[i];
  for (size_t k = 0; k < NLAT; k++) {
    double r[3], rz[3];
    point_at(7e6, latitudes[k], 10.0 + 47.0 * (double)k, r);
    /* r' = Q^T r */
    rz[0] = e1[0] * r[0] + e1[1] * r[1] + e1[2] * r[2];
    rz[1] = e2[0] * r[0] + e2[1] * r[1] + e2[2] * r[2];
    rz[2] = pole[0] * r[0] + pole[1] * r[1] + pole[2] * r[2];
    /* rotations cost a few roundings of the 7e6 m coordinates and of the
     * 8 m/s^2 acceleration: 16 eps of the magnitudes */
    const double U = tb_gravity_potential(&gp, r), Uz = tb_gravity_potential(&gz, rz);
    cr_assert(fabs(U - Uz) <= 16 * DBL_EPSILON * fabs(U), "lat %g: U %.17g vs %.17g", latitudes[k], U, Uz);
    double a[3], az[3], G[9], Gz[9];
    tb_gravity_acceleration(&gp, r, a);
    tb_gravity_acceleration(&gz, rz, az);
    tb_gravity_gradient(&gp, r, G);
    tb_gravity_gradient(&gz, rz, Gz);
    double gmax = 0;
    for (int i = 0; i < 9; i++) gmax = fmax(gmax, fabs(G[i]));
    const double *Q[3] = {e1, e2, pole}; /* columns */
    for (int i = 0; i < 3; i++) {
      const double back = Q[0][i] * az[0] + Q[1][i] * az[1] + Q[2][i] * az[2];
      cr_assert(fabs(a[i] - back) <= 16 * DBL_EPSILON * norm3(a), "lat %g, a[%d]: %.17g vs rotated %.17g", latitudes[k],
                i, a[i], back);
      for (int j = 0; j < 3; j++) {
        double rot = 0;
        for (int u = 0; u < 3; u++)
          for (int v = 0; v < 3; v++) rot += Q[u][i] * Gz[3 * u + v] * Q[v][j];
        cr_assert(fabs(G[3 * i + j] - rot) <= 16 * DBL_EPSILON * gmax, "lat %g, G[%d][%d]: %.17g vs rotated %.17g",
                  latitudes[k], i, j, G[3 * i + j], rot);
      }
    }
    /* and the independent Legendre form, evaluated with the tilted pole
     * (zonal part: 4 eps of the total, 8 eps of itself, as above) */
    double a0[3];
    tb_gravity_acceleration(&point_mass, r, a0);
    const ld rl[3] = {r[0], r[1], r[2]};
    ld zr[3];
    zonal_ref(&gp, rl, zr);
    const double zn = (double)sqrtl(zr[0] * zr[0] + zr[1] * zr[1] + zr[2] * zr[2]);
    for (int i = 0; i < 3; i++)
      cr_assert(fabs((a[i] - a0[i]) - (double)zr[i]) <= 4 * DBL_EPSILON * norm3(a0) + 8 * DBL_EPSILON * zn,
                "lat %g, zonal[%d]: %.17g vs reference %.17Lg", latitudes[k], i, a[i] - a0[i], zr[i]);
  }
}

Test(gravity, tilted_pole_tidal_and_gradient)
{
  /* The simulator's own use: pole (0, sin i, cos i) for inclination i. */
  const double inc = 51.6 * M_PI / 180;
  tb_gravity g = model(T_J2, T_J3, T_J4);
  g.pole[1] = sin(inc);
  g.pole[2] = cos(inc);
  check_gradient(&g, "tilted pole, J2+J3+J4");
  double dirs[4][3], a0[3], az[3];
  tidal_dirs(dirs);
  tb_gravity_acceleration(&g, tidal_R, a0);
  tb_gravity_acceleration(&point_mass, tidal_R, az);
  const double zonal = diff3(a0, az);
  for (int k = 0; k < 4; k++)
    for (double mag = 1e-2; mag <= 1.0001e4; mag *= 100) {
      double d[3], a[3];
      for (int i = 0; i < 3; i++) d[i] = mag * dirs[k][i];
      tb_gravity_tidal(&g, tidal_R, d, a);
      ld ref[3];
      tidal_ref(&g, tidal_R, d, ref);
      ld en = 0, rn = 0;
      for (int i = 0; i < 3; i++) {
        en += (a[i] - ref[i]) * (a[i] - ref[i]);
        rn += ref[i] * ref[i];
      }
      /* as in tidal_with_zonal_matches_extended_reference */
      const double err = (double)sqrtl(en), tol = 1e-14 * (double)sqrtl(rn) + 4 * DBL_EPSILON * zonal;
      cr_assert(err <= tol, "dir %d, |d| = %g m: error %.3e > %.3e", k, mag, err, tol);
    }
}

/* ---- tidal potential ---- */

/* Point-mass U(R + d) - U(R) - grad U(R).d in long double without
 * cancellation: -mu/R [(1 + q)^-1/2 - 1 + R.d/R^2], q = (2 R.d + d.d)/R^2.
 * The binomial series (1 + q)^-1/2 = sum_k c_k q^k, c_k = c_{k-1} (1/2 - k)/k,
 * has -q/2 + R.d/R^2 = -d.d/(2 R^2) exactly, so the first-order parts cancel
 * symbolically: -mu/R [-d.d/(2 R^2) + sum_{k>=2} c_k q^k]. |q| < 1e-2 here:
 * 20 terms reach 1e-40. */
static ld tidal_potential_ref(const double R[3], const double d[3])
{
  const ld R2 = (ld)R[0] * R[0] + (ld)R[1] * R[1] + (ld)R[2] * R[2];
  const ld Rd = (ld)R[0] * d[0] + (ld)R[1] * d[1] + (ld)R[2] * d[2];
  const ld dd = (ld)d[0] * d[0] + (ld)d[1] * d[1] + (ld)d[2] * d[2];
  const ld q = (2 * Rd + dd) / R2;
  ld c = -0.5L, qk = q, sum = -dd / (2 * R2);
  for (int k = 2; k <= 20; k++) {
    c *= (0.5L - k) / k;
    qk *= q;
    sum += c * qk;
  }
  return -(ld)T_MU / sqrtl(R2) * sum;
}

Test(gravity, tidal_potential_point_mass_against_extended_precision)
{
  const double R[3] = {T_RE + 300e3, 0, 0};
  double worst = 0;
  /* offsets from 1 m to 20 km in every direction: the quadrupole n^2 d^2
   * scale, 1e-6 to 5e2 J/kg */
  for (int k = 0; k <= 8; k++)
    for (int dir = 0; dir < 6; dir++) {
      const double len = pow(10.0, 0.5 * k) * (k == 8 ? 2.0 : 1.0);
      const double u[6][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-0.6, 0.8, 0}, {0.48, 0.6, 0.64}, {-1, 0, 0}};
      const double d[3] = {len * u[dir][0], len * u[dir][1], len * u[dir][2]};
      const ld ref = tidal_potential_ref(R, d);
      const double got = tb_gravity_tidal_potential(&point_mass, R, d);
      worst = fmax(worst, (double)(fabsl(got - ref) / fabsl(ref)));
    }
  cr_log_info("tidal potential, point mass: worst relative error %.3g", worst);
  /* a handful of roundings of the second-order terms */
  assert_le("relative error", worst, 1e-14);
}

/* Its gradient in d is minus the tidal acceleration, with zonal terms too:
 * grad_d [U(R + d) - U(R) - grad U(R).d] = -(a(R + d) - a(R)). */
Test(gravity, tidal_potential_gradient_is_the_tidal_acceleration)
{
  const tb_gravity models[] = {point_mass, model(T_J2, T_J3, T_J4)};
  double R[3];
  point_at(T_RE + 400e3, 30.0, 20.0, R);
  for (size_t m = 0; m < 2; m++) {
    const double d[3] = {3000.0, -4000.0, 1200.0};
    double a[3];
    tb_gravity_tidal(&models[m], R, d, a);
    for (int j = 0; j < 3; j++) {
      const double h = 1.0; /* central differences of a quadratic-ish function: error ~ h^2 U''' */
      double dp[3] = {d[0], d[1], d[2]}, dm[3] = {d[0], d[1], d[2]};
      dp[j] += h;
      dm[j] -= h;
      const double g = (tb_gravity_tidal_potential(&models[m], R, dp) - tb_gravity_tidal_potential(&models[m], R, dm)) / (2 * h);
      /* the difference quotient: U''' h^2 ~ n^2/R h^2 ~ 2e-13 m/s^2 truncation, and the
       * rounding of two ~40 J/kg values over 2 h, ~1e-14 */
      cr_assert(fabs(g + a[j]) <= 1e-9 * norm3(a), "model %zu, component %d: gradient %.17g, -tidal %.17g", m, j, g,
                -a[j]);
    }
  }
}

/* Zero at zero offset, and second order: halving d quarters it. */
Test(gravity, tidal_potential_is_second_order)
{
  const tb_gravity g = model(T_J2, T_J3, T_J4);
  double R[3];
  point_at(T_RE + 300e3, -40.0, 75.0, R);
  const double zero[3] = {0, 0, 0};
  cr_assert_eq(tb_gravity_tidal_potential(&g, R, zero), 0.0);
  const double d[3] = {800.0, 300.0, -500.0}, h[3] = {400.0, 150.0, -250.0};
  const double ratio = tb_gravity_tidal_potential(&g, R, d) / tb_gravity_tidal_potential(&g, R, h);
  /* 4 (1 + O(d/R)): the third-order (octupole) term is d/R = 1.4e-4 of the second */
  assert_rel(ratio, 4.0, 1e-3);
}
