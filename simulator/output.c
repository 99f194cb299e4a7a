/*
 * output.c - the uniform CSV (docs/output-format.md): metadata, header and
 * rows from the prepared model, and the atomic output file.
 *
 * The file is written through an unnamed O_TMPFILE file in the target's
 * directory, fsync'd, linked under a temporary name and renamed into place:
 * a run killed at any point before that leaves nothing behind, a failed one
 * leaves an existing file untouched. Where the file system has no O_TMPFILE
 * a named mkstemp file is renamed instead (and removed on failure).
 */
#define _GNU_SOURCE /* O_TMPFILE */

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "system_impl.h"

/* ---- rows ---- */

/* Values per row: t, the CM's position and velocity, 6 per body, tension and
 * length per segment, the line's two angles and its two bows. */
/* Crawling segments (tb_system_set_crawl), and the body both meet at (or -1). */
static int crawl_count(const tb_model *m, int *crawler)
{
  int n = 0, first = -1, second = -1;
  for (int k = 0; k < m->nsegments; k++) {
    const int role = m->segments[k].crawl;
    n += role != 0;
    if (role == 1) first = k;
    if (role == -1) second = k;
  }
  if (crawler) {
    *crawler = -1;
    if (first >= 0 && second >= 0) {
      const tb_segment *a = &m->segments[first], *b = &m->segments[second];
      *crawler = a->upper == b->lower ? a->upper : a->lower;
    }
  }
  return n;
}

/* Crawling segments that are pieces of a longer tether (tb_system_set_crawl_tether). */
static int span_count(const tb_model *m)
{
  int n = 0;
  for (int k = 0; k < m->nsegments; k++) n += m->segments[k].crawl && m->segments[k].span_name;
  return n;
}

/* The crawl's columns: S.l0, S.l0_rate, S.length_rate per crawling segment
 * (S.length, S.tension too for a piece's whole tether; S.l0_feedback,
 * S.cm_error for the CM feedback's segment),
 * B.fx, B.fy, B.fz per body, the crawler's B.f_along, B.f_across,
 * B.f_normal, and B.dev_in, B.dev_out, B.dev per interior body. */
static int crawl_columns(const tb_model *m)
{
  int crawler;
  const int n = crawl_count(m, &crawler);
  return n ? 3 * n + 2 * span_count(m) + 2 * (m->feedback != NULL) + 3 * m->nbodies + (crawler >= 0 ? 3 : 0) + 3 * (m->nbodies > 2 ? m->nbodies - 2 : 0) : 0;
}

/* S.damper_force per damped segment (tb_system_set_damper). */
static int damper_columns(const tb_model *m)
{
  int n = 0;
  for (int k = 0; k < m->nsegments; k++) n += m->segments[k].damper >= 0;
  return n;
}

/* The environment's: B.drag per body and S.drag per segment (drag),
 * S.temperature per segment (thermal). */
static int environment_columns(const tb_model *m)
{
  if (!m->env) return 0;
  return (m->env->drag ? m->nbodies + m->nsegments : 0) + (m->env->thermal ? m->nsegments : 0);
}

static int row_columns(const tb_model *m)
{
  return 1 + 6 + 6 * m->nbodies + 2 * m->nsegments + 4 + damper_columns(m) + crawl_columns(m) + environment_columns(m);
}

