#pragma once
// The work of `monoscan gp train|scan|eval` (cmd_gp.cpp parses the arguments).

#include <filesystem>
#include <string>

namespace monoscan::cli {

struct GpTrainOptions {
    std::filesystem::path dataset, out;
    std::string frames;
    std::string features = "edges";
    bool gbp = false;
    double gbp_length_rad = 0.05;
    int inducing = 256;
    int hyper_subset = 600;
    int column_step = 4;   ///< every k-th column of a training frame
    int tune_frames = 60;  ///< frames the edge thresholds are optimised on
    int pca_row_step = 0;  ///< 0: 1 for panoramas, 4 for perspective frames
    int pca_columns = 32;  ///< strips per frame the PCA is fitted on
    int exact_check = 0;   ///< > 0: compare the sparse GP with an exact one on this many columns
};
struct GpScanOptions {
    std::filesystem::path model, dataset, out;
    std::string frames;
    int beam_step = 2;
    bool gbp = false;  ///< angular smoothing even if the model was trained without it
};
struct GpEvalOptions {
    std::filesystem::path dataset, scans, json;
    std::string frames;
};

void run_gp_train(const GpTrainOptions& o, bool quiet);
void run_gp_scan(const GpScanOptions& o, bool quiet);
void run_gp_eval(const GpEvalOptions& o);

}  // namespace monoscan::cli
