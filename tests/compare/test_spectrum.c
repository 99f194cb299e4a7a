/*
 * test_spectrum.c - tb_spectrum_analyse on synthetic records with known lines.
 *
 * Every case logs the achieved errors (cr_log_info) so they can be quoted;
 * the asserted bounds are the suite's requirements unless said otherwise.
 */
#include "compare_test.h"
#include "tb_compare.h"

#include <gsl/gsl_math.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
  double omega, amplitude, phase;
} line;

/* x_i = offset + sum A cos(omega (t_i - t0) + phase) + sigma * N(0,1),
 * t_i = t0 + i dt. */
static double *make_signal(size_t n, double dt, const line *lines, int nlines, double offset,
                           double sigma, gsl_rng *rng)
{
  double *x = malloc(n * sizeof *x);
  cr_assert_not_null(x);
  for (size_t i = 0; i < n; i++) {
    const double tau = (double)i * dt;
    double v = offset;
    for (int k = 0; k < nlines; k++) v += lines[k].amplitude * cos(lines[k].omega * tau + lines[k].phase);
    if (sigma > 0.0) v += sigma * gsl_ran_gaussian(rng, 1.0);
    x[i] = v;
  }
  return x;
}

/* omega of a line with the given number of cycles in the record */
static double omega_for(double cycles, size_t n, double dt) { return 2.0 * M_PI * cycles / ((double)n * dt); }

static const double DT = 0.37;    /* arbitrary, not a power of two */
static const double T0 = 1234.5;  /* phases refer to t0: a non-zero t0 tests that */

/* tb_spectrum_analyse with a fresh handle, whose message must be "" after
 * success. */
static int analyse(const double *x, size_t n, double dt, double t0, int max_peaks, tb_peak *peaks)
{
  tb_spectrum *s = tb_spectrum_create();
  cr_assert_not_null(s);
  const int found = tb_spectrum_analyse(s, x, n, dt, t0, max_peaks, peaks);
  if (found >= 0) cr_assert_str_eq(tb_spectrum_error(s), "", "message after success");
  tb_spectrum_free(s);
  return found;
}

/* ---- one tone ---- */

Test(spectrum, one_tone_15_cycles)
{
  const size_t sizes[] = {1000, 1001, 2000, 4000};
  const double phases[] = {-3.0, -1.2, 0.0, 0.4, 1.9, M_PI};
  const double cycles[] = {15.0, 15.37};
  double worst_f = 0.0, worst_a = 0.0, worst_p = 0.0;
  tb_spectrum *s = tb_spectrum_create(); /* one handle for every record */
  cr_assert_not_null(s);
  for (size_t a = 0; a < sizeof sizes / sizeof *sizes; a++)
    for (size_t b = 0; b < sizeof phases / sizeof *phases; b++)
      for (size_t c = 0; c < 2; c++) {
        const size_t n = sizes[a];
        const line l = {omega_for(cycles[c], n, DT), 1.7, phases[b]};
        double *x = make_signal(n, DT, &l, 1, 0.0, 0.0, NULL);
        tb_peak p[4];
        /* ask for 4: a clean tone must stop at 1 (the 1e-9 amplitude floor) */
        const int found = tb_spectrum_analyse(s, x, n, DT, T0, 4, p);
        cr_assert_eq(found, 1, "n=%zu phase=%g: found %d (%s)", n, l.phase, found, tb_spectrum_error(s));
        cr_assert_str_eq(tb_spectrum_error(s), "");
        worst_f = fmax(worst_f, rel_err(p[0].omega, l.omega));
        worst_a = fmax(worst_a, rel_err(p[0].amplitude, l.amplitude));
        worst_p = fmax(worst_p, phase_err(p[0].phase, l.phase));
        cr_assert(p[0].phase > -M_PI && p[0].phase <= M_PI, "phase %g outside (-pi, pi]", p[0].phase);
        free(x);
      }
  tb_spectrum_free(s);
  cr_log_info("one tone, 15 cycles, n 1000-4000, 12 phases: max rel freq err %.2e, rel amp err %.2e, "
              "phase err %.2e rad",
              worst_f, worst_a, worst_p);
  /* requirement: 1e-10 relative (the suite checks frequencies to 1e-8) */
  assert_le("frequency rel error", worst_f, 1e-10);
  /* regression guard: measured ~2e-16 (round-off); 1e-13 leaves margin for other libm/CPUs */
  assert_le("frequency rel error (achieved)", worst_f, 1e-13);
  /* requirement: amplitude 1e-8 relative, phase 1e-8 rad */
  assert_le("amplitude rel error", worst_a, 1e-8);
  assert_le("phase error", worst_p, 1e-8);
  /* regression guard: measured ~1e-14 rad (phase at t0 = centre phase - u (n-1)/2, ~100 rad) */
  assert_le("phase error (achieved)", worst_p, 1e-12);
}

