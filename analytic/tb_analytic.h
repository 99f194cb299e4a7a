/*
 * tb_analytic.h - closed-form benchmark solutions for tether dynamics.
 *
 * Pure functions of their arguments: no state, no allocation except where an
 * output array is documented as caller-owned. SI units, angles in radians.
 * Every function returning int returns TB_ANALYTIC_OK (0) or a negative
 * status; tb_analytic_strerror() gives a message a caller can print.
 */
#ifndef TB_ANALYTIC_H
#define TB_ANALYTIC_H

#include "tb_physics.h" /* the Earth constants */

#ifdef __cplusplus
extern "C" {
#endif

/* Status codes: 0 or this library's own negative range, -100 to -199
 * (each tetherbench library has its own range, so codes never collide). */
enum {
  TB_ANALYTIC_OK = 0,
  TB_ANALYTIC_EDOMAIN = -101,     /* an argument is outside the solution's validity */
  TB_ANALYTIC_ENOCONVERGE = -102, /* a root or eigenvalue solver failed */
};
/* A printable message for any status of this library (never NULL). */
const char *tb_analytic_strerror(int status);

/* Which libration: in the orbit plane (pitch) or out of it (roll). */
typedef enum { TB_PLANE_IN = 0, TB_PLANE_OUT = 1 } tb_plane;

/* Circular-orbit rate n = sqrt(mu / R^3) (spherical gravity); NaN unless
 * mu and R are positive and finite. */
double tb_orbit_rate(double mu, double radius);

/* ---- Rigid dumbbell libration, circular orbit, spherical gravity ---- */

/* Small-amplitude frequencies: in-plane sqrt(3) n, out-of-plane 2 n. */
double tb_libration_omega_in(double n);
double tb_libration_omega_out(double n);

/*
 * Exact period of planar (in-plane) libration of amplitude theta0 (rad,
 * 0 <= theta0 < pi/2): T = 4 K(sin theta0) / (sqrt(3) n), K the complete
 * elliptic integral of the first kind (GSL, modulus convention).
 * Out of plane (TB_PLANE_OUT): the same pendulum with 2 n in place of sqrt(3) n;
 * exact only while the in-plane angle stays zero (it is driven at O(phi0^2)).
 * Full double precision up to the separatrix (close to pi/2 the integral is
 * evaluated from cos(theta0), not from 1 - sin^2).
 */
int tb_libration_period(double n, double amplitude, tb_plane plane, double *period);

/* In-plane angle driven by an out-of-plane start phi0 with theta(0) = theta'(0) = 0,
 * to second order in phi0: (2 phi0^2 / 13) [sin 4nt - (4/sqrt 3) sin(sqrt 3 n t)]. */
double tb_libration_coupling_theta(double n, double phi0, double t);

/* Forced periodic pitch in an orbit of small eccentricity e at true anomaly nu:
 * e sin(nu), first order in e. */
double tb_libration_eccentric_pitch(double e, double nu);

/* The J2 solutions are first order in eps = J2 (Re/R)^2: beyond this the
 * neglected eps^2 terms exceed 4e-4 and TB_ANALYTIC_EDOMAIN is returned
 * (Earth at 300 km: eps = 9.8e-4). */
#define TB_J2_EPS_MAX 0.02

/*
 * Rigid dumbbell in an equatorial circular orbit with J2 (eps = J2 (Re/R)^2):
 * n^2 = mu/R^3 (1 + 1.5 eps), (omega_in/n)^2 = (3 + 7.5 eps)/(1 + 1.5 eps),
 * (omega_out/n)^2 = (4 + 12 eps)/(1 + 1.5 eps). Any output pointer may be NULL.
 * TB_ANALYTIC_EDOMAIN: mu, R not positive and finite, R <= Re, |eps| > TB_J2_EPS_MAX.
 */
int tb_j2_libration(double mu, double radius, double J2, double Re,
                    double *n, double *omega_in, double *omega_out);

/* ---- Elastic massless tether between two end masses ---- */

typedef struct {
  double mu;      /* gravitational parameter, m^3/s^2 */
  double radius;  /* radius of the CM's circular orbit, m */
  double J2, Re;  /* equatorial-orbit J2 and its reference radius; J2 = 0: spherical */
  double m1, m2;  /* lower and upper end mass, kg */
  double EA;      /* axial stiffness, N */
  double length;  /* unstretched length, m */
} tb_dumbbell;

typedef struct {
  double n;                  /* orbital rate of the CM, rad/s */
  double eps;                /* J2 (Re/R)^2 */
  double K;                  /* k / (m_r n^2), k = EA / length */
  double stretched_length;   /* equilibrium distance between the masses along the vertical, m */
  double finite_length;      /* delta L / R, delta = (m1 - m2)/(m1 + m2) */
  double omega_libration;    /* in-plane low root, rad/s */
  double omega_longitudinal; /* in-plane high root ("bobbing"), rad/s */
  double omega_out;          /* out-of-plane, rad/s */
} tb_dumbbell_modes;

/* Exact linear elastic solution with the first-order finite-length (delta L/R)
 * correction and, optionally, equatorial J2. Neglected: O((L/R)^2) and the
 * cross terms J2 * delta L/R. EA = INFINITY is a rigid rod (stretched_length =
 * length, omega_libration = n sqrt(a), omega_longitudinal = INFINITY).
 * omega_out is first order in delta L/R: n sqrt(b) (1 - 0.75 delta L/R), b = 4
 * or (4 + 12 eps)/(1 + 1.5 eps).
 * TB_ANALYTIC_EDOMAIN: masses not positive and finite, EA <= 0, length not in
 * (0, radius), or K too small for a stable equilibrium (K <= a: tidal
 * stretching beats the spring). */
int tb_dumbbell_solve(const tb_dumbbell *d, tb_dumbbell_modes *out);

/* The same linear in-plane problem with Kelvin-Voigt damping c (N s: tension
 * EA e + c e'), gamma = c / (m_r l0) on the relative coordinate: roots of
 *   s^4 + gamma s^3 + n^2 (K + 4) s^2 + gamma n^2 a s + n^4 a (K - a) = 0
 * (GSL's polynomial solver). Each mode ~ exp(-decay t) cos(omega t).
 * For small damping the longitudinal decay is gamma/2 (1 - O(1/K)). */
typedef struct {
  double decay_longitudinal, omega_longitudinal; /* 1/s, rad/s */
  double decay_libration, omega_libration;
} tb_dumbbell_damped_modes;
int tb_dumbbell_damped(const tb_dumbbell *d, double damping, tb_dumbbell_damped_modes *out);

/* ---- Longitudinal damper: a spring kd (N/m) in series with a dashpot c
 * (N s/m), in parallel with a segment of stiffness k = EA/l0 (N/m), on the
 * mode of a reduced mass m (kg) (docs/analytic/longitudinal-damper.md) ---- */

/* The dashpot that damps that mode best, in closed form: with
 * omega0 = sqrt(k/m), kappa = kd/k, w = (1 + kappa)^(1/4):
 * c = kd / (w^3 omega0), damping ratio (w^2 - 1)/2, frequency w omega0
 * (kd = k: c = 2^(-3/4) kd/omega0, zeta = (sqrt 2 - 1)/2 = 0.2071).
 * TB_ANALYTIC_EDOMAIN: an argument not positive and finite. */
typedef struct {
  double omega0;  /* sqrt(k/m): the undamped mode, rad/s */
  double dashpot; /* optimal c, N s/m */
  double zeta;    /* its damping ratio */
  double omega;   /* modulus of its root, rad/s (the mode ~ exp(-zeta omega t)) */
  double decay;   /* zeta omega, 1/s */
} tb_damper_tuned;
int tb_damper_tuning(double k, double kd, double m, tb_damper_tuned *out);
/* The mode with any dashpot c > 0: roots of m c s^3 + m kd s^2 + c (k + kd) s
 * + k kd (GSL's polynomial solver); the mode ~ exp(-decay t) cos(omega t)
 * (omega the imaginary part; damping ratio decay / hypot(decay, omega)).
 * TB_ANALYTIC_EDOMAIN also where no root oscillates. */
int tb_damper_mode(double k, double kd, double c, double m, double *decay, double *omega);
/* The elastic dumbbell in orbit (tb_dumbbell_damped's linear in-plane
 * problem) with this damper on its tether instead of Kelvin-Voigt damping:
 * roots of the quintic of docs/analytic/longitudinal-damper.md; its modes as tb_dumbbell_damped's. */
int tb_dumbbell_maxwell(const tb_dumbbell *d, double kd, double c, tb_dumbbell_damped_modes *out);
/* The damper in series instead (the seed report's): a unit, spring kd in
 * parallel with dashpot c, in series with the segment's stiffness k. Mode:
 * m c s^3 + m (k + kd) s^2 + k c s + k kd = 0. Best dashpot, closed form
 * (docs/analytic/longitudinal-damper.md): w = (kappa/(1 + kappa))^(1/4),
 * c = kd / (w^3 omega0), damping ratio (1/w^2 - 1)/2, root modulus w omega0
 * (kd = k: c = 2^(3/4) kd/omega0, zeta = (sqrt 2 - 1)/2). Domains and
 * outputs as tb_damper_tuning, tb_damper_mode and tb_dumbbell_maxwell. */
int tb_damper_series_tuning(double k, double kd, double m, tb_damper_tuned *out);
int tb_damper_series_mode(double k, double kd, double c, double m, double *decay, double *omega);
int tb_dumbbell_series_damper(const tb_dumbbell *d, double kd, double c, tb_dumbbell_damped_modes *out);

/* ---- Massive tether (continuum) and discrete chains ---- */

typedef enum { TB_ENDS_FIXED_FIXED = 0, TB_ENDS_FREE_FREE = 1 } tb_chain_ends;

/* Longitudinal modes of a tether of mass tether_mass between end masses M1, M2
 * (either may be INFINITY): roots beta_j = omega_j L / sqrt(EA/rho) of
 * tan beta = (mu1 + mu2) beta / (mu1 mu2 beta^2 - 1), mu_i = M_i / tether_mass.
 * Orbital O(n^2) terms are neglected. beta and omega: caller-owned, `modes` long;
 * either may be NULL, not both. The rigid-body zero root is never reported:
 * beta_j is the j-th positive root, (j-1) pi < beta_j <= j pi. */
int tb_longitudinal_modes(double M1, double M2, double tether_mass, double EA,
                          double length, int modes, double *beta, double *omega);

/* Lateral modes of a free massive tether with no end masses, CM at its middle,
 * gravity-gradient tension: omega_in,m = n sqrt(1.5 m (m+1)),
 * omega_out,m = n sqrt(1.5 m (m+1) + 1), m = 1..modes (shapes P_m(2s/L)).
 * Either output may be NULL, not both. */
int tb_lateral_modes_free(double n, int modes, double *omega_in, double *omega_out);

/* Transverse modes of a string of mass tether_mass, length L, uniform tension T,
 * with end masses M1, M2 free to move transversely (either may be INFINITY).
 * omega_j = beta_j c / L, c = sqrt(T L / tether_mass), beta_j the roots of the
 * longitudinal equation above with mu_i = M_i / tether_mass; the rigid
 * translation (omega = 0) is excluded. Orbital terms are neglected. */
int tb_lateral_modes_string(double M1, double M2, double tether_mass, double length,
                            double tension, int modes, double *omega);

/* Discrete chain of `beads` equal masses m joined by springs k (transverse:
 * k = T/a): fixed-fixed omega_j = 2 sqrt(k/m) sin(j pi / (2 (N+1))), j = 1..N;
 * free-free omega_j = 2 sqrt(k/m) sin(j pi / (2 N)), j = 0..N-1. omega: N long. */
int tb_chain_modes(int beads, double k, double m, tb_chain_ends ends, double *omega);

/* ---- Elevator crawl control laws (docs/analytic/elevator-control-laws.md) ---- */

/* The controlled change dl(t) of the unstretched length of the tether the
 * elevator crawls along, t from the start of the crawl (t = 0).
 * RE, retarded exponential: dl = D [1 / (1 + exp(alpha (Dt - t)))]^gamma.
 * MHT, modified hyperbolic tangent, and MIMCL, mirror image motion control
 * law, as reconstructed here from their described properties: a velocity
 * ramp tanh(gamma alpha t) over one time constant 1/alpha, modified to end
 * exactly at the cruise speed with zero acceleration, a cruise over the fraction 1 - chi of D, and a deceleration
 * ramp that is the time mirror of the acceleration ramp, twice as long for
 * MHT (peak deceleration half the peak acceleration), as long for MIMCL
 * (dl(t_end - t) = D - dl(t)). */
typedef enum { TB_CRAWL_RE = 0, TB_CRAWL_MHT = 1, TB_CRAWL_MIMCL = 2 } tb_crawl_kind;

/* Smallest gamma of the MHT and MIMCL ramps (below it their normalisation
 * cancels: tanh k - k sech^2 k ~ 2 k^3 / 3). */
#define TB_CRAWL_RAMP_GAMMA_MIN 0.5

typedef struct {
  tb_crawl_kind kind;
  double distance;  /* D = dl_T, the total change, m (> 0; a crawl the other way is -dl) */
  double alpha_inv; /* time constant 1/alpha, s (> 0) */
  double gamma;     /* RE: shape exponent (> 0); MHT, MIMCL: steepness of the tanh ramp,
                     * tanh(gamma alpha t) (>= TB_CRAWL_RAMP_GAMMA_MIN) */
  double delay;     /* RE: the delay Dt, s (>= 0); unused by MHT, MIMCL */
  double chi;       /* MHT, MIMCL: share of D covered by the ramps, (0, 1]; 1: no cruise.
                     * Unused by RE */
  double tau;       /* the duration is the time dl reaches (1 - tau) D: RE (0, 1),
                     * MHT and MIMCL [0, 1) (0: the end of the law) */
} tb_crawl_law;

/* TB_ANALYTIC_EDOMAIN when a parameter the law uses is outside the ranges above. */
int tb_crawl_check(const tb_crawl_law *law);

/* dl, dl' and dl'' at time t (closed form; any output pointer may be NULL).
 * RE is its formula at any t (dl(0) = D (1 + exp(alpha Dt))^-gamma, not 0);
 * MHT and MIMCL are at rest before t = 0 and after their end. */
int tb_crawl_eval(const tb_crawl_law *law, double t, double *dl, double *rate, double *accel);

typedef struct {
  double duration;           /* t_c: dl reaches (1 - tau) D, s. RE:
                              * Dt - (1/alpha) ln[(1 - tau)^(-1/gamma) - 1] (0 if negative) */
  double end;                /* dl reaches D exactly, s (RE: INFINITY) */
  double cruise_start, cruise_end; /* MHT, MIMCL: the constant-speed phase, s (RE: NAN) */
  double peak_speed, t_peak_speed;                 /* largest dl' over t >= 0, m/s, s */
  double peak_acceleration, t_peak_acceleration;   /* largest dl'', m/s^2 (>= 0) */
  double peak_deceleration, t_peak_deceleration;   /* largest -dl'', m/s^2 (>= 0) */
  double start_acceleration; /* dl''(0), m/s^2; RE with Dt = 0:
                              * D alpha^2 gamma (gamma - 1) 2^-(gamma + 2) */
} tb_crawl_summary;

/* Duration and peaks of a law over t >= 0. RE's stationary points are in
 * closed form (the peak speed where gamma (1 - s) = s, the acceleration
 * extremes at the roots of a quadratic in s); the MHT and MIMCL ramps peak at
 * their ends; the MHT and MIMCL duration is a root (Brent). */
int tb_crawl_summarize(const tb_crawl_law *law, tb_crawl_summary *out);

/* The time dl first reaches `level`, 0 < level < D (MHT, MIMCL: also D, at
 * their end): where a crawl meets a bead at that material distance. dl
 * never decreases, so the time is unique: RE in closed form,
 * Dt - (1/alpha) ln[(D/level)^(1/gamma) - 1]; the ramps by Brent's root
 * finder to a few ulp of t. TB_ANALYTIC_EDOMAIN for a level outside. */
int tb_crawl_time_at(const tb_crawl_law *law, double level, double *t);

#ifdef __cplusplus
}
#endif
#endif
