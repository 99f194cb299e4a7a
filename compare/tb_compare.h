/*
 * tb_compare.h - the comparator: spectral lines of uniformly sampled records,
 * the uniform CSV format (docs/output-format.md) as a table of columns, and
 * convergence-order fits.
 *
 * Conventions, as in every tetherbench library: functions return int status
 * codes, TB_COMPARE_OK (0) or this library's own negative range (-200 to
 * -299); tb_compare_strerror() names any of them. Objects are opaque handles
 * made with _create and released with _free (which accepts NULL); the
 * message of a handle's last failure is held by the handle (_error). Every
 * entry point checks its pointers. No global mutable state; distinct handles
 * may be used from distinct threads. FFTW's planner, used by
 * tb_spectrum_analyse, is process-global: the first tb_spectrum_analyse
 * calls fftw_make_planner_thread_safe() (once), after which concurrent calls
 * are safe; a program that plans FFTW transforms of its own on other threads
 * should call it itself before starting them (docs/library.md).
 */
#ifndef TB_COMPARE_H
#define TB_COMPARE_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

enum {
  TB_COMPARE_OK = 0,
  TB_COMPARE_EINVAL = -201,   /* bad argument: too few samples, bad dt, NULL, ... */
  TB_COMPARE_EIO = -202,      /* the file cannot be opened or read */
  TB_COMPARE_EFORMAT = -203,  /* not valid uniform CSV; the message says file:line: field: problem */
  TB_COMPARE_ENOMEM = -204,
  TB_COMPARE_ENOTFOUND = -205, /* no such column or metadata key */
  TB_COMPARE_ELIMIT = -206    /* the input exceeds a size limit (tb_table_limits) */
};
const char *tb_compare_strerror(int status);

/* ---- Spectrum ---- */

/* One spectral line of x(t) = offset + sum A cos(omega t + phase), t = t0 + i dt. */
typedef struct {
  double omega;      /* rad/s, > 0 */
  double amplitude;  /* A >= 0, same unit as the signal */
  double phase;      /* rad, at t = t0 (the first sample), in (-pi, pi] */
} tb_peak;

typedef struct tb_spectrum tb_spectrum;
tb_spectrum *tb_spectrum_create(void);
void tb_spectrum_free(tb_spectrum *s);
/* "" after a successful tb_spectrum_analyse; never NULL. */
const char *tb_spectrum_error(const tb_spectrum *s);

/*
 * Finds up to max_peaks spectral lines of a real, uniformly sampled record
 * x[0..count-1] with sample interval dt, strongest first, into peaks (caller
 * owned, max_peaks long). The mean is removed; the FFT of the windowed record
 * (FFTW) locates each line and a NAFF-style refinement (maximising the
 * windowed projection, then subtracting the line and repeating) fixes
 * frequency, amplitude and phase. Lines closer than about two FFT bins are
 * resolved by the successive subtraction and a final joint least-squares fit
 * of all amplitudes and phases. Returns the number of lines found (>= 0) or a
 * negative status.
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
 * max_peaks >= 1, else TB_COMPARE_EINVAL.
 */
int tb_spectrum_analyse(tb_spectrum *s, const double *x, size_t count, double dt, double t0,
                        int max_peaks, tb_peak *peaks);

/*
 * The amplitude spectrum of x[0..count-1] (sample interval dt), for plots:
 * the mean removed, a Hann window, zero-padded to the smallest power of two
 * of at least pad * count samples (pad >= 1; zero-padding interpolates
 * between the record's own bins, 2 pi / (count dt) apart), one real FFT
 * (FFTW). Bin k (0 .. tb_spectrum_amplitude_bins(count, pad) - 1) is at
 * omega[k] = 2 pi k / (padded dt) rad/s, and amplitude[k] is scaled so that
 * a line A cos(omega t) on a bin shows as A. Arrays are the caller's, that
 * many long. count >= 16, dt > 0 and finite, every sample finite, pad 1 to
 * 64, else TB_COMPARE_EINVAL; TB_COMPARE_ENOMEM. Thread-safe as
 * tb_spectrum_analyse.
 */