Test(spectrum, one_tone_few_cycles)
{
  /* the fit models the signal exactly, so even 1-3 cycles are clean; the
   * practical limit is noise and unmodelled lines (docs/comparator.md) */
  const double cycles[] = {1.0, 2.0, 3.0, 5.0, 8.0};
  const size_t n = 2000;
  for (size_t c = 0; c < sizeof cycles / sizeof *cycles; c++) {
    const line l = {omega_for(cycles[c], n, DT), 1.0, 0.7};
    double *x = make_signal(n, DT, &l, 1, 0.5, 0.0, NULL);
    tb_peak p[2];
    const int found = analyse(x, n, DT, T0, 2, p);
    cr_assert_eq(found, 1, "%g cycles: found %d", cycles[c], found);
    const double ef = rel_err(p[0].omega, l.omega), ea = rel_err(p[0].amplitude, 1.0),
                 ep = phase_err(p[0].phase, l.phase);
    cr_log_info("one tone, %g cycles, offset 0.5: rel freq err %.2e, amp %.2e, phase %.2e", cycles[c], ef, ea, ep);
    /* same requirement as with 15 cycles: nothing in the method needs more */
    assert_le("frequency rel error", ef, 1e-10);
    assert_le("amplitude rel error", ea, 1e-8);
    assert_le("phase error", ep, 1e-8);
    free(x);
  }
}

Test(spectrum, one_tone_plus_offset)
{
  const size_t n = 2000;
  const double offsets[] = {3.7, -250.0};
  for (size_t k = 0; k < 2; k++) {
    const line l = {omega_for(15.2, n, DT), 1.0, -0.8};
    double *x = make_signal(n, DT, &l, 1, offsets[k], 0.0, NULL);
    tb_peak p[3];
    const int found = analyse(x, n, DT, T0, 3, p);
    cr_assert_eq(found, 1, "offset %g: found %d", offsets[k], found);
    const double ef = rel_err(p[0].omega, l.omega), ea = rel_err(p[0].amplitude, 1.0),
                 ep = phase_err(p[0].phase, l.phase);
    cr_log_info("one tone + offset %g: rel freq err %.2e, amp %.2e, phase %.2e", offsets[k], ef, ea, ep);
    /* requirements as for the bare tone; an offset 250x the amplitude costs
     * log10(250) digits of round-off in the samples, still far inside */
    assert_le("frequency rel error", ef, 1e-10);
    assert_le("amplitude rel error", ea, 1e-8);
    assert_le("phase error", ep, 1e-8);
    free(x);
  }
}

Test(spectrum, near_nyquist)
{
  /* 0.45 of the sampling rate: the image sits 0.1 fs away, like a close line */
  const size_t n = 1024;
  const line l = {0.45 * 2.0 * M_PI / DT, 2.0, 1.0};
  double *x = make_signal(n, DT, &l, 1, 0.0, 0.0, NULL);
  tb_peak p[2];
  cr_assert_eq(analyse(x, n, DT, T0, 2, p), 1);
  const double ef = rel_err(p[0].omega, l.omega), ea = rel_err(p[0].amplitude, 2.0),
               ep = phase_err(p[0].phase, l.phase);
  cr_log_info("one tone at 0.45 fs: rel freq err %.2e, amp %.2e, phase %.2e", ef, ea, ep);
  assert_le("frequency rel error", ef, 1e-10); /* requirement */
  assert_le("amplitude rel error", ea, 1e-8);  /* requirement */
  assert_le("phase error", ep, 1e-8);          /* requirement */
  free(x);
}

/* ---- several lines ---- */

