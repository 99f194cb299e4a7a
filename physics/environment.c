/*
 * environment.c - the Working Group's "simple" environment models
 * (docs/environment.md): an exponential atmosphere, the Sun's direction from
 * the Astronomical Almanac's low-precision formula, a cylindrical Earth
 * shadow. Pure functions of their arguments.
 */
#include <math.h>

#include "tb_physics.h"

double tb_exponential_density(double h, double rho0, double h0, double H) { return rho0 * exp(-(h - h0) / H); }

/* Montenbruck and Gill, table 3.8: altitude (km), minimum and maximum
 * density (g/km^3 = 1e-12 kg/m^3), mean solar activity. */
static const double hp_h[50] = {100, 120, 130, 140, 150, 160, 170, 180, 190, 200, 210, 220, 230, 240, 250, 260, 270,
                                280, 290, 300, 320, 340, 360, 380, 400, 420, 440, 460, 480, 500, 520, 540, 560, 580,
                                600, 620, 640, 660, 680, 700, 720, 740, 760, 780, 800, 840, 880, 920, 960, 1000};
static const double hp_min[50] = {
  4.974e+05, 2.490e+04, 8.377e+03, 3.899e+03, 2.122e+03, 1.263e+03, 8.008e+02, 5.283e+02, 3.617e+02, 2.557e+02,
  1.839e+02, 1.341e+02, 9.949e+01, 7.488e+01, 5.709e+01, 4.403e+01, 3.430e+01, 2.697e+01, 2.139e+01, 1.708e+01,
  1.099e+01, 7.214e+00, 4.824e+00, 3.274e+00, 2.249e+00, 1.558e+00, 1.091e+00, 7.701e-01, 5.474e-01, 3.916e-01,
  2.819e-01, 2.042e-01, 1.488e-01, 1.092e-01, 8.070e-02, 6.012e-02, 4.519e-02, 3.430e-02, 2.632e-02, 2.043e-02,
  1.607e-02, 1.281e-02, 1.036e-02, 8.496e-03, 7.069e-03, 4.680e-03, 3.200e-03, 2.210e-03, 1.560e-03, 1.150e-03};
static const double hp_max[50] = {
  4.974e+05, 2.490e+04, 8.710e+03, 4.059e+03, 2.215e+03, 1.344e+03, 8.758e+02, 6.010e+02, 4.297e+02, 3.162e+02,
  2.396e+02, 1.853e+02, 1.455e+02, 1.157e+02, 9.308e+01, 7.555e+01, 6.182e+01, 5.095e+01, 4.226e+01, 3.526e+01,
  2.511e+01, 1.819e+01, 1.337e+01, 9.955e+00, 7.492e+00, 5.684e+00, 4.355e+00, 3.362e+00, 2.612e+00, 2.042e+00,
  1.605e+00, 1.267e+00, 1.005e+00, 7.997e-01, 6.390e-01, 5.123e-01, 4.121e-01, 3.325e-01, 2.691e-01, 2.185e-01,
  1.779e-01, 1.452e-01, 1.190e-01, 9.776e-02, 8.059e-02, 5.741e-02, 4.210e-02, 3.130e-02, 2.360e-02, 1.810e-02};

double tb_harris_priester_density(double h, const double r[3], double ra, double dec, double n)
{
  const double km = h / 1000.0;
  if (!(km >= hp_h[0] && km <= hp_h[49])) return 0.0;
  int i = 0;
  while (i < 48 && km >= hp_h[i + 1]) i++;
  /* exponential between the table's heights: its local scale heights */
  const double Hmin = (hp_h[i] - hp_h[i + 1]) / log(hp_min[i + 1] / hp_min[i]);
  const double Hmax = (hp_h[i] - hp_h[i + 1]) / log(hp_max[i + 1] / hp_max[i]);
  const double dmin = hp_min[i] * exp((hp_h[i] - km) / Hmin), dmax = hp_max[i] * exp((hp_h[i] - km) / Hmax);
  /* the bulge's apex lags the Sun by 30 deg in right ascension */
  const double lag = 30.0 * M_PI / 180.0;
  const double eb[3] = {cos(dec) * cos(ra + lag), cos(dec) * sin(ra + lag), sin(dec)};
  const double rn = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  const double c2 = fmax(0.0, 0.5 + 0.5 * (r[0] * eb[0] + r[1] * eb[1] + r[2] * eb[2]) / rn); /* cos^2(psi/2) */
  return 1e-12 * (dmin + (dmax - dmin) * pow(c2, 0.5 * n));
}

double tb_julian_date(int year, int month, int day, int hour, int minute, double second)
{
  /* Days from 1970-01-01 of a civil date (H. Hinnant's algorithm), then
   * JD 2440587.5 at that midnight. */
  const int y = year - (month <= 2);
  const int era = (y >= 0 ? y : y - 399) / 400;
  const int yoe = y - era * 400;
  const int doy = (153 * (month + (month > 2 ? -3 : 9)) + 2) / 5 + day - 1;
  const int doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  const double days = (double)era * 146097.0 + doe - 719468.0;
  return 2440587.5 + days + (hour + (minute + second / 60.0) / 60.0) / 24.0;
}

void tb_sun_position(double jd, double u[3], double *au, double ra_dec[2])
{
  /* The Astronomical Almanac (e.g. 2018, p. C5): mean longitude L, mean
   * anomaly g, ecliptic longitude lambda, obliquity eps, distance R. */
  const double deg = M_PI / 180.0, n = jd - TB_JD_J2000;
  const double L = fmod(280.460 + 0.9856474 * n, 360.0);
  const double g = fmod(357.528 + 0.9856003 * n, 360.0) * deg;
  const double lambda = (L + 1.915 * sin(g) + 0.020 * sin(2 * g)) * deg;
  const double eps = (23.439 - 0.0000004 * n) * deg;
  u[0] = cos(lambda);
  u[1] = cos(eps) * sin(lambda);
  u[2] = sin(eps) * sin(lambda);
  if (au) *au = 1.00014 - 0.01671 * cos(g) - 0.00014 * cos(2 * g);
  if (ra_dec) {
    double ra = atan2(u[1], u[0]);
    if (ra < 0) ra += 2 * M_PI;
    ra_dec[0] = ra;
    ra_dec[1] = asin(u[2]);
  }
}

double tb_cylindrical_shadow(const double r[3], const double sun[3], double Re, double width)
{
  const double along = r[0] * sun[0] + r[1] * sun[1] + r[2] * sun[2];
  if (along >= 0) return 1.0; /* on the day side of the terminator plane */
  const double r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
  const double rho = sqrt(fmax(r2 - along * along, 0.0)); /* distance from the shadow's axis */
  if (width <= 0) return rho >= Re ? 1.0 : 0.0;
  /* a smoothstep (C1) from 0 at Re - width/2 to 1 at Re + width/2 */
  const double x = fmin(1.0, fmax(0.0, (rho - Re) / width + 0.5));
  return x * x * (3.0 - 2.0 * x);
}
