#pragma once
// A console reporter that also prints every benchmark's median real time as a ratio to the
// floor benchmark (bench/floor.hpp) measured in the same run (DESIGN.md, Benchmarks). Medians
// come from --benchmark_repetitions=N; without repetitions the single run is used.

#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace monoscan::bench {

class RatioReporter : public benchmark::ConsoleReporter {
  public:
    void ReportRuns(const std::vector<Run>& runs) override {
        ConsoleReporter::ReportRuns(runs);
        for (const auto& run : runs) {
            const std::string name = run.benchmark_name();
            const bool median = run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
            const bool single = run.run_type == Run::RT_Iteration;
            if (!median && !single) continue;
            const std::string base = name.substr(0, name.find("_median"));
            // In milliseconds whatever unit the benchmark reports in (us for Classify).
            const double ms =
                run.GetAdjustedRealTime() * 1e3 / benchmark::GetTimeUnitMultiplier(run.time_unit);
            if (median || !medians_.count(base)) medians_[base] = ms;
        }
    }
    void Finalize() override {
        ConsoleReporter::Finalize();
        const auto floor = medians_.find("BM_Floor_Filter3x3_640x480");
        if (floor == medians_.end()) return;
        std::printf("\nratio to BM_Floor_Filter3x3_640x480 (median %.3f ms), same run:\n",
                    floor->second);
        for (const auto& [name, ms] : medians_)
            if (name != floor->first)
                std::printf("  %-40s %8.3f ms  %6.2f x floor\n", name.c_str(), ms,
                            ms / floor->second);
    }

  private:
    std::map<std::string, double> medians_;
};

/// main() of a benchmark program that prints the ratios.
inline int run_with_ratios(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    RatioReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    benchmark::Shutdown();
    return 0;
}

}  // namespace monoscan::bench