Test(spectrum, two_tones_weak_second)
{
  const size_t n = 2000;
  const double w1 = omega_for(15.0, n, DT);
  const line l[2] = {{w1, 1.0, 0.3}, {2.3 * w1, 1e-3, 1.1}};
  double *x = make_signal(n, DT, l, 2, 0.1, 0.0, NULL);
  tb_peak p[4];
  const int found = analyse(x, n, DT, T0, 4, p);
  cr_assert_eq(found, 2, "found %d lines", found);
  double ef[2], ea[2], ep[2];
  for (int k = 0; k < 2; k++) {
    ef[k] = rel_err(p[k].omega, l[k].omega);
    ea[k] = rel_err(p[k].amplitude, l[k].amplitude);
    ep[k] = phase_err(p[k].phase, l[k].phase);
    cr_log_info("two tones (ratio 2.3, amplitudes 1 and 1e-3), line %d: rel freq err %.2e, amp %.2e, "
                "phase %.2e",
                k + 1, ef[k], ea[k], ep[k]);
  }
  /* strong line: the bare-tone requirement */
  assert_le("strong frequency rel error", ef[0], 1e-10);
  assert_le("strong amplitude rel error", ea[0], 1e-8);
  assert_le("strong phase error", ep[0], 1e-8);
  /* weak line: round-off of the strong one is 1e3 times larger relative to
   * it, so its limit is ~1e3 x the strong line's; asserted at 1e-9 */
  assert_le("weak frequency rel error", ef[1], 1e-9);
  /* weak amplitude and phase: 1e-8 (requirement) relative to the weak line */
  assert_le("weak amplitude rel error", ea[1], 1e-8);
  assert_le("weak phase error", ep[1], 1e-8);
  free(x);
}

/* Two lines `sep` record bins apart (bin = 2 pi / T), amplitudes 1 and 0.6. */
static void close_pair(double sep, double sigma, double *ef, double *ea, double *ep)
{
  const size_t n = 2000;
  const line l[2] = {{omega_for(15.0, n, DT), 1.0, 0.3}, {omega_for(15.0 + sep, n, DT), 0.6, 1.1}};
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, 12345);
  double *x = make_signal(n, DT, l, 2, 0.0, sigma, rng);
  tb_peak p[4];
  const int found = analyse(x, n, DT, T0, 4, p);
  cr_assert_eq(found, 2, "separation %g bins: found %d lines", sep, found);
  *ef = *ea = *ep = 0.0;
  for (int k = 0; k < 2; k++) {
    *ef = fmax(*ef, rel_err(p[k].omega, l[k].omega));
    *ea = fmax(*ea, rel_err(p[k].amplitude, l[k].amplitude));
    *ep = fmax(*ep, phase_err(p[k].phase, l[k].phase));
  }
  free(x);
  gsl_rng_free(rng);
}

Test(spectrum, two_close_tones_2_bins)
{
  double ef, ea, ep;
  close_pair(2.0, 0.0, &ef, &ea, &ep);
  cr_log_info("two tones 2 bins apart (amplitudes 1, 0.6): worst rel freq err %.2e, amp %.2e, phase %.2e", ef,
              ea, ep);
  /* resolved to the bare-tone requirement: the joint fit models both exactly */
  assert_le("frequency rel error", ef, 1e-10);
  assert_le("amplitude rel error", ea, 1e-8);
  assert_le("phase error", ep, 1e-8);
}

Test(spectrum, close_tones_resolution_limit)
{
  /* separations below the Hann^2 main-lobe half width (3 bins), noise-free:
   * the limit quoted in docs/comparator.md */
  const double seps[] = {0.75, 1.0, 1.5, 3.0};
  for (size_t k = 0; k < sizeof seps / sizeof *seps; k++) {
    double ef, ea, ep;
    close_pair(seps[k], 0.0, &ef, &ea, &ep);
    cr_log_info("two tones %.2f bins apart: worst rel freq err %.2e, amp %.2e, phase %.2e", seps[k], ef, ea, ep);
    /* measured <= 1e-14 down to 0.6 bin; 1e-10 is the requirement */
    assert_le("frequency rel error", ef, 1e-10);
    /* amplitudes of overlapping lines are ill-conditioned as 1/sep^2: measured
     * 2e-14 at 0.6 bin, so 1e-8 (requirement) still holds with margin */
    assert_le("amplitude rel error", ea, 1e-8);
    assert_le("phase error", ep, 1e-8);
  }
}

