/*
 * tb_verify.h - the verification engine: case files (the physical situation
 * a simulator must reproduce, with the checks of its result), the check
 * vocabulary (analytic solutions and measures), the checks themselves on a
 * uniform-format record (what `tetherbench validate` runs on any
 * simulator's file), and convergence studies.
 *
 * The engine does not need the suite's simulator: the physics its checks use
 * comes from tetherbench::physics and ::analytic, records are
 * tetherbench::compare tables, and what only a simulator can provide (a
 * simulated record for a convergence study, the modes of the linearised
 * bead model) reaches it through the callbacks below; tetherbench::runner
 * supplies them for the suite's own simulator.
 *
 * Conventions, as in every tetherbench library: int status codes, TB_VERIFY_OK
 * (0) or this library's range -400 to -499 (tb_verify_strerror); opaque
 * handles with _create/_free (free accepts NULL); the message of a handle's
 * last failure is held by the handle (_error); every entry point checks its
 * pointers. Messages about case files have the form
 * "file:line: field: problem", about records "file:line: column: problem".
 * No global mutable state; distinct handles may be used from distinct
 * threads (spectral checks call FFTW's planner: see tb_compare.h).
 */
#ifndef TB_VERIFY_H
#define TB_VERIFY_H

#include <stddef.h>

#include "tb_analytic.h"
#include "tb_compare.h"
#include "tb_physics.h"