size_t tb_spectrum_amplitude_bins(size_t count, int pad);
int tb_spectrum_amplitude(const double *x, size_t count, double dt, int pad, double *omega, double *amplitude);
/* ---- The uniform CSV format (docs/output-format.md) ---- */

typedef struct tb_table tb_table;

/* Bounds on what a reader accepts, so that a hostile or runaway file (a
 * device, 1e6 columns, a line without end) fails with TB_COMPARE_ELIMIT
 * instead of exhausting memory. Zero fields keep the default. Messages:
 *   run.csv:3: line: longer than 16777216 bytes   (not counting "\n" or "\r\n")
 *   run.csv:2: header: 1000000 columns, more than the limit of 100000
 *   run.csv:9: row: 8 rows of 3 columns, more than the limit of 20 cells
 * tb_table_set_limits: TB_COMPARE_EINVAL (limits unchanged) for
 * max_line_bytes below 20 (the first line's length) or for a field so large
 * that sizes computed from it could overflow. Limits stay with the handle. */
typedef struct {
  size_t max_line_bytes; /* default 16 MiB */
  size_t max_columns;    /* default 100000 */
  size_t max_cells;      /* rows x columns, default 1.5e8 (1.2 GB of doubles) */
} tb_table_limits;

tb_table *tb_table_create(void);
void tb_table_free(tb_table *t);
/* The last failure's message, "file:line: field: problem" for format errors
 * (the field is a column name, or tetherbench-csv, header, row, line); ""
 * after success. Text of the file in a message (names, fields, values) is cut
 * to 60 bytes ("..." appended) and every byte outside printable ASCII is
 * written as \xHH. Never NULL (a fixed text for a NULL table). */
const char *tb_table_error(const tb_table *t);
int tb_table_set_limits(tb_table *t, const tb_table_limits *limits);
/* Whether the readers also take a plain CSV: no "# tetherbench-csv: 1"
 * line, the first line the header (or a '#' comment before it), no
 * metadata. Off by default: validate needs the format's metadata. After a
 * read, tb_table_is_plain says whether the file was plain (1) or not (0). */
int tb_table_set_accept_plain(tb_table *t, int on);
int tb_table_is_plain(const tb_table *t);

/*
 * Reads a uniform-format CSV file into t (replacing its contents). Messages,
 * e.g.:
 *   run.csv:7: cm.rx: not a number: 'abc'
 *   run.csv:9: t: not strictly increasing
 *   run.csv:5: row: 12 fields, header has 13
 *   run.csv: cannot open: No such file or directory
 * Statuses: TB_COMPARE_OK, _EIO, _EFORMAT, _ELIMIT, _ENOMEM, _EINVAL.
 * Lines are numbered from 1. Devices and pipes are read as streams, within
 * the limits.
 */
int tb_table_load(tb_table *t, const char *path);
/* The same from memory; `name` is the file name used in messages. text is
 * `length` bytes (no terminator needed) and must not point into t's own
 * contents, which are replaced (name may: it is copied first). */
int tb_table_parse(tb_table *t, const char *name, const char *text, size_t length);

/* Building a table from a program's own arrays (then checked like a file):
 * columns are copied; every column must have the same number of rows; the
 * first column must be "t". Names follow the header rules of the format. */
