# tb_library(<component> SOURCES ... HEADER <public header>
#            [PUBLIC <targets>] [PRIVATE <targets>])
# One component = one library tetherbench::<component> (file
# libtetherbench_<component>), its public header installed under
# include/tetherbench/, versioned with the project.
set(TB_COMPONENTS "" CACHE INTERNAL "")
function(tb_library component)
  cmake_parse_arguments(L "" "HEADER" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  set(target tb_${component})
  add_library(${target} ${L_SOURCES})
  add_library(tetherbench::${component} ALIAS ${target})
  set_target_properties(${target} PROPERTIES
    OUTPUT_NAME tetherbench_${component}
    EXPORT_NAME ${component}
    VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
    C_VISIBILITY_PRESET default
    PUBLIC_HEADER ${L_HEADER})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC ${L_PUBLIC} PRIVATE ${L_PRIVATE} m)
  install(TARGETS ${target} EXPORT tetherbenchTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
    PUBLIC_HEADER DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tetherbench)
  set(TB_COMPONENTS ${TB_COMPONENTS} ${component} CACHE INTERNAL "")
endfunction()
