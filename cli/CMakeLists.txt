# The tetherbench command: argument handling and printing over
# tetherbench::runner (which brings the engine and the simulator).
add_executable(tetherbench main.c json.c)
target_link_libraries(tetherbench PRIVATE tb_runner m)
