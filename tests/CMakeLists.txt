# Unit tests (label "unit") use Criterion, one executable per component,
# each registered with ctest; the command's own tests run the CLI (tests/cli).
# Benchmark cases (label "benchmark") and convergence studies (labels
# "convergence", "convergence-long") run the tetherbench command.
function(tb_unit_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE PkgConfig::tb_criterion m)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests) # tb_test.h
  # --jobs 1: deterministic output.
  add_test(NAME ${name} COMMAND ${name} --jobs 1)
  # Show the measured errors (cr_log_info) in `ctest -V` output.
  set_tests_properties(${name} PROPERTIES LABELS unit ENVIRONMENT "CRITERION_VERBOSITY_LEVEL=1")
endfunction()

foreach(dir IN LISTS TB_ALL_COMPONENTS ITEMS cli install docs fuzz)
  if((NOT TB_ONLY OR dir IN_LIST TB_ONLY) AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

if(TB_ONLY)
  return() # the command-level tests below need every component
endif()

# Each built-in case is a ctest test: simulate, compare, pass/fail (label
# "benchmark"). Issue-specific studies get their own labels.
file(GLOB case_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/testcases/*.yaml)
list(REMOVE_ITEM case_files ${PROJECT_SOURCE_DIR}/testcases/database.yaml) # the data base, not a case
foreach(file IN LISTS case_files)
  get_filename_component(id ${file} NAME_WLE)
  add_test(NAME check_${id} COMMAND tetherbench check ${id})
  set_tests_properties(check_${id} PROPERTIES LABELS benchmark)
endforeach()

# Convergence studies (label "convergence"): the observed order of the
# node-based longitudinal modes against the continuum, the bead model's own
# modes matched to 1e-8 at every N, and the cell-centred chain's exact
# Legendre modes at every N. The quick default runs in about a minute; the
# long study (more and larger N) is switched on with -DTB_LONG_TESTS=ON.
option(TB_LONG_TESTS "Also run the long convergence studies" OFF)
function(tb_convergence_test name case beads)
  if(beads STREQUAL "")
    add_test(NAME ${name} COMMAND tetherbench converge ${case} ${ARGN}) # a study in rtol
  else()
    add_test(NAME ${name} COMMAND tetherbench converge ${case} --beads ${beads} ${ARGN})
  endif()
  set_tests_properties(${name} PROPERTIES LABELS convergence)
endfunction()
# Node-based: O(N^-2); the fitted order over 8..32 is 1.87 and rises towards 2
# with N (1.91 over 8..64), within the 0.25 the study allows for the
# pre-asymptotic range.
tb_convergence_test(converge_longitudinal_fixed modes-longitudinal-fixed 8,16,32 --expect-order 2:0.25)
tb_convergence_test(converge_longitudinal_two_masses modes-longitudinal-two-masses 8,16,32 --expect-order 2:0.25)
tb_convergence_test(converge_lateral_cell modes-lateral-free 4,8)
# Self-convergence of histories (the Working Group's cases, no closed form).
# In rtol: CVODE holds the local error of each step to the tolerance, so a
# method of order q has a global error ~ rtol^(q/(q+1)): 0.83 at BDF's order
# 5, 0.75 at order 3. Measured 0.83 to 0.93 over wg1's six reference
# columns (theta 0.93, phi 0.90, tension 0.83, the subsatellite's x, y, z
# 0.83 to 0.86), 0.82 to 0.88 over wg3-massless's. 0.85 +- 0.15 takes orders 3 to 5 and a
# controller that does a little better; an integrator whose error does not
# follow its tolerance (order near 0) fails. The study names bdf: `auto`
# picks adams for these ringing starts, whose orders up to 12 give 0.94 to
# 1.02 on wg3-massless, above this band for BDF (wg1: 0.94 to 0.98).
tb_convergence_test(converge_wg1_rtol wg1-out-of-plane "" --rtols 1e-7,1e-9,1e-11,1e-13 --integrator bdf
                    --expect-order 0.85:0.15)
tb_convergence_test(converge_wg3_massless_rtol wg3-massless "" --rtols 1e-7,1e-9,1e-11,1e-13 --integrator bdf
                    --expect-order 0.85:0.15)
# Through 56 slack phases (wg3-impulse-slack, 112 transitions at every
# rtol): the tension history at 0.859 over 1e-10 .. 1e-13 (differences
# 2.2e-2, 3.1e-3, 4.2e-4 N of its 117 N: a factor 7.1 and 7.3 per decade);
# from 1e-9 the first step is pre-asymptotic (a factor 3.0), from 1e-7 the
# order over the study is 0.51. 0.3 s. BDF's band, so it names bdf (auto
# runs adams on this impulse).
tb_convergence_test(converge_wg3_slack_rtol wg3-impulse-slack "" --rtols 1e-10,1e-11,1e-12,1e-13
                    --integrator bdf --expect-order 0.85:0.15)
# In beads: the node chain's O(N^-2). Over the first 600 s of wg2 (before
# the string modes' phase errors build up) the libration angles and the
# subsatellite's position converge at 2.01, 1.81, 1.87 and 1.81 over
# N = 16, 32, 64 (1 s); the bows are slower (1.36 and 1.64 over 16..128).
tb_convergence_test(converge_wg2_beads wg2-bowed-tether 16,32,64 --t-end 600 --expect-order 2:0.25
                    --columns line.theta,line.phi,subsatellite.x,subsatellite.z)
# The elevator's crawl on massive tethers in beads per segment (1, 2, 4;
# the first 3000 s): end tensions first order in the piece length, the
# station's reading and lengths second order, each order within its law's
# window and outside the other's; the 4-bead chain's s2 tension above the
# massless one's by s3's tidal weight (tests/cli/converge_elevator_beads.py,
# docs/elevator-scenarios.md, "Convergence in beads"; 5 s).
add_test(NAME converge_elevator_beads
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/cli/converge_elevator_beads.py $<TARGET_FILE:tetherbench>
                 ${PROJECT_SOURCE_DIR}/testcases/elevator-re-400-beads.yaml ${CMAKE_CURRENT_BINARY_DIR}/converge-elevator-beads)
set_tests_properties(converge_elevator_beads PROPERTIES LABELS convergence)
# The built-in 2-bead case in rtol over its first 6000 s (the crawl ends at
# 5317 s): 1.017, 1.016, 1.016 for the station's and the elevator's
# readings and s2's tension over 1e-7 .. 1e-13 (1.004 to 1.006 over the
# whole 12 000 s; 0.948 at 1 bead): BDF's error follows rtol, as
# rtol^(q/(q+1)) at its higher orders; 0.9 +- 0.15 takes 0.75 to 1.05, and
# an integrator whose error does not follow its tolerance (order near 0)
# fails. (s2.length and line.theta reach their rounding floor, 9e-10 m and
# 5e-13 rad, at 1e-11: not studied.) 12 s.
tb_convergence_test(converge_elevator_beads_rtol elevator-re-400-beads "" --rtols 1e-7,1e-9,1e-11,1e-13 --t-end 6000
                    --expect-order 0.9:0.15 --columns station.fx,elevator.f_along,s2.tension)
# Reference outputs (reference/README.md), regenerated and compared with the
# file here within the two error estimates: at 10 times the reference's
# rtol (label "convergence", half a second) and in full (label "reference").
add_test(NAME reference_wg1_cheap
         COMMAND tetherbench reference wg1-out-of-plane --rtol 1e-12 -o ${CMAKE_CURRENT_BINARY_DIR}/wg1-cheap.csv
                 --against ${PROJECT_SOURCE_DIR}/reference/wg1-out-of-plane/reference.csv)
set_tests_properties(reference_wg1_cheap PROPERTIES LABELS convergence)
# The same for wg3-impulse-slack (rtol 1e-12 against the 1e-13 reference:
# its tension history differs by its error estimate, 3.6e-6).
add_test(NAME reference_wg3_slack_cheap
         COMMAND tetherbench reference wg3-impulse-slack --rtol 1e-12 -o ${CMAKE_CURRENT_BINARY_DIR}/wg3-slack-cheap.csv
                 --against ${PROJECT_SOURCE_DIR}/reference/wg3-impulse-slack/reference.csv)
set_tests_properties(reference_wg3_slack_cheap PROPERTIES LABELS convergence)
# The reference files are those their checksums name (reference/SHA256SUMS):
# a reference changed by hand or by a regeneration not recorded there fails.
# Negative control: a copy with one digit changed fails the same check.
add_test(NAME reference_checksums
         COMMAND sh -c "cd \"$1\" && sha256sum --check --strict --quiet SHA256SUMS && d=$(mktemp -d) && cp -r . \"$d\" && sed -i '20s/5/6/' \"$d\"/wg3-massless/reference.csv && ! (cd \"$d\" && sha256sum --check --strict --quiet SHA256SUMS 2>/dev/null); rc=$?; rm -rf \"$d\"; exit $rc"
                 sh ${PROJECT_SOURCE_DIR}/reference)
set_tests_properties(reference_checksums PROPERTIES LABELS unit)
# Every reference regenerated in full (reference --all) on 1 and 2 threads:
# the same bytes, each agreeing with the file here; and a reference moved by
# 3 error estimates reported DISAGREE (tests/cli/reference_all.py, 30 s).
add_test(NAME reference_all_regenerates
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/cli/reference_all.py $<TARGET_FILE:tetherbench>
                 ${PROJECT_SOURCE_DIR}/reference ${CMAKE_CURRENT_BINARY_DIR}/reference-all)
set_tests_properties(reference_all_regenerates PROPERTIES LABELS reference TIMEOUT 600
                     PASS_REGULAR_EXPRESSION "\nidentical\n")
# A record sampled between the reference's rows (every 2.5 s) passes too:
# the interpolation errs by 6.4e-10 of the 1.7e-8 tolerance.
add_test(NAME reference_wg1_off_rows
         COMMAND sh -c "\"$1\" run wg1-out-of-plane --dt-out 2.5 --quiet -o \"$2\" && \"$1\" validate wg1-out-of-plane \"$2\""
                 sh $<TARGET_FILE:tetherbench> ${CMAKE_CURRENT_BINARY_DIR}/wg1-2.5s.csv)
set_tests_properties(reference_wg1_off_rows PROPERTIES LABELS benchmark)
# Slack intervals from rows every 1 s, twice the case's 0.5 s: the
# crossing rule's straight line through other rows than the reference's
# moves them by 0.028 s of the 0.035 s tolerance.
add_test(NAME reference_wg3_slack_off_rows
         COMMAND sh -c "\"$1\" run wg3-impulse-slack --dt-out 1 --quiet -o \"$2\" && \"$1\" validate wg3-impulse-slack \"$2\""
                 sh $<TARGET_FILE:tetherbench> ${CMAKE_CURRENT_BINARY_DIR}/wg3-slack-1s.csv)
set_tests_properties(reference_wg3_slack_off_rows PROPERTIES LABELS benchmark)
# wg3-impulse-slack's slack-intervals check through validate: the suite's
# record passes; one interval's end 1.01 tolerances late, one interval
# missing, and a tether that pushes each fail (exit 1) naming the interval
# (tests/cli/slack_intervals.py; 0.99 tolerances passes).
add_test(NAME slack_intervals_controls
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/cli/slack_intervals.py $<TARGET_FILE:tetherbench>
                 ${CMAKE_CURRENT_BINARY_DIR}/slack-intervals)
set_tests_properties(slack_intervals_controls PROPERTIES LABELS benchmark PASS_REGULAR_EXPRESSION "\ncontrols caught\n")
# The same for the elevator's crawl (docs/elevator-scenarios.md): rows every
# 1 s depart from the 5 s reference by 1.7e-8 (station.fx) against its 3.4e-7
# tolerance.
add_test(NAME reference_elevator_off_rows
         COMMAND sh -c "\"$1\" run elevator-re-100 --dt-out 1 --quiet -o \"$2\" && \"$1\" validate elevator-re-100 \"$2\""
                 sh $<TARGET_FILE:tetherbench> ${CMAKE_CURRENT_BINARY_DIR}/elevator-1s.csv)
set_tests_properties(reference_elevator_off_rows PROPERTIES LABELS benchmark)
# The Harris-Priester case's negative control in full: the same case with the
# exponential atmosphere in its place (the aero-thermal case's, Vallado's
# 400 km band) fails both its checks (drag 0.215 N against 0.412 N; a swing
# of 0.011 N against at least 0.1 N) and exits 1.
add_test(NAME check_harris_priester_control_exponential
         COMMAND sh -c "sed 's/atmosphere: {model: harris-priester, exponent: 2}/atmosphere: {model: exponential, density: 3.725e-12, altitude: 400.0e+3, scale_height: 58.515e+3}/' \"$1\" > \"$3\" && grep -q 'model: exponential' \"$3\" && \"$2\" check \"$3\"; echo \"exit status $?\""
                 sh ${PROJECT_SOURCE_DIR}/testcases/elevator-harris-priester.yaml $<TARGET_FILE:tetherbench>
                 ${CMAKE_CURRENT_BINARY_DIR}/harris-priester-exponential.yaml)
set_tests_properties(check_harris_priester_control_exponential PROPERTIES LABELS benchmark
                     PASS_REGULAR_EXPRESSION "drag_at_start +FAIL[^\n]*\n[^\n]*bulge_swing +FAIL.*exit status 1")
# The continuum reference's control: wg2's tether in 32 node beads (a
# model too coarse for the checks, which admit 64) fails every check of
# wg2-bowed-tether-continuum (docs/working-group-cases.md), where against a
# bead-model reference another bead count would be n/a.
add_test(NAME check_wg2_continuum_control_32_beads
         COMMAND sh -c "sed 's/tether_overrides: {beads: 64}/tether_overrides: {beads: 32}/' \"$1\" > \"$3\" && grep -q 'beads: 32}' \"$3\" && \"$2\" check \"$3\"; echo \"exit status $?\""
                 sh ${PROJECT_SOURCE_DIR}/testcases/wg2-bowed-tether-continuum.yaml $<TARGET_FILE:tetherbench>
                 ${CMAKE_CURRENT_BINARY_DIR}/wg2-continuum-32.yaml)
set_tests_properties(check_wg2_continuum_control_32_beads PROPERTIES LABELS benchmark
                     PASS_REGULAR_EXPRESSION "theta_history +FAIL[^\n]*\n[^\n]*phi_history +FAIL[^\n]*\n[^\n]*bow_in_history +FAIL[^\n]*\n[^\n]*bow_out_history +FAIL[^\n]*\n[^\n]*subsatellite_x_history +FAIL[^\n]*\n[^\n]*subsatellite_z_history +FAIL.*exit status 1")
if(TB_LONG_TESTS)
  tb_convergence_test(converge_longitudinal_fixed_long modes-longitudinal-fixed 8,16,32,64,128 --expect-order 2:0.25)
  tb_convergence_test(converge_longitudinal_two_masses_long modes-longitudinal-two-masses 8,16,32,64,128 --expect-order 2:0.25)
  tb_convergence_test(converge_lateral_cell_long modes-lateral-free 4,8,16,32)
  set_tests_properties(converge_longitudinal_fixed_long converge_longitudinal_two_masses_long
                       converge_lateral_cell_long PROPERTIES LABELS convergence-long)
endif()
