/*
 * tb_simulator.h - tetherbench's lumped-mass tether simulator.
 *
 * A tb_system is a chain of point masses joined by massless, tension-only
 * elastic segments (Kelvin-Voigt damping optional), in point-mass or zonal
 * (J2, J3, J4) gravity. It is built with the add/set calls below, started
 * from the relative equilibrium along the local vertical (stretch solved),
 * tilted by the given libration angles and rates, and integrated with
 * SUNDIALS: CVODE BDF with an analytic sparse Jacobian solved by KLU, CVODE
 * Adams, or ARKODE explicit Runge-Kutta.
 *
 * Positions are integrated as departures from the reference configuration
 * turning on the equilibrium's circular orbit, never as raw inertial
 * positions (docs/simulator.md).
 *
 * Conventions, as in every tetherbench library: int status codes, TB_SIM_OK
 * (0) or this library's range -300 to -399 (tb_sim_strerror names them);
 * after a failure tb_system_error() holds a message and
 * tb_system_error_body()/_segment() say which body or segment it is about.
 * Every entry point checks its pointers (NULL system: TB_SIM_EINVAL).
 * Ownership: the system copies every string it is given; the caller owns the
 * tb_system and frees it with tb_system_free(). No global state: systems are
 * independent and may be used from different threads.
 */
#ifndef TB_SIMULATOR_H
#define TB_SIMULATOR_H

#include "tb_analytic.h"
#include "tb_physics.h"

#ifdef __cplusplus
extern "C" {
#endif

enum {
  TB_SIM_OK = 0,
  TB_SIM_EINVAL = -301,      /* bad argument; the message names it */
  TB_SIM_ENOMEM = -302,
  TB_SIM_EINTEGRATE = -303,  /* the integrator failed; the message says where and why */
  TB_SIM_EIO = -304,         /* the output file could not be written (the OS reason is in the message) */
  TB_SIM_EEQUILIBRIUM = -305, /* no relative equilibrium: a segment would be compressed, the chain
                                 reaches into the planet, or the stretch does not converge */
  TB_SIM_ESTOPPED = -306     /* the progress callback asked to stop */
};
const char *tb_sim_strerror(int status);

typedef struct tb_system tb_system;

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
  int unstretched;              /* non-zero: every segment at its unstretched length (zero
                                   tension at t = 0) instead of the quasi-static stretch */
} tb_attitude;

typedef enum {
  TB_INTEGRATOR_BDF = 0,   /* CVODE BDF + Newton + KLU: stiff tethers */
  TB_INTEGRATOR_ADAMS = 1, /* CVODE Adams-Moulton + fixed point: smooth, non-stiff */
  TB_INTEGRATOR_ERK = 2,   /* ARKODE ERK, Verner 6(5): non-stiff, high order */
  TB_INTEGRATOR_DIRK = 3,  /* ARKODE ESDIRK of order 5 (8 stages; 7: tb_system_set_dirk_stages) + Newton + KLU: A-stable */
  TB_INTEGRATOR_AUTO = 4   /* one of the above, chosen by tb_system_choose_integrator */
} tb_integrator;
#define TB_INTEGRATOR_NAMES "bdf, adams, erk, dirk, auto"

typedef struct {
  tb_integrator integrator;
  double rtol;    /* relative tolerance; absolute ones scale with the tether length */
  double t_end;   /* s */
  double dt_out;  /* output interval, s: rows at k dt_out, k = 0 .. floor(t_end / dt_out) */
  int max_order;  /* bdf (1..5) and adams (1..12): the largest order; 0: the method's own */
} tb_run_options;

typedef struct {
  tb_integrator integrator; /* the one that ran (auto resolved) */
  const char *method;   /* its method: "BDF", "Adams-Moulton", "Verner 6(5)", or dirk's table,
                           "ESDIRK5(4)7L[2]SA" or "ARK5(4)8L[2]SA"; a static string */
  double cpu_seconds;   /* CPU time the calling thread spent on the run (its own, with other runs on other threads) */
  long steps;
  long rhs_evals;
  long jac_evals;
  int last_order;       /* the method's order at the last step (bdf, adams: variable) */
  /* Where the time went (wall-clock seconds, monotonic clock): evaluating
   * the state equations, filling the Jacobian (and the velocity system's
   * Newton matrix from it: docs/simulator.md), and KLU's factorisations
   * (symbolic once, then numeric refactorisations) and the Newton solves
   * (KLU's, with the velocity system's elimination around them); the rest
   * of cpu_seconds is the integrator's own work (vector operations, norms,
   * step control) and the output. */
  double rhs_seconds, jacobian_seconds, factor_seconds, solve_seconds; /* 0 unless tb_system_set_time_split */
  double output_seconds; /* CPU seconds of cpu_seconds spent formatting and writing the output */
  /* Slack/taut transitions (a segment's tension reaching or leaving zero)
   * found by CVODE's root finding: bdf and adams; 0 for erk and dirk
   * (docs/simulator.md, "Slack and taut again"). */
  long slack_transitions;
  /* Beads the crawler passed (tb_system_set_crawl_pass_gap). */
  long bead_passes;
} tb_run_stats;

