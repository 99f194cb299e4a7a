# RunInstall.cmake - installs the build into a fresh prefix and builds a
# consumer against it, once with CMake (find_package) and once with
# pkg-config, then runs both. -DBUILD_DIR, -DWORK (scratch), -DSOURCE (consumer).
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(prefix ${WORK}/prefix)

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

run("install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(f include/tetherbench/tb_verify.h include/tetherbench/tb_version.h bin/tetherbench
          lib/cmake/tetherbench/tetherbenchConfig.cmake lib/pkgconfig/tetherbench-verify.pc)
  file(GLOB found ${prefix}/${f} ${prefix}/*/${f} ${prefix}/lib/*/${f})
  if(NOT found AND NOT EXISTS ${prefix}/${f})
    string(REPLACE "lib/" "lib/x86_64-linux-gnu/" alt ${f})
    if(NOT EXISTS ${prefix}/${alt})
      message(FATAL_ERROR "the install lacks ${f}")
    endif()
  endif()
endforeach()

# The installed command runs from its prefix.
run("installed tetherbench" ${prefix}/bin/tetherbench --version)

# CMake consumer
run("consumer configure" ${CMAKE_COMMAND} -S ${SOURCE} -B ${WORK}/cmake-build -DCMAKE_PREFIX_PATH=${prefix})
run("consumer build" ${CMAKE_COMMAND} --build ${WORK}/cmake-build)
file(GLOB libdirs ${prefix}/lib ${prefix}/lib/*)
string(JOIN ":" ldpath ${libdirs})
run("consumer (CMake)" ${CMAKE_COMMAND} -E env LD_LIBRARY_PATH=${ldpath} ${WORK}/cmake-build/consumer)
message(STATUS "CMake consumer: ${last_output}")

# pkg-config consumer
file(GLOB pcdirs ${prefix}/lib/pkgconfig ${prefix}/lib/*/pkgconfig)
string(JOIN ":" pcpath ${pcdirs})
execute_process(COMMAND ${CMAKE_COMMAND} -E env PKG_CONFIG_PATH=${pcpath} pkg-config --cflags --libs tetherbench-verify
                RESULT_VARIABLE rc OUTPUT_VARIABLE flags OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "pkg-config tetherbench-verify failed: ${err}")
endif()
separate_arguments(flags UNIX_COMMAND "${flags}")
run("consumer build (pkg-config)" cc -std=c17 -o ${WORK}/pc-consumer ${SOURCE}/consumer.c ${flags} -lm)
run("consumer (pkg-config)" ${CMAKE_COMMAND} -E env LD_LIBRARY_PATH=${ldpath} ${WORK}/pc-consumer)
message(STATUS "pkg-config consumer: ${last_output}")
