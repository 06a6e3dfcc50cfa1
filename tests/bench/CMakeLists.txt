# Benchmarks: Google Benchmark executables in build/bench/, one folder per topic; not run by ctest.
curvetrack_add_subdirectories(.)
