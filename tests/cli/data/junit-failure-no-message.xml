<?xml version="1.0" encoding="UTF-8"?>
<!-- Negative control of tests/cli/junit.xsd: well-formed XML, but a
     failure without its message attribute. -->
<testsuites name="tetherbench validate" tests="1" failures="1" errors="0" skipped="0" time="0.288">
  <testsuite name="libration-in-1km" tests="1" failures="1" errors="0" skipped="0" time="0.288">
    <testcase classname="libration-in-1km" name="omega_libration" time="0.000">
      <failure type="tolerance">measured 0.0020033329971589449</failure>
    </testcase>
  </testsuite>
</testsuites>
