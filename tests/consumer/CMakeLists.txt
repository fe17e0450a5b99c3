# A project outside footfall's tree that uses only the installed package.
cmake_minimum_required(VERSION 3.25)
project(footfall_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(footfall 0.1 CONFIG REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE footfall::footfall)
target_compile_options(consumer PRIVATE -Wall -Wextra -Wpedantic -Werror)
