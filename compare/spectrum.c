/*
 * spectrum.c - spectral lines of a uniformly sampled real record.
 *
 * Method (NAFF after Laskar, finished by least squares; docs/comparator.md):
 *   1. remove the window-weighted mean;
 *   2. window with Hann^2, FFT (FFTW, zero-padded x4) and take the largest
 *      bin above DC as the coarse frequency;
 *   3. refine it with Brent's minimiser on -|sum w r e^{-i u s}|^2 inside
 *      +-1 padded bin (the classical NAFF step);
 *   4. remove what NAFF leaves (the leak of the e^{+iut} image of a real line,
 *      ~1e-7 relative with 15 cycles) by a weighted nonlinear least-squares fit
 *      of the real model c + a cos(us) + b sin(us) (gsl_multifit_nlinear);
 *   5. refit all lines found so far jointly (same weights), subtract them from
 *      the record and repeat from 2 for the next line.
 * The joint fit after each new line is what resolves lines one or two FFT
 * bins apart. The search stops at max_peaks lines, when the next peak is not
 * above the noise floor of the residual spectrum, or when the next line is
 * weaker than TB_REL_FLOOR times the strongest.
 *
 * Time inside this file is the centred sample index s_i = i - (n-1)/2 (exact
 * in binary) and frequency is u = omega dt (rad/sample): the centred origin
 * decorrelates frequency from phase in the fits; results are converted to
 * omega and to the phase at t0 at the end.
 *
 * Thread safety: no global state here. FFTW's planner (fftw_plan_*,
 * fftw_destroy_plan) is process-global and not thread-safe, so the first
 * call makes it so with FFTW's own fftw_make_planner_thread_safe (libfftw3
 * >= 3.3.5, libfftw3_threads), once (pthread_once); fftw_execute is
 * thread-safe anyway.
 * GSL's error handler is never triggered on validated input (the Brent bracket
 * is checked before gsl_min_fminimizer_set), so the caller's handler choice is
 * left alone.
 */
#include "tb_compare.h"

#include <fftw3.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_min.h>
#include <gsl/gsl_multifit.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_statistics_double.h>
#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#if defined(__GNUC__)
#define PRINTF_LIKE(f, a) __attribute__((format(printf, f, a)))
#else
#define PRINTF_LIKE(f, a)
#endif

/* fftw_make_planner_thread_safe, once per process, before the first plan. */
static pthread_once_t planner_once = PTHREAD_ONCE_INIT;

/* Hann^p window order: p = 2 gives sidelobes falling as f^-5 and a main lobe
 * of +-3 bins, a good compromise between leakage and resolution. */
#define WINDOW_ORDER 2
/* Zero-padding factor of the coarse FFT: the coarse peak is then within 1/8
 * record bin, well inside the Brent bracket. */
#define PAD_FACTOR 4
/* Lines weaker than this fraction of the strongest are not reported: below it
 * the residual is round-off and leakage, not signal. */
#define TB_REL_FLOOR 1e-9
/* Lines below this times max |x| are round-off of the samples themselves (a
 * constant record leaves a rounding-level offset that looks like a DC lobe). */
#define ROUNDOFF_FLOOR (1e3 * 2.220446049250313e-16)
/* False-alarm probability per search for declaring a noise peak a line. */
#define NOISE_PFA 1e-6
/* A new line closer than this (in record bins, 2 pi / n rad/sample) to one
 * already found is the remnant of an imperfect subtraction, not a new line. */
#define MIN_SEPARATION_BINS 0.5
/* Minimum number of samples per fitted parameter. */
#define SAMPLES_PER_PARAM 4
/* Iteration limits of the minimisers. */
#define BRENT_MAX_ITER 200
#define BRENT_REL_TOL 1e-14
#define FIT_MAX_ITER 100
#define FIT_STEP_TOL 1e-15

/* The handle: the last call's message (reused by every call; the work
 * arrays depend on the record length and are allocated per call). */
struct tb_spectrum {
  char message[256];
};

tb_spectrum *tb_spectrum_create(void) { return calloc(1, sizeof(tb_spectrum)); }

void tb_spectrum_free(tb_spectrum *s) { free(s); }

const char *tb_spectrum_error(const tb_spectrum *s) { return s ? s->message : "tb_spectrum_error: NULL handle"; }

