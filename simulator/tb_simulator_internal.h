/*
 * tb_simulator_internal.h - entry points for the simulator's own unit tests
 * (not installed, not part of the API): the state equations and their
 * Jacobian, checked there against finite differences.
 *
 * The state has 6 entries per body: its departure from the reference
 * configuration and that departure's rate, on the axes of the initial orbit
 * plane (x to the ascending node, z along the orbit normal); then one per
 * damped segment (tb_system_set_damper), in segment order: its dashpot's
 * elongation, m.
 */
#ifndef TB_SIMULATOR_INTERNAL_H
#define TB_SIMULATOR_INTERNAL_H

#include "tb_simulator.h"

int tb_system_state_size(const tb_system *sys);
int tb_system_initial_state(tb_system *sys, double *y);
/* Replaces the prepared initial state (tb_system_prepare's y0) by y, for
 * tests that start a run from a state the builder cannot make (a non-finite
 * one, to see the integrator's failure). The absolute tolerances stay those
 * of the prepared start; any change to the system discards the replacement. */
int tb_system_set_initial_state(tb_system *sys, const double *y);
/* Makes the system's runs write through a named (mkstemp) temporary file,
 * the fallback for file systems without O_TMPFILE, so that tests exercise
 * it too (on: non-zero). */
int tb_system_set_named_temporary(tb_system *sys, int on);
/* Makes the system's erk runs use SUNDIALS' Verner 6(5) table as shipped,
 * without the zero stage appended where SUNDIALS < 6.7 misdetects it as
 * first-same-as-last (on: non-zero), so that a test can show the workaround
 * is needed. tb_system_erk_workaround_compiled: 1 where it is built in. */
int tb_system_set_erk_table_as_shipped(tb_system *sys, int on);
int tb_system_erk_workaround_compiled(void);
/* Makes the system's runs step over slack/taut transitions instead of
 * locating them and restarting there (on: non-zero), so that a test and
 * bench/ can show what locating them is worth. */
int tb_system_set_slack_roots_off(tb_system *sys, int on);
/* Makes every segment of the system push when compressed, its tension
 * EA strain of either sign (on: non-zero): a simulator that ignores the
 * tension-only law, so that a test can show the slack-intervals check
 * catches one. */
int tb_system_set_tension_only_off(tb_system *sys, int on);
/* Flips the sign of every series damper's equation, c z' = kd z - T (on:
 * non-zero; the Jacobian's row of z with it): a simulator with that error,
 * so that a test can show the ring-down checks catch one. */
int tb_system_set_series_sign_error(tb_system *sys, int on);
/* Makes the system's runs floor the out-of-plane absolute tolerances at 64
 * ulps of the longest segment, as the in-plane ones (on: non-zero): the rule
 * before each direction had its own, so that a test can show what the
 * out-of-plane scale is worth (docs/simulator.md, 'Tolerances'). */
int tb_system_set_normal_atol_floored(tb_system *sys, int on);
/* Which Newton matrix bdf and dirk factor: 0 (the default) the velocity
 * system of half the size where the state is second order (no dampers),
 * 1 the full I - gamma J always, -1 the velocity system with the sign of
 * its gamma^2 K term wrong, the negative control of the test that shows the
 * two paths give the same records. */
int tb_system_set_newton_matrix(tb_system *sys, int how);
/* x solving (I - gamma J(t, y)) x = b through the velocity system, as bdf
 * and dirk do (n = state size; a system without dampers), for the test that
 * compares it with the full matrix; tb_system_set_newton_matrix(sys, -1)
 * makes it the negative control's. */
int tb_system_velocity_solve(tb_system *sys, double t, const double *y, double gamma, const double *b, double *x);
int tb_system_rhs(tb_system *sys, double t, const double *y, double *ydot);
/* A bead pass at (t, y) as a run makes it (tb_system_set_crawl_pass_gap;
 * y changed in place), with the shortening piece's l0 at t as the gap. The
 * system stays rewired and prepared (its rhs, Jacobian and the functions
 * below see the new pieces) until it is changed: for tests only. */
int tb_system_crawl_pass(tb_system *sys, double t, double *y);
/* Body's position and velocity offsets from the reference point at (t, y),
 * on the computation's axes. */
int tb_system_body_offset(tb_system *sys, double t, const double *y, int body, double d[3], double v[3]);
/* Segment k's unstretched length at t, its stretch l - l0 at (t, y) and its
 * end bodies. */
int tb_system_segment_state(tb_system *sys, double t, const double *y, int k, double *l0, double *stretch,
                            int *lower, int *upper);
/* Dense copy of the analytic Jacobian (n*n, row-major) at (t, y). */
int tb_system_jacobian_dense(tb_system *sys, double t, const double *y, double *J);

#endif