Test(spectrum, closer_than_half_a_bin_is_one_line)
{
  /* below MIN_SEPARATION_BINS (0.5) the second line is taken for a remnant of
   * the first and dropped: the pair comes back as one beating line */
  const size_t n = 2000;
  const line l[2] = {{omega_for(15.0, n, DT), 1.0, 0.3}, {omega_for(15.45, n, DT), 0.6, 1.1}};
  double *x = make_signal(n, DT, l, 2, 0.0, 0.0, NULL);
  tb_peak p[4];
  const int found = analyse(x, n, DT, T0, 4, p);
  cr_assert_eq(found, 1, "0.45 bin: found %d lines", found);
  const double ef = rel_err(p[0].omega, l[0].omega);
  cr_log_info("two tones 0.45 bin apart: one line found, rel freq err vs the stronger %.2e", ef);
  /* a compromise between the two (1 % margin either side): errors of the
   * order of the separation, 0.45/15 = 3e-2 relative */
  cr_assert(p[0].omega > l[0].omega * (1 - 1e-2) && p[0].omega < l[1].omega * (1 + 1e-2), "omega %g", p[0].omega);
  free(x);
}

Test(spectrum, two_close_tones_with_noise)
{
  double ef, ea, ep;
  close_pair(2.0, 1e-4, &ef, &ea, &ep);
  cr_log_info("two tones 2 bins apart, noise 1e-4: worst rel freq err %.2e, amp %.2e, phase %.2e", ef, ea, ep);
  /* the single-tone Cramer-Rao bound here is ~7e-8 relative for the 0.6 line;
   * overlapping lines inflate it a few times: 2e-6 is ~30x the bound */
  assert_le("frequency rel error", ef, 2e-6);
  /* amplitude std ~ sigma sqrt(2 sum w^2)/sum w / 0.6 ~ 1e-5 relative, inflated by the overlap */
  assert_le("amplitude rel error", ea, 1e-4);
  assert_le("phase error", ep, 1e-3); /* phase std ~ amplitude relative std x (n/2) freq std */
}

Test(spectrum, strongest_first_and_max_peaks)
{
  const size_t n = 4000;
  const line l[3] = {{omega_for(20.0, n, DT), 0.2, 0.0}, {omega_for(50.0, n, DT), 1.0, 1.0},
                     {omega_for(110.0, n, DT), 0.5, 2.0}};
  double *x = make_signal(n, DT, l, 3, 0.0, 0.0, NULL);
  tb_peak p[3];
  int found = analyse(x, n, DT, T0, 3, p);
  cr_assert_eq(found, 3);
  /* strongest first: 1.0 at 50 cycles, 0.5 at 110, 0.2 at 20 */
  const int order[3] = {1, 2, 0};
  for (int k = 0; k < 3; k++) {
    const double ef = rel_err(p[k].omega, l[order[k]].omega);
    cr_log_info("three tones, line %d: rel freq err %.2e", k + 1, ef);
    assert_le("frequency rel error", ef, 1e-10); /* requirement */
  }
  /* max_peaks = 2 stops at two; the third (0.2, 30+ bins away) then leaks in
   * through the window sidelobes (~f^-5): measured 5e-10 */
  found = analyse(x, n, DT, T0, 2, p);
  cr_assert_eq(found, 2);
  const double e0 = rel_err(p[0].omega, l[1].omega), e1 = rel_err(p[1].omega, l[2].omega);
  cr_log_info("three tones, max_peaks 2: rel freq err %.2e, %.2e", e0, e1);
  assert_le("frequency rel error, unmodelled third line", fmax(e0, e1), 1e-8); /* suite's tightest check */
  free(x);
}

/* ---- noise ---- */

/* Predicted standard deviations of the Hann^2-weighted least-squares estimates
 * for one line of amplitude A in white noise sigma (linearised, the line
 * decoupled from the other parameters by the centred time origin):
 *   var(u) = 2 sigma^2 sum w^2 s^2 / (A^2 (sum w s^2)^2), u = omega dt,
 *   var(A) = 2 sigma^2 sum w^2 / (sum w)^2,
 * and the Cramer-Rao bound var(u) >= 2 sigma^2 / (A^2 sum s^2)
 *   = 24 sigma^2 / (A^2 n (n^2 - 1)), i.e. std(omega) = sqrt(24) sigma / (A T sqrt(n)). */