PRINTF_LIKE(3, 4)
static int fail(tb_spectrum *s, int status, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(s->message, sizeof s->message, fmt, ap);
  va_end(ap);
  return status;
}

/* Centred sample index of sample i. */
static double centred(size_t i, size_t n)
{
  return (double)i - 0.5 * (double)(n - 1);
}

/* Smallest 2^a 3^b 5^c 7^d >= n (fast FFTW sizes). */
static size_t smooth_size(size_t n)
{
  for (size_t m = n;; m++) {
    size_t r = m;
    static const size_t primes[] = {2, 3, 5, 7};
    for (size_t k = 0; k < 4; k++)
      while (r % primes[k] == 0) r /= primes[k];
    if (r == 1) return m;
  }
}

/* ---- model evaluation ---- */

/* Parameter layout: x[0] = offset c, then for line k: x[1+3k] = u,
 * x[2+3k] = a (cos coefficient), x[3+3k] = b (sin coefficient). */
typedef struct {
  const double *y; /* data being fitted */
  size_t n;
  size_t lines;
} fit_ctx;

static int model_f(const gsl_vector *x, void *data, gsl_vector *f)
{
  const fit_ctx *ctx = data;
  const double c = gsl_vector_get(x, 0);
  for (size_t i = 0; i < ctx->n; i++) {
    const double s = centred(i, ctx->n);
    double m = c;
    for (size_t k = 0; k < ctx->lines; k++) {
      const double u = gsl_vector_get(x, 1 + 3 * k);
      m += gsl_vector_get(x, 2 + 3 * k) * cos(u * s) + gsl_vector_get(x, 3 + 3 * k) * sin(u * s);
    }
    gsl_vector_set(f, i, m - ctx->y[i]);
  }
  return GSL_SUCCESS;
}

static int model_df(const gsl_vector *x, void *data, gsl_matrix *J)
{
  const fit_ctx *ctx = data;
  for (size_t i = 0; i < ctx->n; i++) {
    const double s = centred(i, ctx->n);
    gsl_matrix_set(J, i, 0, 1.0);
    for (size_t k = 0; k < ctx->lines; k++) {
      const double u = gsl_vector_get(x, 1 + 3 * k);
      const double a = gsl_vector_get(x, 2 + 3 * k);
      const double b = gsl_vector_get(x, 3 + 3 * k);
      const double cs = cos(u * s), sn = sin(u * s);
      gsl_matrix_set(J, i, 1 + 3 * k, s * (b * cs - a * sn));
      gsl_matrix_set(J, i, 2 + 3 * k, cs);
      gsl_matrix_set(J, i, 3 + 3 * k, sn);
    }
  }
  return GSL_SUCCESS;
}

/* out[i] = y[i] - model(params)[i] */
static void residual(const double *y, size_t n, const double *params, size_t lines, double *out)
{
  for (size_t i = 0; i < n; i++) {
    const double s = centred(i, n);
    double m = params[0];
    for (size_t k = 0; k < lines; k++) {
      const double u = params[1 + 3 * k];
      m += params[2 + 3 * k] * cos(u * s) + params[3 + 3 * k] * sin(u * s);
    }
    out[i] = y[i] - m;
  }
}

/* Weighted nonlinear least squares of the model with `lines` lines to y,
 * weights w, starting from and returning params (1 + 3 lines values).
 * Returns 0, or -1 when GSL fails or the result is not finite (params are then
 * left unchanged). The iteration stops when a step changes no frequency by
 * more than FIT_STEP_TOL relative and no coefficient by more than FIT_STEP_TOL
 * of the largest amplitude, or when no step reduces the cost any more (the
 * round-off floor). */