static double dot3(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

static void cross3(const double *a, const double *b, double *c)
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

static void normalise(double *a)
{
  double n = sqrt(dot3(a, a));
  for (int j = 0; j < 3; j++) a[j] /= n;
}

/* One output row's values, in column order: the CM from the offsets (no
 * large numbers are subtracted), then everything relative to it on the
 * orbital-frame axes. The first row and tb_system_initial_body_state both
 * come from here. */
static void row_values(const tb_model *m, double t, const double *y, double *row)
{
  double dcm[3] = {0}, vcm[3] = {0}, W = 0, R[3], V[3];
  bool any_inf = false;
  const tb_turn tq = tb_turn_at(m, t);
  tb_reference_point(m, &tq, R, V);
  for (int i = 0; i < m->nbodies; i++) any_inf |= m->bodies[i].inv_mass == 0;
  for (int i = 0; i < m->nbodies; i++) {
    double w = any_inf ? (m->bodies[i].inv_mass == 0) : m->bodies[i].mass, d[3], v[3];
    tb_body_offset(m, &tq, y, i, d, v);
    for (int j = 0; j < 3; j++) {
      dcm[j] += w * d[j];
      vcm[j] += w * v[j];
    }
    W += w;
  }
  double Rcm[3], Vcm[3];
  for (int j = 0; j < 3; j++) {
    dcm[j] /= W;
    vcm[j] /= W;
    Rcm[j] = R[j] + dcm[j];
    Vcm[j] = V[j] + vcm[j];
  }
  double ex[3] = {Rcm[0], Rcm[1], Rcm[2]}, ez[3], ey[3];
  normalise(ex);
  cross3(Rcm, Vcm, ez);
  normalise(ez);
  cross3(ez, ex, ey);
  /* The CM on the planet's inertial axes: rotate the orbit frame of the
   * computation back by the inclination about the node line (x). */
  const double ci = cos(m->inclination), si = sin(m->inclination);
  int c = 0;
  row[c++] = t;
  row[c++] = Rcm[0];
  row[c++] = ci * Rcm[1] - si * Rcm[2];
  row[c++] = si * Rcm[1] + ci * Rcm[2];
  row[c++] = Vcm[0];
  row[c++] = ci * Vcm[1] - si * Vcm[2];
  row[c++] = si * Vcm[1] + ci * Vcm[2];
  double first[3] = {0}, last[3] = {0};
  for (int i = 0; i < m->nbodies; i++) {
    double d[3], v[3], rho[3], nu[3];
    tb_body_offset(m, &tq, y, i, d, v);
    for (int j = 0; j < 3; j++) {
      rho[j] = d[j] - dcm[j];
      nu[j] = v[j] - vcm[j];
    }
    const double p[3] = {dot3(rho, ex), dot3(rho, ey), dot3(rho, ez)};
    row[c++] = p[0], row[c++] = p[1], row[c++] = p[2];
    row[c++] = dot3(nu, ex), row[c++] = dot3(nu, ey), row[c++] = dot3(nu, ez);
    if (i == 0) memcpy(first, p, sizeof p);
    if (i == m->nbodies - 1) memcpy(last, p, sizeof p);
  }
  for (int k = 0; k < m->nsegments; k++) {
    tb_segment_state st;
    tb_segment_eval(m, &tq, y, k, &st);
    row[c++] = st.T;
    row[c++] = st.l;
  }
  const int ncrawl = crawl_count(m, NULL);
  double *env_row = row + row_columns(m) - environment_columns(m);
  if (m->env) {
    double F[3];
    int e = 0;
    if (m->env->drag) {
      for (int i = 0; i < m->nbodies; i++) {
        tb_env_body_drag(m, &tq, y, i, F);
        env_row[e++] = sqrt(dot3(F, F));
      }
      for (int k = 0; k < m->nsegments; k++) {
        tb_env_segment_drag(m, &tq, y, k, F);
        env_row[e++] = sqrt(dot3(F, F));
      }
    }
    if (m->env->thermal)
      for (int k = 0; k < m->nsegments; k++) env_row[e++] = y[m->segments[k].thermal];
  }
  const double line[3] = {last[0] - first[0], last[1] - first[1], last[2] - first[2]};
  row[c++] = atan2(line[1], line[0]);
  row[c++] = asin(line[2] / sqrt(dot3(line, line)));
  /* The shape: every body's largest distance from the line through the end
   * bodies, across it in the orbit plane (along a = n x e) and out of it
   * (along n, the orbit normal's part normal to the line e). */
  double e[3] = {line[0], line[1], line[2]}, nrm[3], a[3];
  normalise(e);
  for (int j = 0; j < 3; j++) nrm[j] = (j == 2) - e[2] * e[j];
  normalise(nrm);
  cross3(nrm, e, a);
  double bow_in = 0, bow_out = 0;
  for (int i = 1; i + 1 < m->nbodies; i++) {
    const double *p = row + 7 + 6 * i;
    const double d[3] = {p[0] - first[0], p[1] - first[1], p[2] - first[2]};
    bow_in = fmax(bow_in, fabs(dot3(d, a)));
    bow_out = fmax(bow_out, fabs(dot3(d, nrm)));
  }
  row[c++] = bow_in;
  row[c++] = bow_out;
  /* The damper's force (its spring's, = the dashpot's): signed, what it
   * adds to the tension while the segment is taut; a series unit's spring
   * force kd z (the tension in static equilibrium). */
  for (int k = 0; k < m->nsegments; k++)
    if (m->segments[k].damper >= 0) {
      tb_segment_state st;
      tb_segment_eval(m, &tq, y, k, &st);
      row[c++] = tb_damper_output_force(&m->segments[k], y, st.stretch);
    }
  if (!ncrawl) return;
  int crawler;
  crawl_count(m, &crawler);
  for (int k = 0; k < m->nsegments; k++)
    if (m->segments[k].crawl) {
      /* a piece's whole tether: its pieces summed (only the crawling one's l0 moves) */
      const tb_segment *sg = &m->segments[k];
      const int q0 = sg->span_name ? sg->span_first : k, q1 = sg->span_name ? sg->span_last : k;
      double l0 = 0, rate = 0, length = 0, length_rate = 0, tension = 0;
      for (int q = q0; q <= q1; q++) {
        tb_segment_state st;
        tb_segment_eval(m, &tq, y, q, &st);
        l0 += st.l0;
        rate += st.l0_rate + (m->segments[q].control >= 0 ? tb_feedback_rate(m, &tq, y) : 0.0);
        length += st.l;
        /* the actual length's rate: the ends' relative velocity along the segment */
        length_rate += dot3(st.r, st.w) / st.l;
        if (q == k) tension = st.T;
      }
      row[c++] = l0;
      row[c++] = rate;
      row[c++] = length_rate;
      if (sg->span_name) row[c++] = length, row[c++] = tension;
      if (sg->control >= 0) {
        tb_feedback_geometry fg;
        tb_feedback_geometry_at(m, &tq, y, &fg);
        row[c++] = y[sg->control];
        row[c++] = fg.e;
      }
    }
  /* What an accelerometer on each body reads: the specific force of the
   * tethers (tension / mass; gravity is not felt) and, with drag, of the
   * air (the body's own and half of each of its segments'), on the ORF axes; the
   * crawler's also along the segment above it (lower to upper end), across
   * it in the orbit plane (a = n x e as for the bow) and normal to it. */
  double up[3] = {1, 0, 0};
  for (int i = 0; i < m->nbodies; i++) {
    double f[3] = {0, 0, 0};
    for (int k = 0; k < m->nsegments; k++) {
      const tb_segment *sg = &m->segments[k];
      if (sg->lower != i && sg->upper != i) continue;
      tb_segment_state st;
      tb_segment_eval(m, &tq, y, k, &st);
      const double sign = sg->lower == i ? 1.0 : -1.0;
      for (int j = 0; j < 3; j++) f[j] += sign * st.T * m->bodies[i].inv_mass * st.u[j];
      if (i == crawler && sg->lower == i) memcpy(up, st.u, sizeof up);
      if (m->env && m->env->drag) {
        double F[3];
        tb_env_segment_drag(m, &tq, y, k, F);
        for (int j = 0; j < 3; j++) f[j] += 0.5 * F[j] * m->bodies[i].inv_mass;
      }
    }
    if (m->env && m->env->drag) {
      double F[3];
      tb_env_body_drag(m, &tq, y, i, F);
      for (int j = 0; j < 3; j++) f[j] += F[j] * m->bodies[i].inv_mass;
    }
    const double fo[3] = {dot3(f, ex), dot3(f, ey), dot3(f, ez)};
    row[c++] = fo[0], row[c++] = fo[1], row[c++] = fo[2];
    if (i == crawler) {
      double ue[3] = {dot3(up, ex), dot3(up, ey), dot3(up, ez)}, un[3], ua[3];
      normalise(ue);
      for (int j = 0; j < 3; j++) un[j] = (j == 2) - ue[2] * ue[j];
      normalise(un);
      cross3(un, ue, ua);
      row[c++] = dot3(fo, ue), row[c++] = dot3(fo, ua), row[c++] = dot3(fo, un);
    }
  }
  /* Each interior body's lateral deflection from the line through the end
   * bodies (the seed report's epsilon of the station and the elevator):
   * signed across it in the orbit plane (a, as for line.bow_in), along the
   * normal nrm, and its modulus. */
  for (int i = 1; i + 1 < m->nbodies; i++) {
    const double *p = row + 7 + 6 * i;
    const double d[3] = {p[0] - first[0], p[1] - first[1], p[2] - first[2]};
    const double din = dot3(d, a), dout = dot3(d, nrm);
    row[c++] = din, row[c++] = dout, row[c++] = hypot(din, dout);
  }
}

static void write_header(const tb_system *sys, FILE *f)
{
  const tb_gravity *g = &sys->gravity;
  fprintf(f, "# tetherbench-csv: 1\n# case: %s\n# generator: tetherbench %s\n", sys->id, TB_VERSION_STRING);
  fprintf(f, "# mu: %.17g\n# Re: %.17g\n# J2: %.17g\n# J3: %.17g\n# J4: %.17g\n", g->mu, g->Re, g->J2, g->J3, g->J4);
  fprintf(f, "# orbit_rate: %.17g\n", sys->model.orbit_rate);
  for (int i = 0; i < sys->nbodies; i++) fprintf(f, "# body.%s.mass: %.17g\n", sys->bodies[i].name, sys->bodies[i].mass);
  fputs("t,cm.rx,cm.ry,cm.rz,cm.vx,cm.vy,cm.vz", f);
  static const char *q[6] = {"x", "y", "z", "vx", "vy", "vz"};
  for (int i = 0; i < sys->nbodies; i++)
    for (int j = 0; j < 6; j++) fprintf(f, ",%s.%s", sys->bodies[i].name, q[j]);
  for (int k = 0; k < sys->nsegments; k++) fprintf(f, ",%s.tension,%s.length", sys->segments[k].name, sys->segments[k].name);
  fputs(",line.theta,line.phi,line.bow_in,line.bow_out", f);
  for (int k = 0; k < sys->nsegments; k++)
    if (sys->segments[k].damper >= 0) fprintf(f, ",%s.damper_force", sys->segments[k].name);
  if (crawl_count(&sys->model, NULL)) {
    int crawler;
    crawl_count(&sys->model, &crawler);
    for (int k = 0; k < sys->nsegments; k++)
      if (sys->segments[k].crawl) {
        const char *name = sys->segments[k].span_name ? sys->segments[k].span_name : sys->segments[k].name;
        fprintf(f, ",%s.l0,%s.l0_rate,%s.length_rate", name, name, name);
        if (sys->segments[k].span_name) fprintf(f, ",%s.length,%s.tension", name, name);
        if (sys->segments[k].control >= 0) fprintf(f, ",%s.l0_feedback,%s.cm_error", name, name);
      }
    for (int i = 0; i < sys->nbodies; i++) {
      fprintf(f, ",%s.fx,%s.fy,%s.fz", sys->bodies[i].name, sys->bodies[i].name, sys->bodies[i].name);
      if (i == crawler)
        fprintf(f, ",%s.f_along,%s.f_across,%s.f_normal", sys->bodies[i].name, sys->bodies[i].name, sys->bodies[i].name);
    }
    for (int i = 1; i + 1 < sys->nbodies; i++)
      fprintf(f, ",%s.dev_in,%s.dev_out,%s.dev", sys->bodies[i].name, sys->bodies[i].name, sys->bodies[i].name);
  }
  if (sys->model.env && sys->model.env->drag) {
    for (int i = 0; i < sys->nbodies; i++) fprintf(f, ",%s.drag", sys->bodies[i].name);
    for (int k = 0; k < sys->nsegments; k++) fprintf(f, ",%s.drag", sys->segments[k].name);
  }
  if (sys->model.env && sys->model.env->thermal)
    for (int k = 0; k < sys->nsegments; k++) fprintf(f, ",%s.temperature", sys->segments[k].name);
  fputc('\n', f);
}

/* ---- the file ---- */

static char *copy_n(const char *s, size_t n)
{
  char *c = malloc(n + 1);
  if (c) {
    memcpy(c, s, n);
    c[n] = 0;
  }
  return c;
}

/* The directory part of path ("." for a bare name). */
static char *dir_of(const char *path)
{
  const char *slash = strrchr(path, '/');
  if (!slash) return copy_n(".", 1);
  return copy_n(path, slash == path ? 1 : (size_t)(slash - path));
}

/* A temporary name beside path: path + suffix, the file name part cut to 200
 * characters so that it stays within NAME_MAX. */
static char *temp_name(const char *path, const char *suffix)
{
  const char *slash = strrchr(path, '/');
  const size_t dir_len = slash ? (size_t)(slash - path) + 1 : 0, base_len = strlen(path) - dir_len;
  const size_t keep = dir_len + (base_len > 200 ? 200 : base_len);
  char *name = malloc(keep + strlen(suffix) + 1);
  if (name) {
    memcpy(name, path, keep);
    strcpy(name + keep, suffix);
  }
  return name;
}

static const char *file_kind(mode_t mode)
{
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISLNK(mode)) return "a symbolic link";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

/* An existing path must be a regular file (never a device, FIFO, symbolic
 * link or directory: as root, rename() would replace /dev/null). */
static int check_target(tb_system *sys, const char *path)
{
  struct stat st;
  if (lstat(path, &st) == 0) {
    if (!S_ISREG(st.st_mode))
      return tb_fail(sys, TB_SIM_EIO, -1, -1, "%s: exists and is %s, not a regular file: refusing to replace it", path,
                     file_kind(st.st_mode));
    return TB_SIM_OK;
  }
  if (errno == ENOENT) return TB_SIM_OK;
  return tb_fail(sys, TB_SIM_EIO, -1, -1, "%s: cannot check the output path: %s", path, strerror(errno));
}

int tb_output_open(tb_system *sys, tb_output *out, const char *path)
{
  memset(out, 0, sizeof *out);
  out->path = path;
  if (!strcmp(path, "-")) {
    out->f = stdout;
    out->to_stdout = true;
    return TB_SIM_OK;
  }
  if (!*path) return tb_fail(sys, TB_SIM_EINVAL, -1, -1, "csv_path is empty");
  int status = check_target(sys, path);
  if (status != TB_SIM_OK) return status;
  char *dir = dir_of(path);
  if (!dir) return tb_fail(sys, TB_SIM_ENOMEM, -1, -1, "out of memory");
  int fd = -1;
  errno = EOPNOTSUPP; /* as if unsupported, when told to use a named file */
  if (!sys->named_temporary) fd = open(dir, O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
  if (fd >= 0) {
    out->unnamed = true;
  } else if (errno == EOPNOTSUPP || errno == EISDIR || errno == EINVAL) {
    /* No O_TMPFILE here: a named temporary file (mode 0600), removed on failure. */
    out->tmp_path = temp_name(path, ".tmpXXXXXX");
    if (!out->tmp_path) {
      free(dir);
      return tb_fail(sys, TB_SIM_ENOMEM, -1, -1, "out of memory");
    }
    fd = mkstemp(out->tmp_path);
    if (fd < 0) {
      status = tb_fail(sys, TB_SIM_EIO, -1, -1, "%s: cannot create a temporary file %s: %s", path, out->tmp_path,
                       strerror(errno));
      free(out->tmp_path);
      out->tmp_path = NULL;
      free(dir);
      return status;
    }
  } else {
    status = tb_fail(sys, TB_SIM_EIO, -1, -1, "%s: cannot create the output file in %s: %s", path, dir, strerror(errno));
    free(dir);
    return status;
  }
  free(dir);
  out->f = fdopen(fd, "w");
  if (!out->f) {
    status = tb_fail(sys, TB_SIM_EIO, -1, -1, "%s: cannot open the output stream: %s", path, strerror(errno));
    close(fd);
    if (out->tmp_path) unlink(out->tmp_path);
    free(out->tmp_path);
    out->tmp_path = NULL;
    return status;
  }
  return TB_SIM_OK;
}

static int write_failed(tb_system *sys, const tb_output *out, int err)
{
  if (out->to_stdout) return tb_fail(sys, TB_SIM_EIO, -1, -1, "-: cannot write to standard output: %s", strerror(err));
  return tb_fail(sys, TB_SIM_EIO, -1, -1, "%s: cannot write the output file: %s", out->path, strerror(err));
}

int tb_output_header(tb_system *sys, tb_output *out)
{
  errno = 0;
  write_header(sys, out->f);
  return ferror(out->f) ? write_failed(sys, out, errno ? errno : EIO) : TB_SIM_OK;
}

int tb_output_row(tb_system *sys, tb_output *out, double t, const double *y)
{
  const int n = row_columns(&sys->model);
  if (!out->row && !(out->row = malloc((size_t)n * sizeof *out->row)))
    return tb_fail(sys, TB_SIM_ENOMEM, -1, -1, "out of memory");
  double *row = out->row;
  row_values(&sys->model, t, y, row);
  errno = 0;
  fprintf(out->f, "%.17g", row[0]);
  for (int c = 1; c < n; c++) fprintf(out->f, ",%.17g", row[c]);
  fputc('\n', out->f);
  return ferror(out->f) ? write_failed(sys, out, errno ? errno : EIO) : TB_SIM_OK;
}

/* Puts the complete temporary file in place. */
static int commit(tb_system *sys, tb_output *out)
{
  const int fd = fileno(out->f);
  if (fsync(fd) != 0) return write_failed(sys, out, errno);
  /* The path may have been replaced by something else since the start. */
  int status = check_target(sys, out->path);
  if (status != TB_SIM_OK) return status;
  if (out->unnamed) {
    /* Give the unnamed file a temporary name, then rename it into place
     * (linkat cannot replace an existing file). */
    char proc[64];
    snprintf(proc, sizeof proc, "/proc/self/fd/%d", fd);
    for (int attempt = 0; !out->tmp_path; attempt++) {
      char suffix[64];
      snprintf(suffix, sizeof suffix, ".tmp%ld-%d-%d", (long)getpid(), fd, attempt);
      char *name = temp_name(out->path, suffix);
      if (!name) return tb_fail(sys, TB_SIM_ENOMEM, -1, -1, "out of memory");
      if (linkat(AT_FDCWD, proc, AT_FDCWD, name, AT_SYMLINK_FOLLOW) == 0) {
        out->tmp_path = name;
        break;
      }
      const int err = errno;
      status = tb_fail(sys, TB_SIM_EIO, -1, -1, "%s: cannot link the output file as %s: %s", out->path, name, strerror(err));
      free(name);
      if (err != EEXIST || attempt >= 100) return status;
    }
  }
  if (rename(out->tmp_path, out->path) != 0)
    return tb_fail(sys, TB_SIM_EIO, -1, -1, "%s: cannot rename %s into place: %s", out->path, out->tmp_path,
                   strerror(errno));
  free(out->tmp_path); /* renamed: nothing to remove any more */
  out->tmp_path = NULL;
  return TB_SIM_OK;
}

int tb_output_close(tb_system *sys, tb_output *out, bool keep)
{
  free(out->row);
  out->row = NULL;
  if (!out->f) return TB_SIM_OK;
  int status = TB_SIM_OK;
  if (out->to_stdout) {
    if (fflush(stdout) != 0 && keep) status = write_failed(sys, out, errno);
    out->f = NULL;
    return status;
  }
  if (keep) {
    if (fflush(out->f) != 0 || ferror(out->f)) status = write_failed(sys, out, errno ? errno : EIO);
    else status = commit(sys, out);
  }
  if (fclose(out->f) != 0 && keep && status == TB_SIM_OK) status = write_failed(sys, out, errno);
  out->f = NULL;
  /* Not renamed into place: the named temporary file goes (the unnamed one
   * vanished with its descriptor). */
  if (out->tmp_path) unlink(out->tmp_path);
  free(out->tmp_path);
  out->tmp_path = NULL;
  return status;
}

/* ---- public: what the output will hold ---- */

int tb_system_initial_body_state(tb_system *sys, int body, double offset[3], double velocity[3])
{
  if (!sys) return TB_SIM_EINVAL;
  int status = tb_system_prepare(sys);
  if (status != TB_SIM_OK) return status;
  if (body < 0 || body >= sys->nbodies)
    return tb_fail(sys, TB_SIM_EINVAL, body, -1, "initial body state: no body %d (%d bodies)", body, sys->nbodies);
  if (!offset || !velocity) return tb_fail(sys, TB_SIM_EINVAL, body, -1, "initial body state: offset or velocity is NULL");
  double *row = malloc((size_t)row_columns(&sys->model) * sizeof *row);
  if (!row) return tb_fail(sys, TB_SIM_ENOMEM, -1, -1, "out of memory");
  row_values(&sys->model, 0.0, sys->y0, row);
  memcpy(offset, row + 7 + 6 * body, 3 * sizeof *offset);
  memcpy(velocity, row + 10 + 6 * body, 3 * sizeof *velocity);
  free(row);
  return TB_SIM_OK;
}

/* The longest %.17g number ("-1.2345678901234567e-308") and its separator. */
#define MAX_VALUE_BYTES 25

int tb_system_output_size(tb_system *sys, const tb_run_options *options, long *rows, double *bytes)
{
  if (!sys) return TB_SIM_EINVAL;
  tb_clear_error(sys);
  int status = tb_check_run_options(sys, options);
  if (status == TB_SIM_OK) status = tb_system_prepare(sys);
  if (status != TB_SIM_OK) return status;
  const long count = tb_output_last_row(options) + 1;
  char *text = NULL;
  size_t length = 0;
  FILE *f = open_memstream(&text, &length);
  if (!f) return tb_fail(sys, TB_SIM_ENOMEM, -1, -1, "out of memory");
  write_header(sys, f);
  const bool ok = fclose(f) == 0;
  free(text);
  if (!ok) return tb_fail(sys, TB_SIM_ENOMEM, -1, -1, "out of memory");
  if (rows) *rows = count;
  if (bytes) *bytes = (double)length + (double)count * row_columns(&sys->model) * MAX_VALUE_BYTES;
  return TB_SIM_OK;
}