static void predicted_std(size_t n, double A, double sigma, double *su, double *sa, double *crb)
{
  double sw = 0, sw2 = 0, sws2 = 0, sw2s2 = 0, ss2 = 0;
  for (size_t i = 0; i < n; i++) {
    const double s = (double)i - 0.5 * (double)(n - 1);
    const double w = pow(1.0 - cos(2.0 * M_PI * (double)i / (double)(n - 1)), 2);
    sw += w;
    sw2 += w * w;
    sws2 += w * s * s;
    sw2s2 += w * w * s * s;
    ss2 += s * s;
  }
  *su = sqrt(2.0 * sigma * sigma * sw2s2 / (A * A * sws2 * sws2));
  *sa = sqrt(2.0 * sigma * sigma * sw2 / (sw * sw));
  *crb = sqrt(2.0 * sigma * sigma / (A * A * ss2));
}

typedef struct {
  double rms_f, rms_a, worst_f; /* rms errors of u = omega dt and A; worst |du| / su */
  double su, sa, crb;           /* predictions (predicted_std) */
} noise_stats;

/* Monte Carlo: `trials` records of one line (cycles in the record, A = 1) plus
 * offset plus white noise sigma, fixed seed. Every record must give exactly
 * one line: noise peaks must not be taken for lines (false alarm 1e-6 per
 * search). */
static noise_stats monte_carlo(size_t n, double cycles, double offset, double sigma, int trials,
                               unsigned long seed)
{
  noise_stats st = {0};
  const line l = {omega_for(cycles, n, DT), 1.0, 0.5};
  predicted_std(n, l.amplitude, sigma, &st.su, &st.sa, &st.crb);
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  cr_assert_not_null(rng);
  gsl_rng_set(rng, seed);
  double sum_f2 = 0, sum_a2 = 0;
  for (int k = 0; k < trials; k++) {
    double *x = make_signal(n, DT, &l, 1, offset, sigma, rng);
    tb_peak p[3];
    const int found = analyse(x, n, DT, T0, 3, p);
    cr_assert_eq(found, 1, "trial %d: found %d lines in a one-tone record", k, found);
    const double df = (p[0].omega - l.omega) * DT, da = p[0].amplitude - l.amplitude;
    sum_f2 += df * df;
    sum_a2 += da * da;
    st.worst_f = fmax(st.worst_f, fabs(df) / st.su);
    free(x);
  }
  gsl_rng_free(rng);
  st.rms_f = sqrt(sum_f2 / trials);
  st.rms_a = sqrt(sum_a2 / trials);
  cr_log_info("tone in noise sigma/A = %.0e, n = %zu, %g cycles, offset %g, %d trials: rms rel freq err %.2e "
              "(Cramer-Rao %.2e, Hann^2 LS prediction %.2e = %.2f CRB; rms/prediction %.2f, rms/CRB %.2f), "
              "rms amp err %.2e (predicted %.2e)",
              sigma, n, cycles, offset, trials, st.rms_f / (l.omega * DT), st.crb / (l.omega * DT),
              st.su / (l.omega * DT), st.su / st.crb, st.rms_f / st.su, st.rms_f / st.crb, st.rms_a, st.sa);
  return st;
}

Test(spectrum, tone_in_noise)
{
  const noise_stats st = monte_carlo(2000, 15.0, 0.0, 1e-4, 200, 20240601);
  /* the estimator is the weighted LS one: its rms must match its linearised
   * prediction; 200 trials give the rms to ~5 %, so +-20 % is a 4-sigma band */
  cr_assert(st.rms_f > 0.8 * st.su && st.rms_f < 1.2 * st.su, "rms freq err %.3e vs predicted %.3e", st.rms_f,
            st.su);
  cr_assert(st.rms_a > 0.8 * st.sa && st.rms_a < 1.2 * st.sa, "rms amp err %.3e vs predicted %.3e", st.rms_a,
            st.sa);
  /* no estimator beats Cramer-Rao (10 % allowance for the rms sampling error) */
  cr_assert(st.rms_f > 0.9 * st.crb, "rms freq err %.3e below the Cramer-Rao bound %.3e", st.rms_f, st.crb);
  /* the Hann^2 weighting costs efficiency: its prediction is 2.13 x the
   * bound (continuous limit 2.1304 of sqrt(int w^2 s^2 int s^2)/int w s^2;
   * 0.01 covers the discrete sums at n = 2000) */
  cr_assert(fabs(st.su / st.crb - 2.1304) < 0.01, "predicted efficiency loss %.4f", st.su / st.crb);
  /* measured rms within 2.5 x the bound: 2.13 plus the rms sampling error */
  assert_le("rms freq err / CRB", st.rms_f / st.crb, 2.5);
  /* no outliers: the largest of 200 Gaussian errors is < 4.5 sigma with 99.9 % probability */
  assert_le("worst freq err / predicted std", st.worst_f, 4.5);
}

