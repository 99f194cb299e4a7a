/*
 * tb_simulator.h - tetherbench's lumped-mass tether simulator.
 *
 * A tb_system is a chain of point masses joined by massless, tension-only
 * elastic segments (Kelvin-Voigt damping optional), in point-mass or zonal
 * (J2, J3, J4) gravity. It is built with the add/set calls below, started
 * from the relative equilibrium along the local vertical (stretch solved),
 * tilted by the given libration angles and rates, and integrated with
 * SUNDIALS: CVODE BDF with an analytic sparse Jacobian solved by KLU, CVODE
 * Adams, or ARKODE explicit Runge-Kutta (Verner 8(6)).
 *
 * Positions are integrated as departures from the reference configuration
 * turning on the equilibrium's circular orbit, never as raw inertial
 * positions (docs/simulator.md).
 *
 * Conventions: SI units, angles in radians. Every int-returning call returns
 * TB_SIM_OK (0) or a negative status; tb_system_error() then holds a message.
 * Ownership: the system copies every string it is given; the caller owns the
 * tb_system and frees it with tb_system_free(). No global state: systems are
 * independent and may be used from different threads.
 */
#ifndef TB_SIMULATOR_H
#define TB_SIMULATOR_H

#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

enum {
  TB_SIM_OK = 0,
  TB_SIM_EINVAL = -1,     /* bad argument; message names it */
  TB_SIM_ENOMEM = -2,
  TB_SIM_EINTEGRATE = -3, /* the integrator failed (message from SUNDIALS) */
  TB_SIM_EIO = -4,        /* output file could not be written */
  TB_SIM_EEQUILIBRIUM = -5 /* no relative equilibrium found (tether too soft?) */
};

typedef struct tb_system tb_system;

typedef struct {
  double mu;      /* m^3/s^2 */
  double Re;      /* reference radius of the zonal terms, m */
  double J2, J3, J4;
} tb_gravity;

typedef struct {
  double radius;        /* initial radius of the CM (perigee when eccentric), m */
  double eccentricity;  /* 0 <= e < 1; the run starts at perigee */
  double inclination;   /* rad; the CM starts at the ascending node */
} tb_orbit;

typedef struct {
  double theta, phi;            /* in-plane and out-of-plane tilt, rad */
  double theta_rate, phi_rate;  /* their rates in the orbital frame, rad/s */
  double stretch;               /* extra end-to-end length, m, shared by the segments in
                                   proportion to their length: rings the longitudinal mode */
} tb_attitude;

typedef enum {
  TB_INTEGRATOR_BDF = 0,   /* CVODE BDF + Newton + KLU: stiff tethers */
  TB_INTEGRATOR_ADAMS = 1, /* CVODE Adams-Moulton + fixed point: smooth, non-stiff */
  TB_INTEGRATOR_ERK = 2    /* ARKODE ERK, Verner 8(6): non-stiff, high order */
} tb_integrator;

typedef struct {
  tb_integrator integrator;
  double rtol;    /* relative tolerance; absolute ones scale with the tether length */
  double t_end;   /* s */
  double dt_out;  /* output interval, s */
} tb_run_options;

typedef struct {
  double cpu_seconds;   /* process CPU time spent integrating */
  long steps;
  long rhs_evals;
  long jac_evals;
} tb_run_stats;

/* Called after each output row with the current and final time; return
 * non-zero to stop the run early (it then fails with TB_SIM_EINTEGRATE). */
typedef int (*tb_progress_fn)(double t, double t_end, void *user);

tb_system *tb_system_create(void);
void tb_system_free(tb_system *sys);
const char *tb_system_error(const tb_system *sys);

/* Case id written to the output's metadata. */
int tb_system_set_id(tb_system *sys, const char *id);
int tb_system_set_gravity(tb_system *sys, const tb_gravity *gravity);
int tb_system_set_orbit(tb_system *sys, const tb_orbit *orbit);
int tb_system_set_attitude(tb_system *sys, const tb_attitude *attitude);

