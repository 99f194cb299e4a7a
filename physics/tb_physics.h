/*
 * tb_physics.h - the physics shared by the simulator and the checks: the
 * Earth constants of the suite and a planet's gravity (point mass plus the
 * zonal terms J2, J3, J4).
 *
 * Pure functions of their arguments: no state, no allocation, no errors
 * (callers validate their inputs: mu > 0, Re > 0, finite J_n, r != 0).
 * Thread-safe. SI units. Evaluated without the cancellations that cost a
 * tether simulation its precision (docs/simulator.md, "Equations and
 * precision"): tidal differences g(R + d) - g(R) and U(R + d) - U(R) are
 * formed from d, never as the difference of two 9 m/s^2 or 6e7 J/kg values.
 */
#ifndef TB_PHYSICS_H
#define TB_PHYSICS_H

#include "tb_version.h" /* TB_VERSION_*, tb_version() */

#ifdef __cplusplus
extern "C" {
#endif

/* Earth, as every built-in case states it (docs/cases.md). */
#define TB_EARTH_MU       3.986004418e14   /* m^3/s^2 */
#define TB_EARTH_RADIUS   6378137.0        /* m, equatorial; reference radius of the zonal terms */
#define TB_EARTH_J2       1.08262668e-3
#define TB_EARTH_J3      -2.53265649e-6
#define TB_EARTH_J4      -1.61962159e-6
#define TB_EARTH_ROTATION 7.2921150e-5     /* rad/s */

/*
 * A planet's field: U(r) = -mu/r [1 - sum_n J_n (Re/r)^n P_n(sin lat)],
 * n = 2, 3, 4, latitude from the equator normal to `pole`. pole is the unit
 * vector of the planet's axis on the axes of r; all zeros means +z.
 */
typedef struct {
  double mu;        /* m^3/s^2 */
  double Re;        /* reference radius of the zonal terms, m */
  double J2, J3, J4;
  double pole[3];
} tb_gravity;

/* Whether any zonal term is non-zero. */
int tb_gravity_has_zonal(const tb_gravity *g);

/* Potential per unit mass U(r), J/kg (a = -grad U). */
double tb_gravity_potential(const tb_gravity *g, const double r[3]);

/* Acceleration a(r) = -grad U, m/s^2. */
void tb_gravity_acceleration(const tb_gravity *g, const double r[3], double a[3]);

/* Tidal acceleration a(R + d) - a(R), m/s^2. */
void tb_gravity_tidal(const tb_gravity *g, const double R[3], const double d[3], double a[3]);

/* The same for many offsets d from one point R (every body of a tether at
 * one instant): tb_gravity_tidal_prepare computes what depends on R alone
 * (|R|, 1/|R|^3 and the zonal acceleration at R) into p, once;
 * tb_gravity_tidal_at then gives a(R + d) - a(R) for each d. */
typedef struct {
  double R[3], R2, Rn, inv_R3;
  double zonal[3];
} tb_tidal_point;
void tb_gravity_tidal_prepare(const tb_gravity *g, const double R[3], tb_tidal_point *p);
void tb_gravity_tidal_at(const tb_gravity *g, const tb_tidal_point *p, const double d[3], double a[3]);

/* Tidal potential U(R + d) - U(R) - grad U(R).d, J/kg: the part of the
 * potential of a body at offset d from R that is second order in d. */
double tb_gravity_tidal_potential(const tb_gravity *g, const double R[3], const double d[3]);

/* Gradient of the acceleration, G[3 i + j] = d a_i / d r_j, 1/s^2. */
void tb_gravity_gradient(const tb_gravity *g, const double r[3], double G[9]);


/* ---- The environment's simple models (docs/environment.md) ---- */

#define TB_SOLAR_CONSTANT 1361.0            /* W/m^2 at 1 AU (Kopp and Lean 2011) */
#define TB_STEFAN_BOLTZMANN 5.670374419e-8  /* W/(m^2 K^4), CODATA 2018 (exact) */
#define TB_JD_J2000 2451545.0               /* Julian date of 2000-01-01 12:00 */

/* Exponential atmosphere: rho0 exp(-(h - h0)/H), kg/m^3, h the altitude (m). */
double tb_exponential_density(double h, double rho0, double h0, double H);

/* The Harris-Priester atmosphere (Montenbruck and Gill, Satellite Orbits,
 * 2000, section 3.5.2, table 3.8: mean solar activity, 100 to 1000 km):
 * kg/m^3 at altitude h (m) and unit position r (equatorial axes of the
 * Sun's), the Sun at right ascension ra and declination dec (rad): the
 * table's minimum and maximum, each interpolated exponentially in h, mixed
 * by cos^n(psi/2), psi the angle from the bulge's apex (the Sun's RA + 30
 * deg, its declination); n 2 (low inclinations) to 6 (polar). 0 outside
 * 100 to 1000 km. */
double tb_harris_priester_density(double h, const double r[3], double ra, double dec, double n);

/* Julian date of a calendar date and time (proleptic Gregorian, the time
 * scale the caller's: the Sun's formula below wants TT). */
double tb_julian_date(int year, int month, int day, int hour, int minute, double second);

/* The Sun's direction from the Earth (unit vector u on the axes of the mean
 * equator and equinox of date) and distance (AU) at Julian date jd: the
 * Astronomical Almanac's low-precision formula (0.01 deg from 1950 to 2050).
 * ra_dec, if not NULL, gets the right ascension in [0, 2 pi) and the
 * declination, rad. */
void tb_sun_position(double jd, double u[3], double *au, double ra_dec[2]);

/* Sunlit fraction at r of a cylindrical Earth shadow of radius Re along
 * -sun (sun a unit vector): 1 in sunlight, 0 in the shadow; width 0 is the
 * abrupt edge, width > 0 (m) a smooth step of that width across the edge
 * (not a penumbra: a test's gradual shadow). */
double tb_cylindrical_shadow(const double r[3], const double sun[3], double Re, double width);

#ifdef __cplusplus
}
#endif
#endif
