find_package(Threads REQUIRED)
add_subdirectory(unit)
add_subdirectory(lit)
add_subdirectory(exec)
