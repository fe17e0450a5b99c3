# A project outside footfall's tree that uses only the installed package.
cmake_minimum_required(VERSION 3.25)
project(footfall_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(warnings -Wall -Wextra -Wpedantic -Werror)

find_package(footfall 0.1 CONFIG REQUIRED)

# What a user who plans footsteps links: the planners alone (core comes with them).
add_executable(consumer_planners planners_only.cpp)
target_link_libraries(consumer_planners PRIVATE footfall::planners)
target_compile_options(consumer_planners PRIVATE ${warnings})

# Everything, through the umbrella header footfall/footfall.hpp.
add_executable(consumer_all main.cpp)
target_link_libraries(consumer_all PRIVATE footfall::footfall)
target_compile_options(consumer_all PRIVATE ${warnings})
