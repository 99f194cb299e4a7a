/* sim_test.h - helpers shared by the simulator's unit tests. */
#ifndef SIM_TEST_H
#define SIM_TEST_H

#include <criterion/criterion.h>

#include "tb_test.h"
#include <dirent.h>
#include <float.h>
#include <limits.h>
#include <stdbool.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "tb_compare.h"
#include "tb_simulator.h"
#include "tb_simulator_internal.h"

/* Earth, as every built-in case states it (tb_physics.h). */
#define T_MU TB_EARTH_MU
#define T_RE TB_EARTH_RADIUS
#define T_J2 TB_EARTH_J2
#define T_J3 TB_EARTH_J3
#define T_J4 TB_EARTH_J4
#define T_R300 (T_RE + 300e3)

/* A call returning a status, with the system's message on mismatch. */
#define assert_sim(sys, call, expected)                                                           \
  do {                                                                                            \
    const int s_ = (call);                                                                        \
    cr_assert_eq(s_, (expected), "%s returned %d, expected %d (%s)", #call, s_, (expected),       \
                 tb_system_error(sys));                                                           \
  } while (0)

/* A call fails with the given status and exact message. */
#define assert_error(sys, call, status, message)                                                 \
  do {                                                                                            \
    const int s_ = (call);                                                                        \
    cr_assert_eq(s_, (status), "%s returned %d, expected %d (%s)", #call, s_, (status),           \
                 tb_system_error(sys));                                                           \
    cr_assert_str_eq(tb_system_error(sys), (message), "%s: message", #call);                     \
  } while (0)

/* The same, and the body and segment the failure is about (-1: none). */
#define assert_error_at(sys, call, status, message, body, segment)                               \
  do {                                                                                            \
    assert_error(sys, call, status, message);                                                     \
    cr_assert_eq(tb_system_error_body(sys), (body), "%s: error body %d, expected %d", #call,      \
                 tb_system_error_body(sys), (body));                                              \
    cr_assert_eq(tb_system_error_segment(sys), (segment), "%s: error segment %d, expected %d",    \
                 #call, tb_system_error_segment(sys), (segment));                                 \
  } while (0)

static inline double norm3(const double *a) { return sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

static inline double diff3(const double *a, const double *b)
{
  const double d[3] = {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
  return norm3(d);
}

/* A fresh scratch directory per test (Criterion runs tests in separate
 * processes; ctest may run several test programs at once). */
typedef struct {
  char dir[PATH_MAX];
} scratch_dir;

static inline void scratch_make(scratch_dir *s)
{
  const char *base = getenv("TMPDIR");
  snprintf(s->dir, sizeof s->dir, "%s/tb_simtest_XXXXXX", base && *base ? base : "/tmp");
  cr_assert_not_null(mkdtemp(s->dir), "mkdtemp(%s) failed", s->dir);
}

static inline void scratch_path(const scratch_dir *s, const char *name, char *out, size_t n)
{
  const int len = snprintf(out, n, "%s/%s", s->dir, name);
  cr_assert(len > 0 && (size_t)len < n, "scratch path too long");
}

/* Number of entries in dir other than . and ..; the first one's name. */
static inline int dir_entries(const char *dir, char *first, size_t n)
{
  DIR *d = opendir(dir);
  cr_assert_not_null(d, "opendir(%s)", dir);
  int count = 0;
  struct dirent *e;
  while ((e = readdir(d)))
    if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..")) {
      if (count == 0 && first) snprintf(first, n, "%s", e->d_name);
      count++;
    }
  closedir(d);
  return count;
}

/* A file's bytes (NUL-terminated; its length in *len). */
static inline char *slurp(const char *path, size_t *len)
{
  FILE *f = fopen(path, "rb");
  cr_assert_not_null(f, "cannot open %s", path);
  cr_assert_eq(fseek(f, 0, SEEK_END), 0);
  long n = ftell(f);
  cr_assert_geq(n, 0);
  cr_assert_eq(fseek(f, 0, SEEK_SET), 0);
  char *buf = malloc((size_t)n + 1);
  cr_assert_not_null(buf);
  cr_assert_eq(fread(buf, 1, (size_t)n, f), (size_t)n);
  buf[n] = 0;
  fclose(f);
  *len = (size_t)n;
  return buf;
}

/* A uniform CSV file read with the comparator; the test fails if it is not
 * one. */
static inline tb_table *load_table(const char *path)
{
  tb_table *t = tb_table_create();
  cr_assert_not_null(t);
  const int status = tb_table_load(t, path);
  cr_assert_eq(status, TB_COMPARE_OK, "tb_table_load(%s): %d (%s)", path, status, tb_table_error(t));
  return t;
}

/* A column that must exist. */
static inline const double *column(const tb_table *t, const char *name)
{
  const double *c = tb_table_column(t, name);
  cr_assert_not_null(c, "no column %s", name);
  return c;
}

/* The representative elevator system (docs/elevator-scenarios.md): Kevlar 29,
 * 1 mm, E = 70 GPa: EA = E pi d^2/4. */
#define E_EA (70.0e9 * M_PI * 1.0e-6 / 4.0)
#define E_R (T_RE + 400.0e3)
/* The lower platform's mass the cases write (kg, rounded to 0.1 kg). */
#define E_LOWER_MASS 10496.6

/* d: the elevator moved d up the tether before the start (s2 = 1000 m + d,
 * s3 = 9000 m - d), as a crawl leaves it. */
static inline tb_system *elevator_system(double lower_mass, double d)
{
  tb_system *sys = tb_system_create();
  cr_assert_not_null(sys);
  const tb_gravity g = {T_MU, T_RE, T_J2, 0, 0, {0, 0, 0}};
  const tb_orbit o = {E_R, 0.0, 28.5 * M_PI / 180};
  assert_sim(sys, tb_system_set_gravity(sys, &g), TB_SIM_OK);
  assert_sim(sys, tb_system_set_orbit(sys, &o), TB_SIM_OK);
  cr_assert_eq(tb_system_add_body(sys, "lower", lower_mass), 0);
  cr_assert_eq(tb_system_add_body(sys, "station", 2.4e5), 1);
  cr_assert_eq(tb_system_add_body(sys, "elevator", 5000.0), 2);
  cr_assert_eq(tb_system_add_body(sys, "upper", 1.0e4), 3);
  cr_assert_eq(tb_system_add_segment(sys, "s1", 0, 10.0e3, E_EA, 0), 0);
  cr_assert_eq(tb_system_add_segment(sys, "s2", 1, 1.0e3 + d, E_EA, 0), 1);
  cr_assert_eq(tb_system_add_segment(sys, "s3", 2, 9.0e3 - d, E_EA, 0), 2);
  return sys;
}

#endif