/* What a progress callback is told: the simulated time reached, the final
 * time (that of the last output row: t_end rounded down to a multiple of
 * dt_out), the steps taken and the CPU seconds spent so far. t never
 * decreases from one call to the next. */
typedef struct {
  double t, t_end;
  long steps;
  double cpu_seconds;
} tb_progress;

/* Called after each output row past t = 0, and during long intervals between
 * rows about every 0.2 s of CPU time (the integrator's time, checked every
 * 64 evaluations of the state equations); return non-zero to stop the run
 * (it then fails with TB_SIM_ESTOPPED, leaving no output file). The
 * callback must not call into the system being run. */
typedef int (*tb_progress_fn)(const tb_progress *progress, void *user);

tb_system *tb_system_create(void);
void tb_system_free(tb_system *sys);
/* The last failure's message ("" after success; never NULL). */
const char *tb_system_error(const tb_system *sys);
/* Index of the body / segment the last failure is about, or -1. For a
 * rejected tb_system_add_body / _add_segment, the index it would have had. */
int tb_system_error_body(const tb_system *sys);
int tb_system_error_segment(const tb_system *sys);

/* Case id written to the output's metadata: letters, digits, '_', '-', '.',
 * not starting with '.', at most 127 characters. */
int tb_system_set_id(tb_system *sys, const char *id);
/* The gravity field; its pole is ignored (the planet's axis is +z of the
 * inertial frame; the orbit's inclination places it in the computation). */
int tb_system_set_gravity(tb_system *sys, const tb_gravity *gravity);
int tb_system_set_orbit(tb_system *sys, const tb_orbit *orbit);
int tb_system_set_attitude(tb_system *sys, const tb_attitude *attitude);

/* Adds a point mass (kg; INFINITY allowed for one end body: it then moves
 * with gravity alone). Bodies are listed from the lower end of the chain to
 * the upper end. Names: letters, digits, '_', '-', '.', not "t", "cm" or
 * "line" (the output's own column prefixes), unique. Returns the body's
 * index (>= 0) or a negative status. */
int tb_system_add_body(tb_system *sys, const char *name, double mass);

/* Adds a tether segment between consecutive bodies `lower` and `lower + 1`:
 * unstretched length (m), axial stiffness EA (N), Kelvin-Voigt coefficient
 * (N s: tension = EA strain + damping * strain rate, never negative).
 * Names as for bodies. Returns the segment's index or a negative status. */
int tb_system_add_segment(tb_system *sys, const char *name, int lower, double length,
                          double EA, double damping);

/* A ringing (or bowed) start: every body displaced from the (tilted)
 * equilibrium line by u(s) = sum_k coeffs[k] P_k(2 s/L - 1) metres, s its
 * arc position from the lower end over the end-to-end length L, P_k the
 * Legendre polynomials; along the line, across it in the orbit plane, or
 * normal to the plane. One shape per direction: a call replaces that
 * direction's (count 0 removes it) and keeps the others, so a tether can be
 * bowed in and out of plane at once. */
typedef enum { TB_RING_LONGITUDINAL = 0, TB_RING_IN_PLANE = 1, TB_RING_OUT_OF_PLANE = 2 } tb_ring_direction;
#define TB_RING_MAX_TERMS 16
int tb_system_set_ring(tb_system *sys, tb_ring_direction direction, int count, const double *coeffs);

/* An impulse at t = 0: body's velocity increased by dv (m/s, on the
 * orbital frame's axes: radial, along-track, orbit normal) after the
 * initial state is built. A later call for the same body replaces it;
 * adding bodies keeps it. */
int tb_system_set_impulse(tb_system *sys, int body, const double dv[3]);

