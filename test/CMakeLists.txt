find_package(Threads REQUIRED)
add_subdirectory(unit)
add_subdirectory(lit)
add_subdirectory(exec)
add_subdirectory(fuzz)

# .ci/run must run the README's test command verbatim.
add_test(NAME ci-runs-readme-command
  COMMAND sh -c "grep -qxF \"$(tail -n 1 .ci/run)\" README.md"
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
