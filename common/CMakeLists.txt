# common: the few utilities every module shares (errors with context, atomic file output, timing).
capsflow_add_module(common
  SOURCES atomic_write.cpp validate.cpp
  HEADERS error.hpp atomic_write.hpp timer.hpp validate.hpp)