/* An elevator's crawl: segment `lengthens` has the unstretched length
 * l0 + dl(t - start), segment `shortens` l0 - dl(t - start), dl the law's
 * (tb_crawl_eval; its t = 0 at `start`, s, >= 0). One of the two may be -1
 * (a single controlled segment); given both, they meet at one body, the
 * crawler, whose accelerometer columns the output adds. The shortening
 * segment must be longer than the law's distance. The tension uses
 * e = (l - l0(t))/l0(t) and e' = (l' l0 - l l0')/l0^2. NULL law removes the
 * crawl. The output adds S.l0 and S.l0_rate for both segments and, for every
 * body, the specific tether force (docs/output-format.md, "Crawl columns").
 * Segments added later do not crawl. */
int tb_system_set_crawl(tb_system *sys, int lengthens, int shortens, const tb_crawl_law *law, double start);
/* A crawling segment that is one piece of a longer tether split by beads
 * (the piece next to the crawler, or a balancing tether's next to the body
 * above it): segments first .. last (consecutive, two or more, `segment`
 * among them and the only one that crawls) are the tether `name`. Its crawl
 * columns then describe the whole tether: name.l0 (the pieces' unstretched
 * lengths summed), name.l0_rate, name.length_rate, and also name.length
 * (the pieces' lengths summed: the distance along the beads) and
 * name.tension (the crawling piece's: the tension at the crawler). Call
 * after tb_system_set_crawl (which removes it) and _balance. */
int tb_system_set_crawl_tether(tb_system *sys, int segment, int first, int last, const char *name);
/* A crawl that passes the beads of massive tethers (both crawling segments
 * pieces of longer tethers, tb_system_set_crawl_tether): when the
 * shortening piece's unstretched length falls to `gap` (m), the bead at its
 * far end changes side. The crawler and the bead exchange places about
 * their common centre of mass, their common velocity kept (mass, momentum
 * and centre of mass conserved exactly), the piece between them takes the
 * strain and strain rate of the side the bead joins, and the pieces are
 * rewired with each tether's material kept; the error is first order in gap
 * (docs/elevator-scenarios.md, "Passing beads"). 0 (the default): no
 * passes, and a crawl longer than the shortening piece is refused (by
 * tb_system_set_crawl, so set the gap first). A crawl that would bring the
 * crawler within the gap of a tether's far end fails its run there. */
int tb_system_set_crawl_pass_gap(tb_system *sys, double gap);
/* Tether 1's balance of the crawl (a feedforward, not a feedback): segment's
 * unstretched length l0 + factor dl(t - start) with the crawl's law and
 * start (call after tb_system_set_crawl, which removes it). A factor of
 * m_crawler / m_below, m_below the masses below a segment beneath the
 * crawler, keeps the CM where it was relative to the bodies between
 * (quasi-statically, the stretch's change aside). Its S.l0, S.l0_rate are
 * in the output. */
int tb_system_set_crawl_balance(tb_system *sys, int segment, double factor);
/* Closes the loop on that balance (call after it; tb_system_set_crawl and
 * tb_system_set_crawl_balance remove it): the balancing segment's l0 gains
 * a state z, l0 + factor dl(t - start) + z, driven by the error e of body's
 * offset from the CM along the CM's local vertical (the output's B.x; its
 * value at t = 0 subtracted):
 *   lag z' = -z - (gain / g) (e + lead e'),
 * g the quasi-static de/dz (m_below / M for a body above the segment). A
 * lead compensator: stable on the segment's undamped longitudinal mode for
 * lead > lag, gain >= 0 (docs/elevator-scenarios.md, "Tether 1's CM
 * feedback"); the low-frequency error is divided by 1 + gain. The segment
 * has no Kelvin-Voigt damping; prepare refuses a damper on it, the thermal
 * model, a pass gap and an infinite mass. The output adds S.l0_feedback (z);
 * S.l0 and S.l0_rate include it. */
int tb_system_set_crawl_feedback(tb_system *sys, int segment, int body, double gain, double lead, double lag);
/* A longitudinal damper on a segment: a spring of `stiffness` (N/m) in
 * series with a dashpot (N s/m), the pair in parallel with the segment
 * (docs/analytic/longitudinal-damper.md). Its state is the dashpot's elongation z: the damper's
 * force kd (l - l0 - z) adds to the tension (which stays >= 0: the segment
 * never pushes) and z' = kd (l - l0 - z)/c; it starts relaxed in the
 * equilibrium. stiffness 0 removes it. The output adds S.damper_force. */
