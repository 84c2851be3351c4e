# graph benchmarks (issue 3)
