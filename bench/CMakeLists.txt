# Benchmarks (Google Benchmark). See bench/README.md.