int tb_system_set_damper(tb_system *sys, int segment, double stiffness, double dashpot);
/* The seed report's arrangement instead (it replaces a parallel damper on
 * the segment): a unit, a spring of `stiffness` (N/m) in parallel with a
 * dashpot (N s/m), in series with the segment's elastic tether
 * (docs/analytic/longitudinal-damper.md, "The damper in series"). Its
 * state is the unit's deformation z: the tether's own stretch is
 * l - l0 - z, T = max(0, EA (l - l0 - z)/l0) and c z' = T - kd z (slack:
 * the unit relaxes). The equilibrium includes the unit's static
 * deformation T/kd, and so do z(0) and tb_system_crawl_distance_for. Not
 * with Kelvin-Voigt damping on the segment (refused here), nor with the
 * thermal model or tb_system_linear_modes (refused there). stiffness 0
 * removes it. The output adds S.damper_force = kd z, the unit's spring force. */
int tb_system_set_series_damper(tb_system *sys, int segment, double stiffness, double dashpot);
/* The environment's "simple" models (docs/environment.md): aerodynamic
 * drag in an exponential atmosphere co-rotating with the planet, and the
 * tethers' temperature with its thermal strain. */
typedef struct {
  /* Drag (on: drag non-zero). rho(h) = density exp(-(h - altitude) /
   * scale_height) (kg/m^3, m, m), h = |r| - Re (a spherical Earth); the air
   * moves with earth_rate (rad/s) about the pole. Bodies: -1/2 rho cd area
   * |v| v (tb_system_set_body_drag), v relative to the air; every segment:
   * cross-flow drag -1/2 rho tether_cd tether_diameter l |v_n| v_n at its
   * midpoint (v_n: the relative velocity's part normal to it), half on each
   * end body. */
  int drag;
  double density, altitude, scale_height, earth_rate;
  /* harris_priester non-zero: the Harris-Priester density
   * (tb_harris_priester_density, its exponent n) instead of the
   * exponential one (density, altitude, scale_height unused) */
  int harris_priester;
  double hp_exponent;
  double tether_cd, tether_diameter; /* -, m (the thermal model's diameter too) */
  /* Thermal (on: thermal non-zero): every segment's temperature is a state,
   * C T' = alpha_s S d l sin(angle to the Sun) lit + eps q_ir (Re/r)^2 d l
   * + alpha_s albedo S (Re/r)^2 max(0, r.sun/r) d l lit - eps sigma pi d l T^4,
   * C = heat_capacity tether_density (pi d^2/4) l0(t); the tension is
   * EA ((l - l0)/l0 - expansion (T - temperature0)) (a massless segment
   * keeps its material's heat capacity). S = solar_constant / (distance in
   * AU)^2; lit: the cylindrical shadow (tb_cylindrical_shadow, shadow_width
   * 0: abrupt). Not with Kelvin-Voigt damping (refused by prepare). */
  int thermal;
  double tether_density, heat_capacity, absorptivity, emissivity, expansion, temperature0;
  double solar_constant, earth_ir, albedo, shadow_width;
  /* Where the Sun is: t = 0 at Julian date epoch_jd (TT); the computation's
   * axes are the equatorial ones (mean equator and equinox of date) turned
   * by raan about the pole and then by the inclination about the node. */
  double epoch_jd, raan;
} tb_environment;
/* Sets (a copy of) the environment; NULL removes it. The output adds
 * B.drag and S.drag (drag) and S.temperature (thermal) after every other
 * column (docs/output-format.md), and the accelerometer columns feel drag. */
int tb_system_set_environment(tb_system *sys, const tb_environment *env);
/* A body's drag coefficient and reference area (m^2): 0 and 0 for none. */
int tb_system_set_body_drag(tb_system *sys, int body, double cd, double area);
/* The Sun's unit vector on the computation's axes at time t (after
 * tb_system_set_environment; prepares the system). */
int tb_system_sun_direction(tb_system *sys, double t, double sun[3]);

/* The crawl's commanded distance (the law's `distance`) that moves the
 * crawler by `travelled` metres in the static stretched equilibrium: the
 * relative equilibrium (tb_system_prepare's) with the crawling segments'
 * unstretched lengths changed by +-d (and a balance's by f d), the
 * lengthening segment's stretched length (else the shortening one's; a
 * piece's: its whole tether's, tb_system_set_crawl_tether) changed by
 * `travelled`; solved for d with GSL's Brent root finder to
 * 1e-12 of it (docs/elevator-scenarios.md). Call after tb_system_set_crawl;
 * the system is not changed (set the law's distance to *commanded). */
int tb_system_crawl_distance_for(tb_system *sys, double travelled, double *commanded);
/* The crawler body (between the two crawling segments), or -1. */
int tb_system_crawler(const tb_system *sys);

int tb_system_body_count(const tb_system *sys);
int tb_system_segment_count(const tb_system *sys);

