/*
 * environment.c - the Working Group's "simple" environment models
 * (docs/environment.md): an exponential atmosphere, the Sun's direction from
 * the Astronomical Almanac's low-precision formula, a cylindrical Earth
 * shadow. Pure functions of their arguments.
 */
#include <math.h>

#include "tb_physics.h"

double tb_exponential_density(double h, double rho0, double h0, double H) { return rho0 * exp(-(h - h0) / H); }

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
