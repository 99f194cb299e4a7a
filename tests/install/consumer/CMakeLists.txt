# A consumer of the installed package, as a third party writes one.
cmake_minimum_required(VERSION 3.25)
project(tetherbench_consumer C)
find_package(tetherbench 0.3 REQUIRED)
add_executable(consumer consumer.c)
target_link_libraries(consumer PRIVATE tetherbench::verify m)
