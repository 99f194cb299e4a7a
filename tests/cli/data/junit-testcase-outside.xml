<?xml version="1.0" encoding="UTF-8"?>
<!-- Negative control of tests/cli/junit.xsd: well-formed XML, but a
     testcase directly in testsuites, outside any testsuite. -->
<testsuites name="tetherbench suite" tests="1" failures="0" errors="0" skipped="0" time="0.151">
  <testcase classname="libration-in-1km" name="omega_libration" time="0.000"/>
</testsuites>