int tb_table_add_column(tb_table *t, const char *name, const double *values, size_t rows);
int tb_table_set_meta(tb_table *t, const char *key, const char *value);
/*
 * Details of the two above. Messages are those of a file without the line,
 * with the table's name (tb_table_name: "(arrays)" until tb_table_set_name,
 * or the file of the last load/parse), e.g.
 *   (arrays): header: first column must be 't', found 'x'
 *   (arrays): t: not strictly increasing at row 4
 *   (arrays): cm.rx: not finite at row 3
 *   (arrays): cm.rx: 9 rows, the table has 10
 * Rows are counted from 0 (the index into values). The first column must be
 * "t" with at least one row, finite and strictly increasing; a name must also
 * be writable as a header: no comma, no line break. Metadata keys: non-empty,
 * not starting with a space or tab, without ": " or a line break, and not
 * already present (duplicates are errors, as in files); values without a line
 * break. Statuses: _EFORMAT, _ELIMIT (max_columns, max_cells), _ENOMEM,
 * _EINVAL (NULL). A failed call leaves the table as it was. Columns may also
 * be added to a table that was read (same row count).
 */
/* Writes t as a uniform-format file (docs/output-format.md): the format's
 * first line, the metadata in the order set, the header, every row at
 * %.17g. Atomically: a temporary file beside path, renamed into place when
 * complete, so a failure leaves an existing file as it was and no temporary
 * behind. path "-": standard output (not atomic). An existing path that is
 * not a regular file is refused. Statuses: _EIO (with "path: reason"),
 * _ENOMEM, _EINVAL (NULL, empty path, no columns). */
int tb_table_write(tb_table *t, const char *path);
/* Addition: sets the name messages use (copied). */
int tb_table_set_name(tb_table *t, const char *name);

/* The name the table's messages use (the path, or tb_table_parse's name). */
const char *tb_table_name(const tb_table *t);
size_t tb_table_rows(const tb_table *t);
size_t tb_table_columns(const tb_table *t);
const char *tb_table_column_name(const tb_table *t, size_t index);
/* Column values (rows() long), owned by the table; NULL when no such column. */
const double *tb_table_column(const tb_table *t, const char *name);
/* File line of the header, for messages about columns; 0 when built from
 * arrays. */
size_t tb_table_header_line(const tb_table *t);
/* File line of data row `row` (0-based), for messages; 0 when built from
 * arrays (or no such row). */
size_t tb_table_row_line(const tb_table *t, size_t row);
/* Metadata "# key: value": the value (owned by the table) or NULL, and the
 * line it was on (0 when absent or set with tb_table_set_meta). */
const char *tb_table_meta(const tb_table *t, const char *key);
size_t tb_table_meta_line(const tb_table *t, const char *key);
size_t tb_table_meta_count(const tb_table *t);
const char *tb_table_meta_key(const tb_table *t, size_t index);

/* ---- Convergence ---- */

typedef struct {
  double order;         /* observed order p in error ~ C N^-p (least squares) */
  double order_stderr;  /* standard error of p from the fit */
  double extrapolated;  /* Richardson-extrapolated value from the two finest N */
  double extrap_error;  /* error estimate: |extrapolated - finest| */
  char message[256];    /* why the fit failed, "" on success */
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
 * N <= 0 or a non-finite N or value; out->message says which (and the four
 * results are NAN). out NULL: TB_COMPARE_EINVAL, nothing written. */
int tb_convergence_fit(const double *N, const double *values, int count, double exact, tb_convergence *out);
/* The same fit from the successive differences themselves, for a quantity
 * with no single value (a history): d[i] >= 0 is a norm of v_{i+1} - v_i,
 * i = 0 .. count - 2, attributed to N[i]; count >= 3 resolutions. order and
 * order_stderr as above (all d zero: INFINITY and 0); extrapolated is NAN;
 * extrap_error is the Richardson estimate of the finest resolution's error,
 * d[count-2] / ((N[count-1] / N[count-2])^p - 1) (INFINITY when p <= 0).
 * TB_COMPARE_EINVAL as above, and for a negative or non-finite d. */
int tb_convergence_fit_differences(const double *N, const double *d, int count, tb_convergence *out);

#ifdef __cplusplus
}
#endif
#endif
