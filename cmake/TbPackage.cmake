# Installation: the libraries with their headers (tb_library), the command,
# a CMake package (find_package(tetherbench) -> tetherbench::<component>) and
# pkg-config files (tetherbench-<component>.pc, and tetherbench.pc for all).
include(CMakePackageConfigHelpers)
set(TB_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/tetherbench)

install(FILES ${PROJECT_BINARY_DIR}/include/tb_version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tetherbench)
install(EXPORT tetherbenchTargets NAMESPACE tetherbench:: DESTINATION ${TB_CMAKE_DIR})

get_target_property(tb_type tb_physics TYPE)
if(NOT TB_ONLY)
  install(TARGETS tetherbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
if(tb_type STREQUAL "STATIC_LIBRARY")
  set(TB_STATIC TRUE)
else()
  set(TB_STATIC FALSE)
endif()
configure_package_config_file(cmake/tetherbenchConfig.cmake.in
  ${PROJECT_BINARY_DIR}/tetherbenchConfig.cmake INSTALL_DESTINATION ${TB_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/tetherbenchConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/tetherbenchConfig.cmake ${PROJECT_BINARY_DIR}/tetherbenchConfigVersion.cmake
  DESTINATION ${TB_CMAKE_DIR})

# pkg-config: one file per component, Requires following the library graph.
# Private dependencies are listed for static linking (pkg-config --static).
set(tb_pc_requires_physics "")
set(tb_pc_requires_analytic "tetherbench-physics")
set(tb_pc_requires_compare "")
set(tb_pc_requires_simulator "tetherbench-physics tetherbench-analytic")
set(tb_pc_requires_verify "tetherbench-physics tetherbench-analytic tetherbench-compare")
set(tb_pc_requires_runner "tetherbench-verify tetherbench-simulator")
set(tb_pc_private_physics "")
set(tb_pc_private_analytic "gsl")
set(tb_pc_private_compare "fftw3 gsl")
set(tb_pc_private_simulator "gsl lapacke")
set(tb_pc_private_verify "libfyaml gsl")
set(tb_pc_private_runner "libfyaml")
set(tb_pc_libs_private_compare "-lfftw3_threads -pthread")
set(tb_pc_libs_private_runner "-pthread")
set(tb_pc_libs_private_simulator
  "-lsundials_cvode -lsundials_arkode -lsundials_nvecserial -lsundials_sunmatrixsparse -lsundials_sunlinsolklu -lsundials_sunnonlinsolfixedpoint -lklu")
# Relocatable: the prefix is found from the .pc file's own place.
file(RELATIVE_PATH tb_pc_up /x/${CMAKE_INSTALL_LIBDIR}/pkgconfig /x)
set(TB_PC_PREFIX "\${pcfiledir}/${tb_pc_up}")
foreach(component IN LISTS TB_COMPONENTS)
  set(TB_PC_NAME tetherbench-${component})
  set(TB_PC_LIB tetherbench_${component})
  set(TB_PC_REQUIRES "${tb_pc_requires_${component}}")
  set(TB_PC_REQUIRES_PRIVATE "${tb_pc_private_${component}}")
  set(TB_PC_LIBS_PRIVATE "${tb_pc_libs_private_${component}} -lm")
  configure_file(cmake/tetherbench-component.pc.in ${PROJECT_BINARY_DIR}/pkgconfig/tetherbench-${component}.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/pkgconfig/tetherbench-${component}.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endforeach()
list(TRANSFORM TB_COMPONENTS PREPEND "tetherbench-" OUTPUT_VARIABLE tb_all)
string(JOIN " " TB_PC_ALL ${tb_all})
configure_file(cmake/tetherbench.pc.in ${PROJECT_BINARY_DIR}/pkgconfig/tetherbench.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/pkgconfig/tetherbench.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