Test(spectrum, tone_in_noise_few_cycles)
{
  /* 2 cycles with an offset: the line, its image and the offset share the
   * main lobe, yet the single-line prediction still holds (measured 0.99);
   * 100 trials give the rms to ~7 %, so +-25 % is a 3.5-sigma band */
  noise_stats st = monte_carlo(2000, 2.0, 3.0, 1e-4, 100, 99);
  cr_assert(st.rms_f > 0.75 * st.su && st.rms_f < 1.25 * st.su, "2 cycles: rms %.3e vs predicted %.3e",
            st.rms_f, st.su);
  cr_assert(st.rms_a > 0.75 * st.sa && st.rms_a < 1.25 * st.sa, "2 cycles: rms amp %.3e vs %.3e", st.rms_a,
            st.sa);
  /* 1 cycle: the coupling amplifies the noise beyond the prediction
   * (measured 2.2x); the bound 4x documents the limit in docs/comparator.md */
  st = monte_carlo(2000, 1.0, 3.0, 1e-4, 100, 99);
  assert_le("1 cycle: rms freq err / prediction", st.rms_f / st.su, 4.0);
  cr_assert(st.rms_f > 1.5 * st.su, "1 cycle: rms/prediction %.2f, the documented loss is gone?",
            st.rms_f / st.su); /* if this fails the limit in the docs is stale */
}

Test(spectrum, no_lines)
{
  const size_t n = 1000;
  double *x = malloc(n * sizeof *x);
  cr_assert_not_null(x);
  tb_peak p[2];
  for (size_t i = 0; i < n; i++) x[i] = 2.5;
  cr_assert_eq(analyse(x, n, DT, T0, 2, p), 0, "constant record has no line");
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, 7);
  for (size_t i = 0; i < n; i++) x[i] = gsl_ran_gaussian(rng, 1.0);
  const int found = analyse(x, n, DT, T0, 2, p);
  cr_assert_eq(found, 0, "white noise: found %d lines (false-alarm probability 1e-6)", found);
  gsl_rng_free(rng);
  free(x);
}

/* ---- bad input ---- */

static void expect_einval(const double *x, size_t n, double dt, double t0, int maxp, const char *needle)
{
  tb_peak p[2];
  tb_spectrum *s = tb_spectrum_create();
  cr_assert_not_null(s);
  const int status = tb_spectrum_analyse(s, x, n, dt, t0, maxp, p);
  cr_assert_eq(status, TB_COMPARE_EINVAL, "status %d, expected TB_COMPARE_EINVAL", status);
  const char *err = tb_spectrum_error(s);
  cr_assert(strstr(err, needle) != NULL, "message '%s' lacks '%s'", err, needle);
  /* the message stays until the next call, which clears it on success */
  cr_assert_eq(tb_spectrum_analyse(s, x, n, dt, t0, maxp, p), TB_COMPARE_EINVAL);
  cr_assert(strstr(tb_spectrum_error(s), needle) != NULL);
  double ok[64];
  for (int i = 0; i < 64; i++) ok[i] = sin(0.7 * i);
  cr_assert_eq(tb_spectrum_analyse(s, ok, 64, 1.0, 0.0, 1, p), 1);
  cr_assert_str_eq(tb_spectrum_error(s), "");
  tb_spectrum_free(s);
}

