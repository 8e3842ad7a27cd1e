# A project that uses the installed shell library alone: find_package(capsflow) + capsflow::shell.
cmake_minimum_required(VERSION 3.20)
project(shell_consumer CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(capsflow REQUIRED)
add_executable(shell_consumer main.cpp)
target_link_libraries(shell_consumer PRIVATE capsflow::shell)