/* Adds a point mass (kg; INFINITY allowed: it then moves with gravity alone).
 * Bodies are listed from the lower end of the chain to the upper end.
 * Returns the body's index (>= 0) or a negative status. */
int tb_system_add_body(tb_system *sys, const char *name, double mass);

/* Adds a tether segment between consecutive bodies `lower` and `lower + 1`:
 * unstretched length (m), axial stiffness EA (N), Kelvin-Voigt coefficient
 * (N s: tension = EA strain + damping * strain rate, never negative).
 * Returns the segment's index or a negative status. */
int tb_system_add_segment(tb_system *sys, const char *name, int lower, double length,
                          double EA, double damping);

/* A ringing start: every body displaced from the (tilted) equilibrium line
 * by u(s) = sum_k coeffs[k] P_k(2 s/L - 1) metres, s its arc position from
 * the lower end over the end-to-end length L, P_k the Legendre polynomials;
 * along the line, across it in the orbit plane, or normal to the plane. */
typedef enum { TB_RING_LONGITUDINAL = 0, TB_RING_IN_PLANE = 1, TB_RING_OUT_OF_PLANE = 2 } tb_ring_direction;
#define TB_RING_MAX_TERMS 16
int tb_system_set_ring(tb_system *sys, tb_ring_direction direction, int count, const double *coeffs);

int tb_system_body_count(const tb_system *sys);
int tb_system_segment_count(const tb_system *sys);

/* Solves the relative equilibrium and the initial state; called by
 * tb_system_run, callable before it to read the quantities below. */
int tb_system_prepare(tb_system *sys);
/* Angular rate of the equilibrium configuration's circular orbit (rad/s). */
double tb_system_orbit_rate(const tb_system *sys);
/* Stretched length of segment k at equilibrium (m). */
double tb_system_equilibrium_length(const tb_system *sys, int segment);

/* Integrates and writes the uniform CSV (docs/output-format.md) to csv_path,
 * atomically (a temporary file renamed into place). stats and progress may
 * be NULL. */
int tb_system_run(tb_system *sys, const tb_run_options *options, const char *csv_path,
                  tb_progress_fn progress, void *user, tb_run_stats *stats);

/* Right-hand side and sparse Jacobian of the state equations, exposed for
 * the unit tests that check the Jacobian against finite differences.
 * The state has 6 entries per body: its departure from the reference
 * configuration and that departure's rate, on the axes of the initial orbit
 * plane (x to the ascending node, z along the orbit normal). */
int tb_system_state_size(const tb_system *sys);
int tb_system_initial_state(tb_system *sys, double *y);
int tb_system_rhs(tb_system *sys, double t, const double *y, double *ydot);
/* Dense copy of the analytic Jacobian (n*n, row-major) at (t, y). */
int tb_system_jacobian_dense(tb_system *sys, double t, const double *y, double *J);

/* Exact modes of the linearised model: the relative equilibrium (all bodies
 * on the local vertical, one orbit rate n) linearised in the frame turning at
 * n about the planet's centre, M q'' + G q' + K q = 0 with tether stiffness,
 * gravity gradient, centrifugal and Coriolis terms; eigenvalues of the
 * first-order system with LAPACK (dgeev). Writes up to max_modes angular
 * frequencies omega > 0 (rad/s), ascending, of the oscillatory modes
 * (complex-conjugate pairs, one omega per pair; zero and real roots are
 * skipped); returns their count or a negative status. Infinite-mass bodies
 * are held on their circular orbit (their coordinates are not modes). */
int tb_system_linear_modes(tb_system *sys, int max_modes, double *omega);

/* Gravity potential per unit mass (a = -grad U) and acceleration at r, for
 * checks that evaluate energies from a simulator's output. */
double tb_gravity_potential_at(const tb_gravity *gravity, const double r[3]);
void tb_gravity_acceleration_at(const tb_gravity *gravity, const double r[3], double a[3]);

const char *tb_integrator_name(tb_integrator integrator);
/* Parses "bdf", "adams" or "erk"; returns the value or -1. */
int tb_integrator_parse(const char *name);

#ifdef __cplusplus
}
#endif
#endif
