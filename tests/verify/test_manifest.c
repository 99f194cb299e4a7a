/*
 * test_manifest.c - simulator manifests (docs/reports.md): the suite's own
 * (testcases/simulators/tetherbench.yaml) read field by field, a
 * third-party manifest with every group, and the exact
 * "file:line: field: what is wrong" message of each mistake.
 */
#include "verify_test.h"

#include <stdio.h>

static int attribute(const char *abbrev)
{
  for (int i = 0; i < tb_manifest_attribute_count(); i++)
    if (!strcmp(tb_manifest_attribute_at(i)->abbrev, abbrev)) return i;
  cr_assert_fail("no attribute %s", abbrev);
  return -1;
}

static int parse(tb_manifest *m, const char *text, int allow_measured, char *error, size_t n)
{
  return tb_manifest_parse(m, "m.yaml", text, strlen(text), allow_measured, error, n);
}

static void refused(const char *text, const char *message)
{
  tb_manifest m;
  char error[1024];
  cr_assert_eq(parse(&m, text, 0, error, sizeof error), TB_VERIFY_ECASE, "accepted:\n%s", text);
  cr_assert_str_eq(error, message);
  cr_assert_str_eq(m.name, "", "nothing is kept from a refused manifest");
}

Test(manifest, attribute_table)
{
  /* the questionnaire's items: 5 end-mass models, 5 structures, 7 tether
   * properties, 3 controls, 6 environment models, 3 restrictions */
  cr_assert_eq(tb_manifest_attribute_count(), 29);
  cr_assert_leq(tb_manifest_attribute_count(), TB_MANIFEST_MAX_ATTRIBUTES);
  cr_assert_null(tb_manifest_attribute_at(-1));
  cr_assert_null(tb_manifest_attribute_at(29));
  int graded = 0;
  for (int i = 0; i < 29; i++) {
    const tb_manifest_attribute *a = tb_manifest_attribute_at(i);
    graded += a->graded;
    cr_assert_eq(!strcmp(a->group, "environment"), a->graded, "%s", a->item);
    for (int k = 0; k < i; k++) cr_assert_str_neq(a->abbrev, tb_manifest_attribute_at(k)->abbrev, "abbreviations differ");
  }
  cr_assert_eq(graded, 6);
}

Test(manifest, suite_own)
{
  char path[4096], error[1024];
  snprintf(path, sizeof path, "%s/testcases/simulators/tetherbench.yaml", TB_SOURCE_DIR);
  tb_manifest m;
  cr_assert_eq(tb_manifest_load(&m, path, 1, error, sizeof error), TB_VERIFY_OK, "%s", error);
  cr_assert_str_eq(m.name, "tetherbench");
  cr_assert_str_eq(m.stage, "development");
  cr_assert_str_eq(m.language, "C17");
  cr_assert_eq(m.interactive, 0);
  cr_assert_eq(m.cpu_measured, 1);
  cr_assert(isnan(m.cpu_per_orbit), "measured: no figure typed in");
  int set = 0;
  for (int i = 0; i < tb_manifest_attribute_count(); i++) set += m.attributes[i] != 0;
  cr_assert_eq(set, 5, "point masses, lumped-mass, elastic, damped, gravity");
  cr_assert_eq(m.attributes[attribute("EP")], 1);
  cr_assert_eq(m.attributes[attribute("SL")], 1);
  cr_assert_eq(m.attributes[attribute("PE")], 1);
  cr_assert_eq(m.attributes[attribute("PD")], 1);
  cr_assert_eq(m.attributes[attribute("NG")], 2, "zonal gravity to J4: complex");
  /* the same file without leave to be measured: a third party's must give seconds */
  cr_assert_eq(tb_manifest_load(&m, path, 0, error, sizeof error), TB_VERIFY_ECASE);
  cr_assert(strstr(error, "tetherbench.yaml:24: cpu_per_orbit_10_masses: 'measured' is for the suite's own simulator"),
            "%s", error);
}