static int fit_lines(const double *y, const gsl_vector *w, size_t n, size_t lines,
                     double *params)
{
  const size_t p = 1 + 3 * lines;
  fit_ctx ctx = {y, n, lines};
  gsl_multifit_nlinear_fdf fdf = {0};
  fdf.f = model_f;
  fdf.df = model_df;
  fdf.n = n;
  fdf.p = p;
  fdf.params = &ctx;
  gsl_multifit_nlinear_parameters par = gsl_multifit_nlinear_default_parameters();
  gsl_multifit_nlinear_workspace *ws = gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &par, n, p);
  double *prev = malloc(p * sizeof *prev);
  if (!ws || !prev) {
    if (ws) gsl_multifit_nlinear_free(ws);
    free(prev);
    return -1;
  }
  gsl_vector_view x0 = gsl_vector_view_array(params, p);
  int result = -1;
  if (gsl_multifit_nlinear_winit(&x0.vector, w, &fdf, ws) != GSL_SUCCESS) goto done;
  for (int iter = 0; iter < FIT_MAX_ITER; iter++) {
    const gsl_vector *x = gsl_multifit_nlinear_position(ws);
    for (size_t j = 0; j < p; j++) prev[j] = gsl_vector_get(x, j);
    const int status = gsl_multifit_nlinear_iterate(ws);
    if (status == GSL_ENOPROG) break; /* at the round-off floor */
    if (status != GSL_SUCCESS) goto done;
    x = gsl_multifit_nlinear_position(ws);
    double amp = 0.0;
    for (size_t k = 0; k < lines; k++)
      amp = fmax(amp, hypot(gsl_vector_get(x, 2 + 3 * k), gsl_vector_get(x, 3 + 3 * k)));
    double change = 0.0;
    for (size_t j = 0; j < p; j++) {
      const double d = fabs(gsl_vector_get(x, j) - prev[j]);
      const double scale = (j % 3 == 1) ? fabs(prev[j]) : amp;
      change = fmax(change, scale > 0.0 ? d / scale : d);
    }
    if (change < FIT_STEP_TOL) break;
  }
  {
    const gsl_vector *x = gsl_multifit_nlinear_position(ws);
    for (size_t j = 0; j < p; j++)
      if (!isfinite(gsl_vector_get(x, j))) goto done;
    for (size_t j = 0; j < p; j++) params[j] = gsl_vector_get(x, j);
    result = 0;
  }
done:
  gsl_multifit_nlinear_free(ws);
  free(prev);
  return result;
}

/* ---- NAFF step ---- */

typedef struct {
  const double *wr; /* window times residual */
  size_t n;
} proj_ctx;

/* -|sum_i w_i r_i e^{-i u s_i}|^2 */
static double neg_projection(double u, void *data)
{
  const proj_ctx *ctx = data;
  double re = 0.0, im = 0.0;
  for (size_t i = 0; i < ctx->n; i++) {
    const double s = centred(i, ctx->n);
    re += ctx->wr[i] * cos(u * s);
    im -= ctx->wr[i] * sin(u * s);
  }
  return -(re * re + im * im);
}

/* Maximises the windowed projection in [lo, hi] around mid (Brent). Returns
 * the best u found; mid itself when the bracket does not enclose a maximum
 * (flat or rounding-level ties), which GSL would otherwise report as an error. */
static double naff_refine(const double *wr, size_t n, double lo, double mid, double hi)
{
  proj_ctx ctx = {wr, n};
  gsl_function F = {neg_projection, &ctx};
  const double flo = neg_projection(lo, &ctx), fmid = neg_projection(mid, &ctx),
               fhi = neg_projection(hi, &ctx);
  if (!(fmid < flo && fmid < fhi)) return mid;
  gsl_min_fminimizer *mz = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
  if (!mz) return mid;
  double best = mid;
  if (gsl_min_fminimizer_set_with_values(mz, &F, mid, fmid, lo, flo, hi, fhi) == GSL_SUCCESS) {
    for (int iter = 0; iter < BRENT_MAX_ITER; iter++) {
      if (gsl_min_fminimizer_iterate(mz) != GSL_SUCCESS) break;
      const double a = gsl_min_fminimizer_x_lower(mz), b = gsl_min_fminimizer_x_upper(mz);
      if (gsl_min_test_interval(a, b, 0.0, BRENT_REL_TOL) == GSL_SUCCESS) break;
    }
    best = gsl_min_fminimizer_x_minimum(mz);
  }
  gsl_min_fminimizer_free(mz);
  return best;
}

/* Weighted linear least squares of c + a cos(us) + b sin(us) to r at fixed u
 * (the starting amplitudes for the nonlinear fit). */