/* Solves the relative equilibrium and the initial state; called by
 * tb_system_run, callable before it to read the quantities below.
 * TB_SIM_EEQUILIBRIUM when a body would start inside the planet. */
int tb_system_prepare(tb_system *sys);
/* Angular rate of the equilibrium configuration's circular orbit (rad/s),
 * NAN before a successful prepare. */
double tb_system_orbit_rate(const tb_system *sys);
/* Stretched length of segment k at equilibrium (m), NAN if unknown. */
double tb_system_equilibrium_length(const tb_system *sys, int segment);
/* Body i's initial state as the output's first row has it: offset from the
 * CM and inertial velocity offset, on the orbital frame's axes (m, m/s). */
int tb_system_initial_body_state(tb_system *sys, int body, double offset[3], double velocity[3]);

/* Rows and bytes the run's CSV will have, before running it (prepares the
 * system; rows or bytes may be NULL). *rows = floor(t_end / dt_out (1 +
 * 1e-12) + 1e-9) + 1, as the run writes them. *bytes is an upper bound: the
 * metadata and header lines exactly, plus 25 bytes per value (the longest
 * %.17g number and its separator); files typically come to 60% to 80% of
 * it (zeros and round numbers are short). */
int tb_system_output_size(tb_system *sys, const tb_run_options *options, long *rows, double *bytes);

/* Integrates and writes the uniform CSV (docs/output-format.md) to csv_path,
 * atomically: an unnamed temporary file in the same directory, linked into
 * place only when complete, so that a failed or killed run leaves an
 * existing file untouched and no temporary file behind (where the file
 * system has no unnamed files, a named one, mode 0600, removed on failure).
 * csv_path "-" writes to standard output (not atomic). An existing csv_path
 * that is not a regular file (a device, FIFO, symbolic link or directory)
 * is refused with TB_SIM_EIO before anything runs; I/O messages give the
 * path and the system's reason. stats (filled also after a failure, for the
 * part that ran) and progress may be NULL. */
int tb_system_run(tb_system *sys, const tb_run_options *options, const char *csv_path,
                  tb_progress_fn progress, void *user, tb_run_stats *stats);
/* on non-zero: later runs fill tb_run_stats' rhs_seconds .. solve_seconds
 * (a clock read around every evaluation and solve: about 3 % of a 10-bead
 * run's CPU); 0 (the default): they stay 0. */
int tb_system_set_time_split(tb_system *sys, int on);
/* dirk's Butcher table for later runs (docs/simulator.md, "The two dirk
 * tables"): 8 (the default, also 0) ARK5(4)8L[2]SA, 7 ESDIRK5(4)7L[2]SA;
 * anything else is refused (TB_SIM_EINVAL). */
int tb_system_set_dirk_stages(tb_system *sys, int stages);

/* Exact modes of the linearised model: the relative equilibrium (all bodies
 * on the local vertical, one orbit rate n) linearised in the frame turning at
 * n about the planet's centre, M q'' + G q' + K q = 0 with tether stiffness,
 * gravity gradient, centrifugal and Coriolis terms; eigenvalues of the
 * first-order system with LAPACK (dgeev). Writes up to max_modes angular
 * frequencies omega > 0 (rad/s), ascending, of the oscillatory modes
 * (complex-conjugate pairs, one omega per pair; zero and real roots are
 * skipped); returns their count or a negative status. Infinite-mass bodies
 * are held on their circular orbit (their coordinates are not modes). The
 * system's attitude does not matter (the vertical at rest is linearised). */
int tb_system_linear_modes(tb_system *sys, int max_modes, double *omega);

const char *tb_integrator_name(tb_integrator integrator);
/* What TB_INTEGRATOR_AUTO runs for this system at rtol over a run of t_end
 * seconds with rows every dt_out seconds, from its segments, masses and
 * damping and from how loudly, and for how long, its start (attitude,
 * stretch, ring, impulses), crawl and Sun ring the longitudinal modes
 * (prepares the system; TB_INTEGRATOR_BDF if it cannot be prepared). The
 * rule: docs/simulator.md, "Choosing the integrator". */
tb_integrator tb_system_choose_integrator(tb_system *sys, double rtol, double t_end, double dt_out);
/* The largest order tb_run_options.max_order may give the integrator: 5 for
 * bdf, 12 for adams, 0 for those of fixed order (erk, dirk) and auto. */
int tb_integrator_max_order(tb_integrator integrator);
/* Parses one of TB_INTEGRATOR_NAMES; returns the value or -1. */
int tb_integrator_parse(const char *name);

#ifdef __cplusplus
}
#endif
#endif
