# Benchmarks: built with the project, run by hand (bench/run.sh), not by ctest.
foreach(b bench_axi bench_bem_axi bench_wheel_radiation bench_bem_scan)
  add_executable(${b} ${b}.cpp)
  target_link_libraries(${b} PRIVATE eulerwheel)
  set_target_properties(${b} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endforeach()
# SLEPc's PEP against the reduced method of campbell --backend slepc (bench/pep_vs_reduced.sh).
if(EW_SLEPC)
  add_executable(bench_pep bench_pep.cpp)
  target_link_libraries(bench_pep PRIVATE eulerwheel_slepc)
  target_compile_options(bench_pep PRIVATE -Wall -Wextra)
  set_target_properties(bench_pep PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endif()