static int linear_amplitudes(const double *r, const gsl_vector *w, size_t n, double u,
                             double *c, double *a, double *b)
{
  gsl_matrix *X = gsl_matrix_alloc(n, 3);
  gsl_matrix *cov = gsl_matrix_alloc(3, 3);
  gsl_vector *coef = gsl_vector_alloc(3);
  gsl_multifit_linear_workspace *ws = gsl_multifit_linear_alloc(n, 3);
  int result = -1;
  if (X && cov && coef && ws) {
    for (size_t i = 0; i < n; i++) {
      const double s = centred(i, n);
      gsl_matrix_set(X, i, 0, 1.0);
      gsl_matrix_set(X, i, 1, cos(u * s));
      gsl_matrix_set(X, i, 2, sin(u * s));
    }
    gsl_vector_const_view y = gsl_vector_const_view_array(r, n);
    double chisq;
    if (gsl_multifit_wlinear(X, w, &y.vector, coef, cov, &chisq, ws) == GSL_SUCCESS) {
      *c = gsl_vector_get(coef, 0);
      *a = gsl_vector_get(coef, 1);
      *b = gsl_vector_get(coef, 2);
      result = (isfinite(*c) && isfinite(*a) && isfinite(*b)) ? 0 : -1;
    }
  }
  if (ws) gsl_multifit_linear_free(ws);
  if (coef) gsl_vector_free(coef);
  if (cov) gsl_matrix_free(cov);
  if (X) gsl_matrix_free(X);
  return result;
}

/* ---- driver ---- */

static int by_amplitude(const void *pa, const void *pb)
{
  const tb_peak *a = pa, *b = pb;
  if (a->amplitude != b->amplitude) return a->amplitude < b->amplitude ? 1 : -1;
  return (a->omega > b->omega) - (a->omega < b->omega);
}

/* Wraps an angle to (-pi, pi]. */
static double wrap_phase(double phi)
{
  phi = remainder(phi, 2.0 * M_PI);
  if (phi <= -M_PI) phi += 2.0 * M_PI;
  return phi;
}

/* Is line `cand` (u value) at least MIN_SEPARATION_BINS from every other line
 * in params (skipping index skip), and inside (0, pi)? */
static int line_ok(const double *params, size_t lines, size_t skip, double u, size_t n)
{
  const double bin = 2.0 * M_PI / (double)n;
  if (!(u > 0.0 && u < M_PI)) return 0;
  for (size_t k = 0; k < lines; k++) {
    if (k == skip) continue;
    if (fabs(params[1 + 3 * k] - u) < MIN_SEPARATION_BINS * bin) return 0;
  }
  return 1;
}