Test(manifest, every_group)
{
  static const char text[] = "name: peer\n"
                             "institute: somewhere\n"
                             "features: everything\n"
                             "derived_from: GTOSS\n"
                             "stage: operational\n"
                             "end_masses: [point, attitude, drag]\n"
                             "tether:\n"
                             "  structure: [finite-element]\n"
                             "  properties: [elastic, bending, electrodynamic]\n"
                             "control: [reel, thrusters]\n"
                             "environment: {atmosphere: complex, magnetic-field: simple, gravity: complex, plasma: none}\n"
                             "restrictions: [small-angles]\n"
                             "language: FORTRAN 77\n"
                             "availability: on request\n"
                             "outputs: printer plots\n"
                             "interactive: true\n"
                             "documentation: a report\n"
                             "cpu_per_orbit_10_masses: 12.5\n"
                             "category: research\n";
  tb_manifest m;
  char error[1024];
  cr_assert_eq(parse(&m, text, 0, error, sizeof error), TB_VERIFY_OK, "%s", error);
  cr_assert_str_eq(m.name, "peer");
  cr_assert_str_eq(m.derived_from, "GTOSS");
  cr_assert_str_eq(m.language, "FORTRAN 77");
  cr_assert_eq(m.interactive, 1);
  cr_assert_eq(m.cpu_per_orbit, 12.5);
  cr_assert_eq(m.cpu_measured, 0);
  static const char *const on[] = {"EP", "EA", "ED", "SFE", "PE", "PB", "PEd", "CR", "CT", "RA", NULL};
  int set = 0;
  for (int i = 0; i < tb_manifest_attribute_count(); i++) set += m.attributes[i] != 0;
  cr_assert_eq(set, 13, "10 items and 3 environment models (plasma: none)");
  for (int i = 0; on[i]; i++) cr_assert_eq(m.attributes[attribute(on[i])], 1, "%s", on[i]);
  cr_assert_eq(m.attributes[attribute("NA")], 2);
  cr_assert_eq(m.attributes[attribute("NM")], 1);
  cr_assert_eq(m.attributes[attribute("NG")], 2);
  cr_assert_eq(m.attributes[attribute("NP")], 0);
  /* only the name is required */
  cr_assert_eq(parse(&m, "name: bare\n", 0, error, sizeof error), TB_VERIFY_OK, "%s", error);
  cr_assert_eq(m.interactive, -1);
  cr_assert(isnan(m.cpu_per_orbit));
}

Test(manifest, mistakes)
{
  refused("name: x\nlanguge: C\n", "m.yaml:2: languge: unknown key");
  refused("institute: x\n", "m.yaml:1: name: missing");
  refused("name: ''\n", "m.yaml:1: name: must not be empty");
  refused("name: x\nstage: alpha\n", "m.yaml:2: stage: 'alpha' is not one of: planned, development, operational, retired");
  refused("name: x\nend_masses: [point, rigid]\n",
          "m.yaml:2: end_masses[1]: 'rigid' is not one of: fixed, point, attitude, drag, aerodynamics");
  refused("name: x\nend_masses: point\n",
          "m.yaml:2: end_masses: must be a list of: fixed, point, attitude, drag, aerodynamics");
  refused("name: x\nend_masses: [point, point]\n", "m.yaml:2: end_masses[1]: 'point' given twice");
  refused("name: x\ntether:\n  structure: [beads]\n",
          "m.yaml:3: tether.structure[0]: 'beads' is not one of: rigid, lumped-mass, finite-element, finite-difference, modal");
  refused("name: x\ntether:\n  stiffness: [elastic]\n", "m.yaml:3: tether.stiffness: unknown key");
  refused("name: x\ntether: [elastic]\n", "m.yaml:2: tether: must be a mapping of key: value");
  refused("name: x\ncontrol: [current, winch]\n", "m.yaml:2: control[1]: 'winch' is not one of: reel, current, thrusters");
  refused("name: x\nenvironment:\n  gravity: full\n", "m.yaml:3: environment.gravity: 'full' is not one of: none, simple, complex");
  refused("name: x\nenvironment:\n  sun: simple\n", "m.yaml:3: environment.sun: unknown key");
  refused("name: x\nrestrictions: [short]\n",
          "m.yaml:2: restrictions[0]: 'short' is not one of: short-tether, small-angles, nearly-straight");
  refused("name: x\ninteractive: yes\n", "m.yaml:2: interactive: 'yes' is not true or false");
  refused("name: x\ncpu_per_orbit_10_masses: -1.0\n",
          "m.yaml:2: cpu_per_orbit_10_masses: must be a positive number of CPU seconds");
  refused("name: x\ncpu_per_orbit_10_masses: 1e3\n",
          "m.yaml:2: cpu_per_orbit_10_masses: '1e3': write it as 1.0e+3 (YAML 1.1 readers such as PyYAML read '1e3' as text)");
  refused("name: x\ncpu_per_orbit_10_masses: measured\n",
          "m.yaml:2: cpu_per_orbit_10_masses: 'measured' is for the suite's own simulator (the report times it): give CPU seconds");
  refused("name: x\nname: y\n", "m.yaml:2: name: given twice");
  refused("- name: x\n", "m.yaml:1: manifest: the document must be a mapping (name:, institute:, ...)");
  refused("name: x\n---\nname: y\n", "m.yaml:2: yaml: a second YAML document: the file holds one");
}

Test(manifest, files)
{
  tb_manifest m;
  char error[1024];
  cr_assert_eq(tb_manifest_load(&m, "/nonexistent/manifest.yaml", 0, error, sizeof error), TB_VERIFY_EIO);
  cr_assert_str_eq(error, "/nonexistent/manifest.yaml: cannot open: No such file or directory");
  cr_assert_eq(tb_manifest_parse(NULL, "x", "", 0, 0, error, sizeof error), TB_VERIFY_EINVAL);
  cr_assert_eq(tb_manifest_load(&m, NULL, 0, NULL, 0), TB_VERIFY_EINVAL, "no error buffer is fine");
}