Test(spectrum, bad_input)
{
  double x[64];
  for (int i = 0; i < 64; i++) x[i] = sin(0.7 * i);
  expect_einval(x, 15, 1.0, 0.0, 1, "15 samples, need at least 16");
  expect_einval(x, 64, 0.0, 0.0, 1, "dt = 0");
  expect_einval(x, 64, -1.0, 0.0, 1, "dt = -1");
  expect_einval(x, 64, NAN, 0.0, 1, "dt = nan");
  expect_einval(x, 64, 1.0, INFINITY, 1, "t0 = inf");
  expect_einval(x, 64, 1.0, 0.0, 0, "max_peaks = 0");
  expect_einval(NULL, 64, 1.0, 0.0, 1, "spectrum: NULL argument");
  x[17] = NAN;
  expect_einval(x, 64, 1.0, 0.0, 1, "sample 17 is not finite");
  x[17] = INFINITY;
  expect_einval(x, 64, 1.0, 0.0, 1, "sample 17 is not finite");
  x[17] = 0.0;
  /* 16 samples is the minimum accepted; the model is exact, so 1.8 cycles in
   * 16 samples still give the line to round-off (1e-10: the requirement) */
  tb_peak p[1];
  cr_assert_eq(analyse(x, 16, 1.0, 0.0, 1, p), 1);
  cr_log_info("16 samples, 1.8 cycles: rel freq err %.2e, amp err %.2e, phase err %.2e", rel_err(p[0].omega, 0.7),
              rel_err(p[0].amplitude, 1.0), phase_err(p[0].phase, -M_PI / 2));
  assert_le("16 samples: frequency rel error", rel_err(p[0].omega, 0.7), 1e-10);
  assert_le("16 samples: amplitude rel error", rel_err(p[0].amplitude, 1.0), 1e-8); /* requirement */
  assert_le("16 samples: phase error", phase_err(p[0].phase, -M_PI / 2), 1e-8);    /* sin = cos(. - pi/2) */
}

Test(spectrum, null_arguments)
{
  tb_spectrum_free(NULL); /* must not crash */
  cr_assert_not_null(tb_spectrum_error(NULL));
  double x[64];
  for (int i = 0; i < 64; i++) x[i] = sin(0.7 * i);
  tb_peak p[1];
  cr_assert_eq(tb_spectrum_analyse(NULL, x, 64, 1.0, 0.0, 1, p), TB_COMPARE_EINVAL);
  tb_spectrum *s = tb_spectrum_create();
  cr_assert_not_null(s);
  cr_assert_str_eq(tb_spectrum_error(s), "", "a new handle has no message");
  cr_assert_eq(tb_spectrum_analyse(s, x, 64, 1.0, 0.0, 1, NULL), TB_COMPARE_EINVAL);
  cr_assert_str_eq(tb_spectrum_error(s), "spectrum: NULL argument");
  tb_spectrum_free(s);
}

/* The plotting spectrum: a tone on a bin shows at its amplitude (the Hann
 * window's coherent gain removed), its peak at its frequency; off a bin the
 * zero-padding keeps the peak within a small part of the record's bin. */
Test(spectrum_amplitude, tone_on_and_off_a_bin)
{
  const size_t n = 1000;
  const double dt = 0.5, bin = 2.0 * M_PI / ((double)n * dt);
  const double cycles[] = {40.0, 40.37};
  for (int c = 0; c < 2; c++) {
    const double w0 = cycles[c] * bin;
    double x[1000];
    for (size_t i = 0; i < n; i++) x[i] = 3.0 + 1.7 * cos(w0 * (double)i * dt + 0.3);
    const size_t nb = tb_spectrum_amplitude_bins(n, 16);
    cr_assert_eq(nb, 8193u);
    double *om = malloc(nb * sizeof *om), *am = malloc(nb * sizeof *am);
    cr_assert_eq(tb_spectrum_amplitude(x, n, dt, 16, om, am), TB_COMPARE_OK);
    size_t k = 1;
    for (size_t j = 1; j < nb; j++)
      if (am[j] > am[k]) k = j;
    assert_le("peak offset in record bins", fabs(om[k] - w0) / bin, 0.05);
    /* on a bin: the amplitude; off it, the Hann scalloping loss (at most 1.42 dB) */
    if (c == 0) assert_rel(am[k], 1.7, 1e-3);
    else assert_le("scalloping", fabs(am[k] - 1.7) / 1.7, 0.16);
    assert_le("the weighted mean removed", am[0], 1e-12);
    free(om);
    free(am);
  }
  double x[16] = {0};
  double om[9], am[9];
  cr_assert_eq(tb_spectrum_amplitude(x, 15, 1.0, 1, om, am), TB_COMPARE_EINVAL);
  cr_assert_eq(tb_spectrum_amplitude(x, 16, 0.0, 1, om, am), TB_COMPARE_EINVAL);
  cr_assert_eq(tb_spectrum_amplitude(x, 16, 1.0, 0, om, am), TB_COMPARE_EINVAL);
  cr_assert_eq(tb_spectrum_amplitude_bins(16, 1), 9u);
}