int tb_spectrum_analyse(tb_spectrum *s, const double *x, size_t count, double dt, double t0,
                        int max_peaks, tb_peak *peaks)
{
  if (!s) return TB_COMPARE_EINVAL;
  s->message[0] = '\0';
  if (!x || !peaks) return fail(s, TB_COMPARE_EINVAL, "spectrum: NULL argument");
  if (count < 16)
    return fail(s, TB_COMPARE_EINVAL, "spectrum: %zu samples, need at least 16", count);
  if (!(isfinite(dt) && dt > 0.0))
    return fail(s, TB_COMPARE_EINVAL, "spectrum: sample interval dt = %g, must be finite and > 0", dt);
  if (!isfinite(t0))
    return fail(s, TB_COMPARE_EINVAL, "spectrum: start time t0 = %g is not finite", t0);
  if (max_peaks < 1)
    return fail(s, TB_COMPARE_EINVAL, "spectrum: max_peaks = %d, must be >= 1", max_peaks);
  for (size_t i = 0; i < count; i++)
    if (!isfinite(x[i]))
      return fail(s, TB_COMPARE_EINVAL, "spectrum: sample %zu is not finite (%g)", i, x[i]);

  const size_t n = count;
  const size_t m = smooth_size(PAD_FACTOR * n);
  const size_t nbins = m / 2 + 1;
  /* Cap the number of lines so every parameter has enough samples. */
  size_t max_lines = (n / SAMPLES_PER_PARAM - 1) / 3;
  if (max_lines > (size_t)max_peaks) max_lines = (size_t)max_peaks;

  double *w = malloc(n * sizeof *w);
  double *xc = malloc(n * sizeof *xc);
  double *resid = malloc(n * sizeof *resid);
  double *wr = malloc(n * sizeof *wr);
  double *power = malloc(nbins * sizeof *power);
  double *params = malloc((1 + 3 * max_lines) * sizeof *params);
  double *trial = malloc((1 + 3 * max_lines) * sizeof *trial);
  double *fft_in = fftw_alloc_real(m);
  fftw_complex *fft_out = fftw_alloc_complex(nbins);
  gsl_vector *wv = gsl_vector_alloc(n);
  fftw_plan plan = NULL;
  int result = TB_COMPARE_ENOMEM;
  if (!w || !xc || !resid || !wr || !power || !params || !trial || !fft_in || !fft_out || !wv)
    goto done;
  pthread_once(&planner_once, fftw_make_planner_thread_safe);
  plan = fftw_plan_dft_r2c_1d((int)m, fft_in, fft_out, FFTW_ESTIMATE);
  if (!plan) goto done;

  double roundoff = 0.0; /* amplitude below which a line is round-off of the samples */
  /* Hann^p window, normalised to unit mean: w = (1 - cos(2 pi i/(n-1)))^p / C(2p,p) 2^-p. */
  {
    double norm = 1.0; /* mean of (1 - cos)^p = (2p)! / (2^p (p!)^2) */
    for (int k = 1; k <= WINDOW_ORDER; k++) norm *= (double)(WINDOW_ORDER + k) / (2.0 * k);
    double sw = 0.0, swx = 0.0;
    for (size_t i = 0; i < n; i++) {
      w[i] = pow(1.0 - cos(2.0 * M_PI * (double)i / (double)(n - 1)), WINDOW_ORDER) / norm;
      gsl_vector_set(wv, i, w[i]);
      sw += w[i];
      swx += w[i] * x[i];
    }
    const double mean = swx / sw;
    for (size_t i = 0; i < n; i++) {
      xc[i] = resid[i] = x[i] - mean;
      roundoff = fmax(roundoff, fabs(x[i]));
    }
    roundoff *= ROUNDOFF_FLOOR;
  }

  size_t lines = 0;
  params[0] = 0.0;
  while (lines < max_lines) {
    /* coarse peak of the windowed residual */
    for (size_t i = 0; i < n; i++) fft_in[i] = wr[i] = w[i] * resid[i];
    for (size_t i = n; i < m; i++) fft_in[i] = 0.0;
    fftw_execute(plan);
    const size_t last = (m % 2 == 0) ? nbins - 2 : nbins - 1; /* exclude DC and Nyquist */
    size_t kmax = 1;
    for (size_t k = 1; k <= last; k++) {
      power[k - 1] = fft_out[k][0] * fft_out[k][0] + fft_out[k][1] * fft_out[k][1];
      if (power[k - 1] > power[kmax - 1]) kmax = k;
    }
    const double peak = power[kmax - 1];
    /* Noise floor: for white noise |X|^2 is exponential, median = mean ln 2;
     * a noise peak among ~n/2 independent bins exceeds mean ln(n/2/pfa) with
     * probability pfa. */
    const double median = gsl_stats_median(power, 1, last); /* reorders power */
    const double threshold = median / M_LN2 * log(0.5 * (double)n / NOISE_PFA);
    if (!(peak > threshold)) break;

    /* NAFF refinement, then the real-model fit of this line on the residual */
    const double du = 2.0 * M_PI / (double)m;
    const double u0 = naff_refine(wr, n, du * (double)(kmax - 1), du * (double)kmax,
                                  du * (double)(kmax + 1));
    double one[4] = {0.0, u0, 0.0, 0.0};
    if (linear_amplitudes(resid, wv, n, u0, &one[0], &one[2], &one[3]) != 0) break;
    if (fit_lines(resid, wv, n, 1, one) != 0) break;
    const double amp = hypot(one[2], one[3]);
    double strongest = 0.0;
    for (size_t k = 0; k < lines; k++)
      strongest = fmax(strongest, hypot(params[2 + 3 * k], params[3 + 3 * k]));
    if (!(amp > roundoff) || (lines > 0 && !(amp > TB_REL_FLOOR * strongest))) break;
    if (!line_ok(params, lines, lines, one[1], n)) break;

    /* joint refit of all lines found so far on the mean-removed record */
    memcpy(trial, params, (1 + 3 * lines) * sizeof *trial);
    trial[0] += one[0];
    trial[1 + 3 * lines] = one[1];
    trial[2 + 3 * lines] = one[2];
    trial[3 + 3 * lines] = one[3];
    if (fit_lines(xc, wv, n, lines + 1, trial) != 0) break;
    int ok = 1;
    strongest = 0.0;
    for (size_t k = 0; k <= lines; k++)
      strongest = fmax(strongest, hypot(trial[2 + 3 * k], trial[3 + 3 * k]));
    for (size_t k = 0; k <= lines && ok; k++) {
      ok = line_ok(trial, lines + 1, k, trial[1 + 3 * k], n) &&
           hypot(trial[2 + 3 * k], trial[3 + 3 * k]) > TB_REL_FLOOR * strongest;
    }
    if (!ok) break; /* keep the previous set */
    lines++;
    memcpy(params, trial, (1 + 3 * lines) * sizeof *params);
    residual(xc, n, params, lines, resid);
  }

  for (size_t k = 0; k < lines; k++) {
    const double u = params[1 + 3 * k], a = params[2 + 3 * k], b = params[3 + 3 * k];
    /* a cos(us) + b sin(us) = R cos(us + phi), phi = atan2(-b, a); t0 is s = -(n-1)/2 */
    peaks[k].omega = u / dt;
    peaks[k].amplitude = hypot(a, b);
    peaks[k].phase = wrap_phase(atan2(-b, a) - u * 0.5 * (double)(n - 1));
  }
  qsort(peaks, lines, sizeof *peaks, by_amplitude);
  result = (int)lines;

done:
  if (result == TB_COMPARE_ENOMEM) fail(s, result, "spectrum: out of memory");
  if (plan) fftw_destroy_plan(plan);
  if (wv) gsl_vector_free(wv);
  fftw_free(fft_out);
  fftw_free(fft_in);
  free(trial);
  free(params);
  free(power);
  free(wr);
  free(resid);
  free(xc);
  free(w);
  return result;
}