#ifdef __cplusplus
extern "C" {
#endif

enum {
  TB_VERIFY_OK = 0,
  TB_VERIFY_EINVAL = -401,   /* bad argument (NULL, out of range, ...) */
  TB_VERIFY_ECASE = -402,    /* the case file is malformed or inconsistent: file:line: field: problem */
  TB_VERIFY_ERECORD = -403,  /* the record cannot be checked: wrong case, missing column, too short, ... */
  TB_VERIFY_ENOMEM = -404,
  TB_VERIFY_EPROVIDER = -405, /* a simulator callback is missing or failed */
  TB_VERIFY_EIO = -406       /* a case file cannot be read */
};
const char *tb_verify_strerror(int status);

/* ---- Cases ---- */

#define TB_NAME_MAX 64          /* body, segment and check names, with the terminating NUL */
#define TB_CASE_MAX_BODIES 16
#define TB_CASE_MAX_CHECKS 16
#define TB_CASE_MAX_BEADS 1024  /* beads of one massive segment */
#define TB_CASE_MAX_RING 16     /* Legendre terms of a ringing start */
#define TB_CASE_MAX_BYTES (1 << 20) /* a case file is at most 1 MiB */

typedef enum {
  TB_MEASURE_FREQUENCY,        /* a spectral line's frequency */
  TB_MEASURE_AMPLITUDE,        /* a spectral line's amplitude */
  TB_MEASURE_MAX_DEVIATION,    /* max |column - expected(t)| over the record, / max |expected| */
  TB_MEASURE_MAX_OUT_OF_PLANE, /* max distance of any body from the invariant plane, / L0 */
  TB_MEASURE_ENERGY_DRIFT,     /* max |E - E0| / (n^2 I0), orbit integration error removed */
  TB_MEASURE_AXIAL_MOMENTUM_DRIFT, /* max |Hz - Hz0| / (n I0), the same way */
  TB_MEASURE_JACOBI_DRIFT,     /* max |J - J0| / (n^2 I0), J = E - n z.H */
  TB_MEASURE_ENERGY_INCREASE,  /* max (E[k] - min E[j<k]) / (n^2 I0), or 0 */
  TB_MEASURE_DECAY_RATE,       /* decay rate of a column's line, from its two halves */
  TB_MEASURE_PEAK,             /* a column's largest value, between rows too (against the reference's) */
  TB_MEASURE_PEAK_TIME,        /* the time of that value, s (against the reference's) */
  TB_MEASURE_MEAN_CHANGE,      /* the mean of column - column(t = 0) over the check's window */
  TB_MEASURE_MAX_CHANGE,       /* max |column - column(t = 0)| over the window (the whole record by default) */
  TB_MEASURE_BAND_AMPLITUDE,   /* the largest amplitude of the column's spectrum over the window, periods in the band */
  TB_MEASURE_CROSSING_TIME,    /* the first time column - column(t = 0) reaches the check's level, s */
  TB_MEASURE_MEAN,             /* the plain time mean of the column over the check's window */
  TB_MEASURE_SLOPE,            /* the least-squares slope of the column against another (`against`) over the window */
  TB_MEASURE_BAND_JUMP,        /* the change of the band's line's phasor from the window's first half to its second */
  TB_MEASURE_SLACK_INTERVALS   /* the largest shift, s, of a zero-tension interval's start or end from the reference's */
} tb_measure;
#define TB_MEASURE_COUNT 19
/* The measure's name in case files ("frequency", "max-out-of-plane", ...). */
const char *tb_measure_name(tb_measure measure);

typedef enum { TB_DISCRETISATION_NODE = 0, TB_DISCRETISATION_CELL = 1 } tb_discretisation;
/* tb_check_spec.pendulum_correction */
enum { TB_CORRECTION_NONE = 0, TB_CORRECTION_PENDULUM = 1, TB_CORRECTION_OUT_OF_PLANE = 2 };
typedef enum { TB_RING_NONE = 0, TB_RING_ALONG = 1, TB_RING_ACROSS = 2, TB_RING_NORMAL = 3 } tb_ring;

typedef struct {
  char name[TB_NAME_MAX];
  double mass;                 /* kg; INFINITY: an end body that only gravity moves */
  double cd, area;             /* drag: {cd, area}: its ballistic data (m^2); 0: none */
  int line;                    /* of its entry in the case file */
} tb_case_body;

typedef struct {
  char name[TB_NAME_MAX];
  double length, EA, damping;  /* unstretched m, N, Kelvin-Voigt N s */
  /* damper: {stiffness, dashpot}: a spring (N/m) in series with a dashpot
   * (N s/m), in parallel with the segment (docs/analytic/longitudinal-damper.md); 0: none.
   * arrangement: series (damper_series): a spring in parallel with a
   * dashpot, the unit in series with the segment's elastic tether. */
  double damper_stiffness, damper_dashpot;
  int damper_series;
  double mass;                 /* tether mass, kg; 0: massless */
  int beads;                   /* beads the mass is split into (mass > 0) */
  tb_discretisation discretisation;
  int line;
} tb_case_segment;

typedef struct {
  char name[TB_NAME_MAX];
  tb_measure measure;
  char column[2 * TB_NAME_MAX];   /* a record column, or "state" */
  char expected[2 * TB_NAME_MAX]; /* "SOLUTION.OUTPUT", "SOLUTION.OUTPUT[k]", "bead-model:..." or "zero" */
  double tolerance;
  char reason[512];               /* why this tolerance */
  int every_n;                    /* converge: must hold at every bead count */
  int pendulum_correction;        /* amplitude_correction: pendulum (TB_CORRECTION_PENDULUM): the expected
                                     frequency times 1 - A^2/4, A the initial in-plane angle (planar
                                     libration); out-of-plane (TB_CORRECTION_OUT_OF_PLANE): times
                                     1 - 9 A^2/52, A the initial out-of-plane angle (libration from rest
                                     out of the plane, with the in-plane pitch it drives); 0: none */
  /* Its negative control: the smallest error of this kind the check exists
   * to catch (docs/cases.md, "Checks"): a record perturbed so
   * must fail it. kind "" when none is given. */
  /* The windowed measures (mean, slope, mean-change, max-change,
   * band-amplitude, band-jump, crossing-time): the rows read, t in [window[0], window[1]] s (NAN, NAN:
   * the whole record); band-amplitude's and band-jump's periods, band[0] < band[1] s;
   * crossing-time's level, in the column's unit. lower_bound (with expected
   * zero): the check passes when the measured value is at least the
   * tolerance, not at most. */
  double window[2], band[2], level;
  int lower_bound;
  char against[2 * TB_NAME_MAX];  /* slope: the column the checked one is regressed on */
  char control_kind[24];          /* frequency, amplitude, velocity-drift, plane-offset, decay, mu */
  double control_size;
  int line;
} tb_check_spec;

/* The environment's "simple" models (docs/cases.md, "Environment";
 * docs/environment.md): the Sun's epoch and the orbit's node, drag in an
 * exponential atmosphere, the tethers' thermal model. */
typedef struct {
  int active;              /* 0: no environment: key */
  double epoch_jd;         /* Julian date of t = 0 (TT) */
  double raan;             /* rad: the right ascension of the ascending node at t = 0 */
  double earth_rate;       /* rad/s: the atmosphere's rotation */
  int drag;                /* atmosphere: given */
  double density, altitude, scale_height; /* kg/m^3, m, m: the exponential model */
  int harris_priester;     /* model: harris-priester (its exponent n) instead */
  double hp_exponent;
  double tether_diameter, tether_cd, tether_density; /* m, -, kg/m^3 */
  int thermal;             /* thermal: given */
  double absorptivity, emissivity, heat_capacity, expansion, temperature0;
  double solar_constant, earth_ir, albedo;
  int line;
} tb_case_environment;

/* Everything a case says, resolved: units are SI, angles radians, rates
 * rad/s, the run length in seconds (docs/cases.md says how each is derived). */
typedef struct {
  char source[256];            /* file name used in messages */
  char id[128];
  char description[512];
  tb_gravity gravity;          /* pole +z: the inertial frame's axis */
  double radius;               /* the CM's initial radius (perigee), m */
  double eccentricity;
  double inclination;          /* rad; the CM starts at the ascending node */
  int nbodies;                 /* 0: a free tether (one massive segment) */
  tb_case_body bodies[TB_CASE_MAX_BODIES];
  int nsegments;
  tb_case_segment segments[TB_CASE_MAX_BODIES];
  struct {
    double theta, phi;           /* in-plane and out-of-plane tilt, rad */
    double theta_rate, phi_rate; /* rad/s, in the orbital frame */
    double stretch;              /* m */
    int unstretched;             /* every segment at its unstretched length: zero tension at t = 0 */
    int nrings;                  /* ringing or bowed shapes, at most one per direction */
    struct {
      tb_ring direction;
      int terms;
      double coeffs[TB_CASE_MAX_RING]; /* m */
    } rings[3];
    int impulse_body;            /* index into bodies, or -1: no impulse */
    double impulse[3];           /* m/s at t = 0: radial, along-track, orbit normal */
  } initial;
  struct {
    char integrator[16];       /* the suite's simulator's integrator (its name is its business) */
    double rtol;
    double t_end;              /* s */
    double dt_out;             /* s */
    double orbits;             /* as given, or NAN when t_end was */
    double period;             /* Kepler period of the CM's orbit, 2 pi sqrt(a^3/mu), s */
  } run;
  /* The elevator's crawl (docs/cases.md, "Crawl"): massless segment
   * `lengthens` has the unstretched length l0 + dl(t - start), `shortens`
   * l0 - dl(t - start), dl the law's (tb_crawl_eval). */
  struct {
    int active;              /* 0: no crawl */
    tb_crawl_law law;
    double start;            /* s: the law's t = 0 (the settling lag) */
    int lengthens, shortens; /* segment indices, or -1 (one of them may be absent) */
    int balances;            /* tether 1's balance: a segment below the crawler, or -1 */
    double balance_factor;   /* its l0 + factor dl: m_crawler / (the masses below it) */
    double pass_gap;         /* m: where the crawler passes a bead (tb_system_set_crawl_pass_gap); 0: no passes */
    /* The balance's CM feedback (crawl.feedback; tb_system_set_crawl_feedback):
     * body feedback_body's offset from the CM held; -1: none (open loop). */
    int feedback_body;
    double feedback_gain, feedback_lead, feedback_lag; /* 1, s, s */
    int line;
  } crawl;
  /* What the case's reference output is of (reference/README.md): its own
   * bead model (the default), or the continuum, from runs at the nbeads
   * (3 or 4) increasing bead counts beads[] (`reference: {model:
   * continuum, beads: [...]}`), whose checks against it apply to any model. */
  struct {
    int continuum;
    int nbeads;
    int beads[4];
    int line;
  } reference;
  tb_case_environment environment;
  int nchecks;
  tb_check_spec checks[TB_CASE_MAX_CHECKS];
  /* Lines of the sections, for messages. */
  int gravity_line, orbit_line, bodies_line, tether_line, initial_line, run_line, checks_line;
  int integrator_line, rtol_line;
  /* What came from the data base (docs/cases.md, "The data base"): the
   * names the case refers to ("" when it gives its own values) and which
   * resolved values the data base supplied (TB_FROM_DATABASE_* bits; an
   * override's value is the case's own). */
  char system[TB_NAME_MAX];      /* `system: NAME`: bodies and tether */
  char orbit_name[TB_NAME_MAX];  /* `orbit: NAME`: gravity and orbit */
  unsigned from_database;
  int system_line;
} tb_case_spec;

/* tb_case_spec.from_database: one bit per resolved value. */
enum {
  TB_FROM_DATABASE_MU = 1u << 0,
  TB_FROM_DATABASE_RE = 1u << 1,
  TB_FROM_DATABASE_J2 = 1u << 2,
  TB_FROM_DATABASE_J3 = 1u << 3,
  TB_FROM_DATABASE_J4 = 1u << 4,
  TB_FROM_DATABASE_RADIUS = 1u << 5,       /* the data base's altitude (or radius) */
  TB_FROM_DATABASE_ECCENTRICITY = 1u << 6,
  TB_FROM_DATABASE_INCLINATION = 1u << 7,
  TB_FROM_DATABASE_BODIES = 1u << 8,       /* names and masses */
  TB_FROM_DATABASE_LENGTH = 1u << 9,       /* the segment's name and unstretched length */
  TB_FROM_DATABASE_EA = 1u << 10,
  TB_FROM_DATABASE_DAMPING = 1u << 11,
  TB_FROM_DATABASE_MASS = 1u << 12         /* the tether's mass (a case that gives only beads) */
};

typedef struct tb_case tb_case;
tb_case *tb_case_create(void);
void tb_case_free(tb_case *c);
const char *tb_case_error(const tb_case *c);

/* Loads a built-in case by id, or a YAML case file by path. Case files are
 * at most TB_CASE_MAX_BYTES, UTF-8 text, one YAML document, no directives;
 * numbers are written so that YAML 1.1 and 1.2 readers both read them as
 * numbers (docs/cases.md). Failures: TB_VERIFY_ECASE or TB_VERIFY_EIO with
 * "file:line: field: problem". */
int tb_case_load(tb_case *c, const char *id_or_path);
/* The same from memory; `source` names it in messages. */
int tb_case_parse(tb_case *c, const char *source, const char *text, size_t length);
int tb_case_copy(tb_case *dst, const tb_case *src);
/* The case's contents (owned by c; valid until c changes); NULL before a
 * successful load. */
const tb_case_spec *tb_case_get(const tb_case *c);

/* Overrides for a run of the case: the bead count of every massive segment
 * (1 .. TB_CASE_MAX_BEADS), and the run section (integrator NULL, rtol,
 * t_end, dt_out NAN: keep). Checked as the file's values are; messages name
 * the option, not the file. */
int tb_case_set_beads(tb_case *c, int beads);
int tb_case_set_run(tb_case *c, const char *integrator, double rtol, double t_end, double dt_out);
/* The gravity field (mu, Re > 0; |J_n| <= 0.1; the pole is +z): a what-if
 * of the same case, e.g. for measuring what a check detects. */
int tb_case_set_gravity(tb_case *c, const tb_gravity *gravity);

/* The built-in cases (testcases/, compiled in), in `suite` order. */
int tb_case_builtin_count(void);
const char *tb_case_builtin_id(int index);
const char *tb_case_builtin_text(int index);

/* ---- Reference outputs ---- */

/* The reference output of a case with no closed form (reference/ID/
 * reference.csv, compiled in), as uniform-format text, or NULL. */
const char *tb_case_reference(const char *id);
/* Whether two reference outputs of one case agree: every column of a in b,
 * at the same times, within the sum of their error_estimate.COL metadata
 * (relative to max |a|). Returns 1 (agree) or 0, writing one line per
 * column into report (may be NULL), or a negative status on a file that
 * cannot be read (message in report). */
int tb_reference_agree(const tb_table *a, const tb_table *b, char *report, size_t length);

/* The departure of a record's column x (rows values at times t) from case
 * id's reference output, as the max-deviation checks against "reference"
 * measure it (the reference's local interpolating polynomial at each t):
 * diff[i] = (x[i] - reference(t[i])) / max |reference|, signed, NAN for a t
 * outside the reference's rows, and, when t holds every reference row in its
 * span, NAN between them (those rows alone are compared); so max |diff| is such a check's measured
 * value. For the report's plots. TB_VERIFY_ECASE: no reference output for
 * id, or it has no such column; TB_VERIFY_EINVAL, TB_VERIFY_ENOMEM. */
int tb_reference_difference(const char *id, const char *column, const double *t, const double *x, size_t rows,
                            double *diff);

/* ---- The data base: standard orbits and systems ----
 *
 * Named orbits (gravity and orbit) and systems (bodies and tether) that
 * cases refer to (`orbit: NAME`, `system: NAME`) instead of repeating
 * numbers: testcases/database.yaml, compiled in like the cases
 * (docs/cases.md, "The data base"). Each entry says where its values come
 * from (`source`). */

#define TB_DATABASE_MAX_ENTRIES 16

typedef struct {
  char name[TB_NAME_MAX];
  char description[512];
  char source[1024];           /* where each value comes from */
  int line;                    /* of its name in the data base file */
  tb_gravity gravity;
  double altitude;             /* m above Re as given, NAN when the radius is given */
  double radius;               /* m, the CM's initial radius (perigee) */
  double eccentricity;
  double inclination;          /* rad */
} tb_database_orbit;

typedef struct {
  char name[TB_NAME_MAX];
  char description[512];
  char source[1024];
  int line;
  char orbit[TB_NAME_MAX];     /* the orbit it flies on (an orbit of the data base) */
  int nbodies;                 /* lower end first */
  tb_case_body bodies[TB_CASE_MAX_BODIES];
  tb_case_segment tether;      /* name, length, EA, damping; mass: the tether's (beads 0: a
                                  case that refers to the system gets a massless segment unless it
                                  gives beads); a chain's first segment */
  double diameter;             /* m */
  /* Every segment, lower end first: 1 for a dumbbell (tether), nbodies - 1
   * for a chain (the data base's `tether:` a list; massless segments
   * joining consecutive bodies, e.g. the elevator system). */
  int nsegments;
  tb_case_segment segments[TB_CASE_MAX_BODIES];
  double diameters[TB_CASE_MAX_BODIES]; /* m */
} tb_database_system;

typedef struct tb_database tb_database;
tb_database *tb_database_create(void);
void tb_database_free(tb_database *db);
const char *tb_database_error(const tb_database *db);
/* The built-in data base (testcases/database.yaml, compiled in). */
int tb_database_load(tb_database *db);
/* A data base file from memory (the built-in one's format; the case files'
 * rules); `source` names it in messages "file:line: field: problem". */
int tb_database_parse(tb_database *db, const char *source, const char *text, size_t length);
const char *tb_database_builtin_text(void);
int tb_database_orbit_count(const tb_database *db);
const tb_database_orbit *tb_database_orbit_at(const tb_database *db, int index);
const tb_database_orbit *tb_database_find_orbit(const tb_database *db, const char *name); /* NULL: none */
int tb_database_system_count(const tb_database *db);
const tb_database_system *tb_database_system_at(const tb_database *db, int index);
const tb_database_system *tb_database_find_system(const tb_database *db, const char *name);
/* The known names, ", "-separated (orbits, then systems), for messages. */
void tb_database_names(const tb_database *db, char *out, size_t length);

/* Derived quantities of a system on an orbit (docs/cases.md, "The data
 * base"), from tetherbench::analytic where it has them. Spherical gravity,
 * the CM on a circular orbit of the orbit's radius, the tether on the local
 * vertical; m_r = m1 m2 / (m1 + m2) of the two end bodies. */
typedef struct {
  double n;                    /* orbit rate sqrt(mu/R^3), rad/s (tb_orbit_rate) */
  double period;               /* Kepler period 2 pi sqrt(a^3/mu), s */
  double reduced_mass;         /* kg */
  double area;                 /* pi d^2 / 4, m^2 */
  double linear_density;       /* tether mass / length, kg/m */
  double material_density;     /* mass / (length pi d^2/4), kg/m^3 */
  double modulus;              /* EA / area, Pa */
  double tension;              /* massless rigid dumbbell: 3 n^2 L m_r, N */
  double stretch;              /* tension L / EA, m */
  double strain;               /* tension / EA */
  double tension_massive;      /* with the tether's mass, at the CM (its largest), N */
  double tension_upper, tension_lower; /* with the tether's mass, at the end bodies, N */
  double stretch_massive;      /* integral of T/EA along the tether, m */
  double K;                    /* elastic-dumbbell K = EA / (L m_r n^2) = 3 EA / tension */
  double stretched_length;     /* elastic-dumbbell equilibrium length (stretch, octupole term), m */
  double omega_in, omega_out;  /* rigid dumbbell libration sqrt(3) n, 2 n, rad/s */
  double omega_libration;      /* elastic-dumbbell in-plane libration (finite length, stretch), rad/s */
  double omega_out_finite;     /* elastic-dumbbell out-of-plane (finite length), rad/s */
  double omega_bobbing;        /* massless spring sqrt(EA / (L m_r)), rad/s */
  double bobbing_period;       /* 2 pi / omega_bobbing, s */
  double omega_longitudinal;   /* elastic-dumbbell longitudinal root (with the orbit's terms), rad/s */
  double omega_longitudinal_massive; /* longitudinal-modes omega[1] with the tether's mass, rad/s */
  /* A chain (nsegments > 1): the dumbbell's quantities above are NAN but n
   * and period; per segment, lower end first, the material's and the rigid
   * chain's on the local vertical (bodies at the unstretched lengths): the
   * tension 3 n^2 sum over the bodies above of m_j (x_j - x_cm) and its
   * strain. */
  int nsegments;
  struct {
    double area, linear_density, modulus, tension, strain;
  } segments[TB_CASE_MAX_BODIES];
} tb_database_derived;
/* orbit NULL: the system's own. TB_VERIFY_EINVAL with the message in
 * tb_database_error when a name is unknown or the analytic library
 * refuses the values. */
int tb_database_derive(tb_database *db, const char *system, const char *orbit, tb_database_derived *out);

/* ---- The check vocabulary: analytic solutions ---- */

#define TB_SOLUTION_MAX_KEYS 12
#define TB_SOLUTION_MAX_OUTPUTS 8
#define TB_SOLUTION_MAX_VALUES 64

/* What an output is, which decides the measures that may use it. */
typedef enum {
  TB_OUTPUT_FREQUENCY,  /* rad/s */
  TB_OUTPUT_ANGLE,      /* rad (an amplitude) */
  TB_OUTPUT_SERIES,     /* a function of the key t (max-deviation) */
  TB_OUTPUT_RATE,       /* 1/s (decay-rate) */
  TB_OUTPUT_LENGTH,     /* m (max-out-of-plane's plane offset) */
  TB_OUTPUT_OTHER       /* informative only */
} tb_output_kind;

typedef struct {
  const char *name;
  double fallback;             /* default value; NAN: none */
  const char *help;
  const char *const *choices;  /* NULL: a number; else the value is the index of a choice */
} tb_solution_key;

typedef struct {
  const char *name;
  const char *unit;
  tb_output_kind kind;
  int count;                   /* 1, or the key named "modes"/"beads" sets it (0 here) */
} tb_solution_output;

typedef struct {
  const char *name;
  const char *summary;
  const char *doc;             /* its page, docs/analytic/NAME.md */
  int nkeys;
  tb_solution_key keys[TB_SOLUTION_MAX_KEYS];
  int noutputs;
  tb_solution_output outputs[TB_SOLUTION_MAX_OUTPUTS];
} tb_solution;

typedef struct {
  int count;
  struct {
    const char *name, *unit;
    int n;                       /* values held (1 for scalars) */
    double v[TB_SOLUTION_MAX_VALUES];
  } outputs[TB_SOLUTION_MAX_OUTPUTS];
  char message[256];             /* why the evaluation failed, "" otherwise */
} tb_solution_result;

int tb_solution_count(void);
const tb_solution *tb_solution_at(int index);
const tb_solution *tb_solution_find(const char *name);
/* Evaluates s at keys[] (in s->keys order; given[k] == 0: the fallback).
 * TB_VERIFY_EINVAL with out->message when a key is missing or outside the
 * solution's domain. */
int tb_solution_evaluate(const tb_solution *s, const double *keys, const unsigned char *given,
                         tb_solution_result *out);
/* The keys s takes from a case (what a check's expected value is evaluated
 * at; NAN for keys the case does not set, whose fallback applies);
 * TB_VERIFY_ECASE with a message when s does not apply to the case. */
int tb_solution_keys_of_case(const tb_solution *s, const tb_case *c, double *keys, char *message, size_t length);

/* ---- Providers: what only a simulator can give ---- */

/* The oscillatory modes of the linearised model of case c (rad/s,
 * ascending, at most max_modes): returns the count or a negative status
 * with a message. */
typedef int (*tb_linear_modes_fn)(const tb_case *c, int max_modes, double *omega, void *user, char *message,
                                  size_t length);
/* Simulates case c (with its run section) into the table out (empty on
 * entry): 0 or a negative status with a message. */
typedef int (*tb_simulate_fn)(const tb_case *c, tb_table *out, void *user, char *message, size_t length);

/* ---- Checks on a record: validate ---- */

typedef struct {
  char name[TB_NAME_MAX];
  tb_measure measure;
  double measured, expected;
  double rel_error;            /* the compared quantity: |measured - expected| / |expected|, or the measure itself */
  double tolerance;
  int passed;
  int applicable;              /* 0: the check does not apply to this record (a bead-model check on a record
                                  of another discretisation): reported, not counted */
  const char *reason;          /* the case's reason for the tolerance */
  char hint[384];              /* for a failure: what usually causes it ("" when passed) */
} tb_check_result;

typedef struct tb_verification tb_verification;
tb_verification *tb_verification_create(void);
void tb_verification_free(tb_verification *v);
const char *tb_verification_error(const tb_verification *v);
/* The linearised-model provider for "bead-model:" expectations (checks that
 * need it fail with TB_VERIFY_EPROVIDER when none is set). */
int tb_verification_set_linear_modes(tb_verification *v, tb_linear_modes_fn fn, void *user);

/*
 * Runs every check of case c on the record t (a uniform-format table, the
 * suite's own output or any simulator's). First the record is matched to the
 * case (docs/output-format.md, "What validate requires"): its `# case:` must
 * be the case's id; metadata it carries (mu, Re, J2, J3, J4, body masses) must
 * agree with the case, or a failed check "metadata" says what disagrees; it
 * must start at t = 0 and reach the case's run length (rows after t_end are
 * not used); spectral checks need uniform sampling no coarser than the
 * case's dt_out. Returns TB_VERIFY_OK when the checks ran (whether or not
 * they passed: tb_verification_passed) or a negative status when the record
 * cannot be checked (TB_VERIFY_ERECORD, with "file:line: column: problem").
 * A check whose measured value is not finite fails; it never passes.
 */
int tb_verification_run(tb_verification *v, const tb_case *c, const tb_table *t);
int tb_verification_count(const tb_verification *v);
const tb_check_result *tb_verification_result(const tb_verification *v, int index);
int tb_verification_passed(const tb_verification *v);
/* The verdict as bytes, for another process of the same build (the
 * processes of an MPI job: tetherbench suite --mpi): the results, each
 * reason stored as which check of case c (the case it was run on) it
 * belongs to. *bytes from malloc, the caller frees. restore: into v, given
 * the same case (read by that process), whose reasons the results then
 * point to; TB_VERIFY_EINVAL when the bytes are not a saved verdict of a
 * case with that many checks. */
int tb_verification_save(const tb_verification *v, const tb_case *c, void **bytes, size_t *size);
int tb_verification_restore(tb_verification *v, const tb_case *c, const void *bytes, size_t size);

/* ---- Convergence studies ---- */

#define TB_STUDY_MAX_RESOLUTIONS 16

typedef struct tb_study tb_study;
tb_study *tb_study_create(void);
void tb_study_free(tb_study *s);
const char *tb_study_error(const tb_study *s);
/* Called before each resolution's simulation with its index and bead count
 * (the case's own, or -1 with several segments, in an rtol study). */
typedef void (*tb_study_progress_fn)(int index, int count, int beads, void *user);

/*
 * Bead-count convergence of the frequency checks of case c (which needs a
 * massive segment): simulates c at each beads[i] (increasing) with simulate,
 * runs its checks (linear_modes for "bead-model:" ones, may be NULL
 * otherwise), and fits the observed order of each frequency check: against
 * its expected value when that does not depend on N (a continuum solution),
 * else from successive differences. expect_order NAN: no order expected;
 * else each fitted order must be within order_tolerance of it, except for
 * checks marked every_n (their order is fitted and reported; they must pass
 * at every N instead). progress may be NULL.
 */
int tb_study_run(tb_study *s, const tb_case *c, const int *beads, int count, double expect_order,
                 double order_tolerance, tb_simulate_fn simulate, tb_linear_modes_fn linear_modes, void *user,
                 tb_study_progress_fn progress, void *progress_user);
/*
 * tb_study_run in three steps, for a caller that runs the resolutions in
 * parallel (tetherbench::runner's tb_runner_run_many): tb_study_begin checks
 * the arguments and sets the study up; tb_study_resolution simulates and
 * checks resolution index (0 .. count - 1; c is the case given to begin,
 * user the providers' own: one per thread, e.g. a tb_runner each) and
 * writes only that resolution's results, so calls for distinct indices may
 * run at the same time on distinct threads (never with begin or end);
 * tb_study_end, after every resolution, fits the orders. Whatever order the
 * resolutions ran in, the results and the message of a failure (that of the
 * first failed resolution in bead order) are tb_study_run's.
 */
int tb_study_begin(tb_study *s, const tb_case *c, const int *beads, int count);
int tb_study_resolution(tb_study *s, const tb_case *c, int index, tb_simulate_fn simulate,
                        tb_linear_modes_fn linear_modes, void *user);
int tb_study_end(tb_study *s, double expect_order, double order_tolerance);
/* What tb_study_resolution (or tb_study_histories_resolution) wrote for
 * resolution index (its status, message and each check's value there, or
 * its record of the studied columns) as bytes, for another process of the
 * same build (tetherbench converge --mpi); *bytes from malloc, the caller
 * frees. restore: into a study begun with the same arguments, before its
 * end; TB_VERIFY_EINVAL when the bytes are not that resolution of such a
 * study. */
int tb_study_resolution_save(const tb_study *s, int index, void **bytes, size_t *size);
int tb_study_resolution_restore(tb_study *s, int index, const void *bytes, size_t size);
int tb_study_passed(const tb_study *s);
int tb_study_mode_count(const tb_study *s);  /* frequency checks studied */
typedef struct {
  const char *name, *expected_from;
  int count;
  int beads[TB_STUDY_MAX_RESOLUTIONS];
  double measured[TB_STUDY_MAX_RESOLUTIONS], expected[TB_STUDY_MAX_RESOLUTIONS];
  int passed[TB_STUDY_MAX_RESOLUTIONS];
  int fitted;                  /* whether an order was fitted */
  tb_convergence fit;
  int order_ok;                /* within the expected order, or none expected */
  int every_n;
} tb_study_mode;
const tb_study_mode *tb_study_mode_at(const tb_study *s, int index);

/*
 * Self-convergence of histories, for cases with no closed form (the
 * Working Group's): simulates c at each level, in beads (levels[i] bead
 * counts, increasing) or in rtol (levels[i] tolerances, decreasing), and for
 * each column takes the successive differences d_i = max over the rows of
 * |x_{i+1}(t) - x_i(t)| (the records share their rows: same t_end and
 * dt_out). The order is fitted against the resolution N = beads or 1/rtol
 * (tb_convergence_fit_differences), and Richardson gives the finest
 * record's error, with bars from the order's standard error. columns NULL
 * (ncolumns 0): the columns of c's reference checks. expect_order NAN: none
 * expected; else each fitted order must be within order_tolerance. A
 * column's order is not required of a column that converged beyond
 * measurement (every d zero).
 */
typedef enum { TB_STUDY_IN_BEADS = 0, TB_STUDY_IN_RTOL = 1 } tb_study_axis;
int tb_study_run_histories(tb_study *s, const tb_case *c, tb_study_axis axis, const double *levels, int count,
                           const char *const *columns, int ncolumns, double expect_order, double order_tolerance,
                           tb_simulate_fn simulate, void *user, tb_study_progress_fn progress, void *progress_user);
/*
 * tb_study_run_histories in three steps, for a caller that runs the levels
 * in parallel (as tb_study_begin, _resolution, _end for frequencies):
 * _begin checks the arguments and sets the study up; _resolution simulates
 * level index and keeps its record of t and the studied columns, writing
 * only that level's slot (distinct indices may run at the same time on
 * distinct threads, each with its own user); _end, after every level,
 * takes the differences, fits the orders and releases the records. The
 * results, and the message of a failure (that of the first failed level in
 * level order), do not depend on the order the levels ran in.
 * tb_study_resolution_save/restore carry a level's record between
 * processes.
 */
int tb_study_histories_begin(tb_study *s, const tb_case *c, tb_study_axis axis, const double *levels, int count,
                             const char *const *columns, int ncolumns);
int tb_study_histories_resolution(tb_study *s, const tb_case *c, int index, tb_simulate_fn simulate, void *user);
int tb_study_histories_end(tb_study *s, double expect_order, double order_tolerance);
int tb_study_history_count(const tb_study *s);  /* columns studied */
typedef struct {
  const char *column;
  int count;                                     /* resolutions */
  double level[TB_STUDY_MAX_RESOLUTIONS];        /* beads or rtol */
  double difference[TB_STUDY_MAX_RESOLUTIONS];   /* d_i, i < count - 1 (column units) */
  double scale;                                  /* max |x| over the finest record */
  int fitted;                                    /* whether the order fit succeeded */
  tb_convergence fit;          /* order in N = beads or 1/rtol; extrap_error: the finest record's error */
  double error_low, error_high;  /* that error with the order + and - its standard error (NAN: no
                                    standard error, three resolutions; high INFINITY: order - stderr <= 0) */
  int order_ok;
} tb_study_history;
const tb_study_history *tb_study_history_at(const tb_study *s, int index);

/* ---- Simulator manifests (docs/reports.md) ----
 *
 * What a simulator is and models, after the 1987 Working Group's
 * questionnaire: a YAML file per simulator (a result set's manifest.yaml,
 * the suite's own testcases/simulators/tetherbench.yaml), read with the case
 * files' rules (one document, unknown keys refused, portable numbers).
 * The attribute matrix of a report is tb_manifest.attributes against
 * tb_manifest_attribute_at(0 .. count - 1), each with its abbreviation.
 */
#define TB_MANIFEST_MAX_ATTRIBUTES 40

typedef struct {
  const char *group;   /* the manifest's key: end_masses, tether.structure, tether.properties, control,
                          environment, restrictions */
  const char *item;    /* the item written in the manifest (fixed, lumped-mass, atmosphere, ...) */
  const char *abbrev;  /* its column in the attribute matrix */
  const char *meaning;
  int graded;          /* environment: none (0), simple (1) or complex (2); else present (1) or not */
} tb_manifest_attribute;
int tb_manifest_attribute_count(void);
const tb_manifest_attribute *tb_manifest_attribute_at(int index);

typedef struct {
  char source[256];
  char name[64];
  char institute[256], features[512], derived_from[128], stage[32], language[64];
  char availability[256], outputs[256], documentation[256], category[64];
  int interactive;             /* 1, 0, or -1: not said */
  double cpu_per_orbit;        /* CPU seconds per orbit with 10 masses; NAN: not given */
  int cpu_measured;            /* "measured": the report times the suite's own simulator */
  unsigned char attributes[TB_MANIFEST_MAX_ATTRIBUTES]; /* by tb_manifest_attribute index */
} tb_manifest;

/* Reads a manifest from memory (source names it in messages) or a file:
 * TB_VERIFY_OK, or TB_VERIFY_ECASE / _EIO / _ENOMEM / _EINVAL with
 * "file:line: field: what is wrong" in error. allow_measured: whether
 * cpu_per_orbit_10_masses may be "measured" (the suite's own manifest). */
int tb_manifest_parse(tb_manifest *m, const char *source, const char *text, size_t length, int allow_measured,
                      char *error, size_t error_size);
int tb_manifest_load(tb_manifest *m, const char *path, int allow_measured, char *error, size_t error_size);

#ifdef __cplusplus
}
#endif
#endif
