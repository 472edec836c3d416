# Benchmarks are run by hand (bench/run.sh), not by ctest.