/* ---- the amplitude spectrum, for plots ---- */

static size_t padded_size(size_t count, int pad)
{
  size_t m = 1;
  while (m < count * (size_t)pad) m *= 2;
  return m;
}

size_t tb_spectrum_amplitude_bins(size_t count, int pad)
{
  return count < 16 || pad < 1 || pad > 64 ? 0 : padded_size(count, pad) / 2 + 1;
}

int tb_spectrum_amplitude(const double *x, size_t count, double dt, int pad, double *omega, double *amplitude)
{
  if (!x || !omega || !amplitude || count < 16 || pad < 1 || pad > 64 || !(isfinite(dt) && dt > 0.0))
    return TB_COMPARE_EINVAL;
  for (size_t i = 0; i < count; i++)
    if (!isfinite(x[i])) return TB_COMPARE_EINVAL;
  const size_t m = padded_size(count, pad), nbins = m / 2 + 1;
  double *in = fftw_alloc_real(m);
  fftw_complex *out = fftw_alloc_complex(nbins);
  int status = TB_COMPARE_ENOMEM;
  fftw_plan plan = NULL;
  if (in && out) {
    pthread_once(&planner_once, fftw_make_planner_thread_safe);
    plan = fftw_plan_dft_r2c_1d((int)m, in, out, FFTW_ESTIMATE); /* ESTIMATE: no timing, the same plan every run */
  }
  if (plan) {
    /* the window-weighted mean: the windowed record then has no DC at all */
    double sw = 0.0, swx = 0.0;
    for (size_t i = 0; i < m; i++) {
      in[i] = i < count ? 0.5 * (1.0 - cos(2.0 * M_PI * (double)i / (double)(count - 1))) : 0.0;
      sw += in[i];
      swx += i < count ? in[i] * x[i] : 0.0;
    }
    for (size_t i = 0; i < count; i++) in[i] *= x[i] - swx / sw;
    fftw_execute(plan);
    /* A cos(omega t) on a bin gives |X| = A sw / 2 */
    for (size_t k = 0; k < nbins; k++) {
      omega[k] = 2.0 * M_PI * (double)k / ((double)m * dt);
      amplitude[k] = 2.0 * hypot(out[k][0], out[k][1]) / sw;
    }
    fftw_destroy_plan(plan);
    status = TB_COMPARE_OK;
  }
  fftw_free(out);
  fftw_free(in);
  return status;
}
