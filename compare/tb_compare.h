/*
 * tb_compare.h - the comparator: frequency extraction from uniformly sampled
 * records, reading the uniform CSV output format, and convergence-order fits.
 *
 * Status codes: TB_COMPARE_OK (0) or negative; functions that can fail on
 * input take a caller buffer `err` (may be NULL) that receives a printable
 * message. No global mutable state.
 */
#ifndef TB_COMPARE_H
#define TB_COMPARE_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

enum {
  TB_COMPARE_OK = 0,
  TB_COMPARE_EINVAL = -1,   /* bad argument (too few samples, bad dt, ...) */
  TB_COMPARE_EIO = -2,      /* file cannot be opened or read */
  TB_COMPARE_EFORMAT = -3,  /* file is not valid uniform CSV; err says file:line: field: problem */
  TB_COMPARE_ENOMEM = -4,
  TB_COMPARE_ENOTFOUND = -5 /* no such column / metadata key */
};

/* ---- Spectrum ---- */

/* One spectral line of x(t) = offset + sum A cos(omega t + phase), t = t0 + i dt. */
typedef struct {
  double omega;      /* rad/s, > 0 */
  double amplitude;  /* A >= 0, same unit as the signal */
  double phase;      /* rad, at t = t0 (the first sample), in (-pi, pi] */
} tb_peak;

/*
 * Finds up to max_peaks spectral lines of a real, uniformly sampled record
 * x[0..count-1] with sample interval dt, strongest first. The mean is removed;
 * the FFT of the windowed record (FFTW) locates each line and a NAFF-style
 * refinement (maximising the windowed projection, then subtracting the line
 * and repeating) fixes frequency, amplitude and phase. Lines closer than about
 * two FFT bins are resolved by the successive subtraction and a final joint
 * least-squares fit of all amplitudes and phases.
 * Returns the number of peaks found (>= 0) or a negative status.
 *
 * Details (docs/comparator.md): the window is Hann^2; frequency, amplitude and
 * phase of every line come from a weighted nonlinear least-squares fit of the
 * real model, so the e^{+i omega t} image of a real line does not bias them.
 * The search stops before max_peaks when the next peak of the residual
 * spectrum is not above its noise floor (false-alarm probability 1e-6 per
 * search) or is weaker than 1e-9 of the strongest line, so fewer lines than
 * asked for is normal. At most (count/4 - 1)/3 lines are fitted.
 * Lines not asked for (max_peaks too small) still bias the ones found: ask
 * for every line within ~20 FFT bins that is stronger than the accuracy you
 * need. count >= 16, dt > 0 and finite, t0 finite, every sample finite,
 * max_peaks >= 1, else TB_COMPARE_EINVAL with a message in err.
 * Not thread-safe against other FFTW planner calls (FFTW's planner is global).
 */
int tb_spectrum_peaks(const double *x, size_t count, double dt, double t0,
                      int max_peaks, tb_peak *peaks, char *err, size_t errlen);

/* ---- The uniform CSV format (docs/output-format.md) ---- */

typedef struct tb_table tb_table;

/* Reads a uniform-format CSV file. Returns NULL on failure with a message
 * "file:line: field: problem" in err. The caller owns the table (tb_table_free).
 * The field is a column name, or "tetherbench-csv" (first line), "header",
 * "row" (field count, '#' line among the rows) or "line" (NUL byte); e.g.
 *   run.csv:7: cm.rx: not a number: 'abc'
 *   run.csv:9: t: not strictly increasing
 *   run.csv:5: row: 12 fields, header has 13
 * A file that cannot be opened gives "file: cannot open: reason". Lines are
 * numbered from 1 and may be of any length. */
tb_table *tb_table_read(const char *path, char *err, size_t errlen);
/* The same, with the reason as a status: TB_COMPARE_OK (*table set),
 * TB_COMPARE_EIO, TB_COMPARE_EFORMAT, TB_COMPARE_ENOMEM or TB_COMPARE_EINVAL
 * (NULL argument); *table is NULL on failure. */
int tb_table_load(const char *path, tb_table **table, char *err, size_t errlen);
void tb_table_free(tb_table *table);

size_t tb_table_rows(const tb_table *table);
size_t tb_table_columns(const tb_table *table);
const char *tb_table_column_name(const tb_table *table, size_t index);
/* Column values (rows() long), owned by the table; NULL when no such column. */
const double *tb_table_column(const tb_table *table, const char *name);
/* Value of the metadata line "# key: value" (owned by the table); NULL when absent. */
const char *tb_table_meta(const tb_table *table, const char *key);

/* ---- Convergence ---- */

typedef struct {
  double order;         /* observed order p in error ~ C N^-p (least squares) */
  double order_stderr;  /* standard error of p from the fit */
  double extrapolated;  /* Richardson-extrapolated value from the two finest N */
  double extrap_error;  /* error estimate: |extrapolated - finest| */
} tb_convergence;

/* Fits values[i] measured at resolutions N[i] (increasing): order from the
 * errors |values - exact| when exact is finite, else from successive
 * differences; Richardson extrapolation with the fitted order. count >= 3
 * (>= 2 when exact is given). exact is a finite value or NAN (unknown).
 *   - order_stderr is sqrt(cov11) of gsl_fit_linear (from the residuals of
 *     the log-log fit); NAN when the fit has only two points (no residual).
 *   - every error (or difference) zero: order = INFINITY, order_stderr = 0,
 *     extrapolated = the finest value, extrap_error = 0, status OK.
 *   - some but not all zero: TB_COMPARE_EINVAL (log 0; drop that point).
 *   - fitted order <= 0 (not converging): status OK, extrapolated = NAN,
 *     extrap_error = INFINITY.
 * TB_COMPARE_EINVAL also for too few points, N not strictly increasing,
 * N <= 0 or a non-finite N or value. */
int tb_convergence_fit(const double *N, const double *values, int count, double exact,
                       tb_convergence *out, char *err, size_t errlen);

#ifdef __cplusplus
}
#endif
#endif
