# Google Benchmark programs: one per hot path (see bench/README.md).
