#include "io/selfsup_model.hpp"

#include <cmath>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "io/atomic_file.hpp"

namespace monoscan::io {

namespace {

using ojson = nlohmann::ordered_json;
constexpr const char* kFormat = "monoscan-selfsup-model";

ojson table_json(const cv::Mat& t) {
    ojson rows = ojson::array();
    for (int r = 0; r < t.rows; ++r) {
        std::vector<float> row(t.ptr<float>(r), t.ptr<float>(r) + t.cols);
        rows.push_back(row);
    }
    return rows;
}

ojson settings_json(const classify::FusedConfig& c) {
    return {{"colour",
             {{"hue_bins", c.colour.hue_bins},
              {"sat_bins", c.colour.sat_bins},
              {"smoothing_sigma_bins", c.colour.smoothing_sigma_bins},
              {"min_pixels_per_class", c.colour.min_pixels_per_class}}},
            {"texture",
             {{"stride_px", c.texture.stride_px},
              {"class_fraction", c.texture.class_fraction},
              {"min_labelled_fraction", c.texture.min_labelled_fraction},
              {"min_patches_per_class", c.texture.min_patches_per_class},
              {"max_patches_per_class", c.texture.max_patches_per_class},
              {"cv_folds", c.texture.cv_folds},
              {"c_grid", c.texture.c_grid},
              {"gamma_grid", c.texture.gamma_grid},
              {"seed", c.texture.seed}}},
            {"relaxation",
             {{"max_iterations", c.relaxation.max_iterations},
              {"tolerance", c.relaxation.tolerance},
              {"weight", c.relaxation.weight}}},
            {"max_training_error", c.max_training_error}};
}

// Reads fields by their dotted path, so that every error names the field.
class Reader {
  public:
    explicit Reader(std::string file) : file_(std::move(file)) {}
    [[noreturn]] void fail(const std::string& field, const std::string& what) const {
        throw Error(file_, 0, field + ": " + what);
    }
    const ojson& at(const ojson& j, const std::string& key, const std::string& field) const {
        if (!j.is_object() || !j.contains(key)) fail(field, "missing");
        return j.at(key);
    }
    double number(const ojson& j, const std::string& key, const std::string& path) const {
        const std::string field = path.empty() ? key : path + "." + key;
        const ojson& v = at(j, key, field);
        if (!v.is_number()) fail(field, "not a number");
        const double d = v.get<double>();
        if (!std::isfinite(d)) fail(field, "not finite");
        return d;
    }
    int integer(const ojson& j, const std::string& key, const std::string& path) const {
        const double d = number(j, key, path);
        if (d != std::floor(d) || std::abs(d) > 1e9)
            fail(path.empty() ? key : path + "." + key, "not an integer");
        return static_cast<int>(d);
    }
    std::vector<double> numbers(const ojson& j, const std::string& field) const {
        if (!j.is_array()) fail(field, "not an array");
        std::vector<double> out;
        for (std::size_t i = 0; i < j.size(); ++i) {
            if (!j[i].is_number()) fail(field + "[" + std::to_string(i) + "]", "not a number");
            out.push_back(j[i].get<double>());
            if (!std::isfinite(out.back()))
                fail(field + "[" + std::to_string(i) + "]", "not finite");
        }
        return out;
    }
    std::vector<double> numbers(const ojson& j, const std::string& key,
                                const std::string& path) const {
        return numbers(at(j, key, path + "." + key), path + "." + key);
    }
    std::string text(const ojson& j, const std::string& key, const std::string& path) const {
        const std::string field = path.empty() ? key : path + "." + key;
        const ojson& v = at(j, key, field);
        if (!v.is_string()) fail(field, "not a string");
        return v.get<std::string>();
    }

  private:
    std::string file_;
};

std::vector<float> to_floats(const std::vector<double>& v) { return {v.begin(), v.end()}; }

}  // namespace

void write_selfsup_model(const std::filesystem::path& path, const SelfSupModel& m) {
    const classify::FusedModelParts& p = m.parts;
    if (p.colour_table.empty() || p.texture.support_vectors.empty())
        throw std::invalid_argument("selfsup model: not trained");
    ojson j;
    j["format"] = kFormat;
    j["version"] = SelfSupModel::kVersion;
    j["classifier"] = pipeline::to_string(m.classifier);
    j["image_width"] = m.image_width;
    j["image_height"] = m.image_height;
    j["settings"] = settings_json(m.config);
    j["colour"] = {{"table", table_json(p.colour_table)}};
    const classify::TextureModelParts& t = p.texture;
    j["texture"] = {{"grid",
                     {{"patch_px", t.grid.patch_px},
                      {"stride_px", t.grid.stride_px},
                      {"nx", t.grid.nx},
                      {"ny", t.grid.ny},
                      {"width", t.grid.width},
                      {"height", t.grid.height}}},
                    {"mean", t.mean},
                    {"scale", t.scale},
                    {"svm",
                     {{"C", t.c},
                      {"gamma", t.gamma},
                      {"rho", t.rho},
                      {"prob_a", t.prob_a},
                      {"prob_b", t.prob_b},
                      {"labels", t.labels},
                      {"class_sv", t.class_sv},
                      {"coef", t.coef},
                      {"support_vectors", t.support_vectors}}}};
    ojson r = ojson::array();
    for (const auto& dir : p.compatibility.r) r.push_back({dir[0], dir[1]});
    j["relaxation"] = {{"r", r}, {"prior", p.compatibility.prior}};
    j["training"] = {{"dataset", m.training_dataset},
                     {"frame", m.training_frame},
                     {"labels", m.labels},
                     {"training_error", m.report.training_error},
                     {"colour_training_error", m.report.colour_training_error},
                     {"texture_cv_error", m.report.texture_cv_error},
                     {"learnable", m.report.learnable},
                     {"traversable_patches", m.report.texture.traversable_patches},
                     {"obstacle_patches", m.report.texture.obstacle_patches},
                     {"support_vectors", m.report.texture.support_vectors}};
    write_file_atomic(path, j.dump(1) + "\n");
}

bool is_selfsup_model_file(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::string head(256, '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(in.gcount()));
    return head.find(std::string("\"") + kFormat + "\"") != std::string::npos;
}

SelfSupModel read_selfsup_model(const std::filesystem::path& path) {
    const std::string file = path.string();
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(file, 0, "cannot open the model file");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ojson j;
    try {
        j = ojson::parse(text);
    } catch (const nlohmann::json::exception& e) {
        throw Error(file, 0, std::string("not JSON: ") + e.what());
    }
    const Reader rd(file);
    if (rd.text(j, "format", "") != kFormat) rd.fail("format", "not " + std::string(kFormat));
    if (rd.integer(j, "version", "") != SelfSupModel::kVersion)
        rd.fail("version", "version " + std::to_string(rd.integer(j, "version", "")) +
                               " is not supported (this monoscan reads version " +
                               std::to_string(SelfSupModel::kVersion) + ")");
    SelfSupModel m;
    try {
        m.classifier = pipeline::parse_selfsup_output(rd.text(j, "classifier", ""));
    } catch (const std::invalid_argument& e) {
        rd.fail("classifier", e.what());
    }
    m.image_width = rd.integer(j, "image_width", "");
    m.image_height = rd.integer(j, "image_height", "");
    if (m.image_width < 16 || m.image_height < 16 || m.image_width > 20000 ||
        m.image_height > 20000)
        rd.fail("image_width", "image size must be in [16, 20000]");

    // Settings.
    const ojson& s = rd.at(j, "settings", "settings");
    classify::FusedConfig& c = m.config;
    const ojson& sc = rd.at(s, "colour", "settings.colour");
    c.colour.hue_bins = rd.integer(sc, "hue_bins", "settings.colour");
    c.colour.sat_bins = rd.integer(sc, "sat_bins", "settings.colour");
    c.colour.smoothing_sigma_bins = rd.number(sc, "smoothing_sigma_bins", "settings.colour");
    c.colour.min_pixels_per_class = rd.integer(sc, "min_pixels_per_class", "settings.colour");
    const ojson& st = rd.at(s, "texture", "settings.texture");
    c.texture.stride_px = rd.integer(st, "stride_px", "settings.texture");
    c.texture.class_fraction = rd.number(st, "class_fraction", "settings.texture");
    c.texture.min_labelled_fraction = rd.number(st, "min_labelled_fraction", "settings.texture");
    c.texture.min_patches_per_class = rd.integer(st, "min_patches_per_class", "settings.texture");
    c.texture.max_patches_per_class = rd.integer(st, "max_patches_per_class", "settings.texture");
    c.texture.cv_folds = rd.integer(st, "cv_folds", "settings.texture");
    c.texture.c_grid = rd.numbers(st, "c_grid", "settings.texture");
    c.texture.gamma_grid = rd.numbers(st, "gamma_grid", "settings.texture");
    c.texture.seed = static_cast<unsigned>(rd.integer(st, "seed", "settings.texture"));
    const ojson& sr = rd.at(s, "relaxation", "settings.relaxation");
    c.relaxation.max_iterations = rd.integer(sr, "max_iterations", "settings.relaxation");
    c.relaxation.tolerance = rd.number(sr, "tolerance", "settings.relaxation");
    c.relaxation.weight = rd.number(sr, "weight", "settings.relaxation");
    c.max_training_error = rd.number(s, "max_training_error", "settings");
    try {
        c.validate();
    } catch (const std::invalid_argument& e) {
        rd.fail("settings", e.what());
    }

    // Colour: the look-up table.
    const ojson& table = rd.at(rd.at(j, "colour", "colour"), "table", "colour.table");
    if (!table.is_array() || static_cast<int>(table.size()) != c.colour.hue_bins)
        rd.fail("colour.table",
                "must have hue_bins (" + std::to_string(c.colour.hue_bins) + ") rows");
    m.parts.colour_table.create(c.colour.hue_bins, c.colour.sat_bins, CV_32F);
    for (int r = 0; r < c.colour.hue_bins; ++r) {
        const std::string field = "colour.table[" + std::to_string(r) + "]";
        const std::vector<double> row = rd.numbers(table[static_cast<std::size_t>(r)], field);
        if (static_cast<int>(row.size()) != c.colour.sat_bins)
            rd.fail(field, "must have sat_bins (" + std::to_string(c.colour.sat_bins) + ") values");
        for (int k = 0; k < c.colour.sat_bins; ++k) {
            if (!(row[static_cast<std::size_t>(k)] >= 0 && row[static_cast<std::size_t>(k)] <= 1))
                rd.fail(field, "a probability outside [0, 1]");
            m.parts.colour_table.at<float>(r, k) =
                static_cast<float>(row[static_cast<std::size_t>(k)]);
        }
    }

    // Texture: grid, standardisation, SVM.
    const ojson& tx = rd.at(j, "texture", "texture");
    classify::TextureModelParts& t = m.parts.texture;
    const ojson& g = rd.at(tx, "grid", "texture.grid");
    t.grid.patch_px = rd.integer(g, "patch_px", "texture.grid");
    t.grid.stride_px = rd.integer(g, "stride_px", "texture.grid");
    t.grid.nx = rd.integer(g, "nx", "texture.grid");
    t.grid.ny = rd.integer(g, "ny", "texture.grid");
    t.grid.width = rd.integer(g, "width", "texture.grid");
    t.grid.height = rd.integer(g, "height", "texture.grid");
    if (t.grid.width != m.image_width || t.grid.height != m.image_height)
        rd.fail("texture.grid", "its image size differs from image_width x image_height");
    t.mean = to_floats(rd.numbers(tx, "mean", "texture"));
    t.scale = to_floats(rd.numbers(tx, "scale", "texture"));
    const ojson& svm = rd.at(tx, "svm", "texture.svm");
    t.c = rd.number(svm, "C", "texture.svm");
    t.gamma = rd.number(svm, "gamma", "texture.svm");
    t.rho = rd.number(svm, "rho", "texture.svm");
    t.prob_a = rd.number(svm, "prob_a", "texture.svm");
    t.prob_b = rd.number(svm, "prob_b", "texture.svm");
    const std::vector<double> labels = rd.numbers(svm, "labels", "texture.svm");
    const std::vector<double> class_sv = rd.numbers(svm, "class_sv", "texture.svm");
    if (labels.size() != 2) rd.fail("texture.svm.labels", "must have 2 entries");
    if (class_sv.size() != 2) rd.fail("texture.svm.class_sv", "must have 2 entries");
    for (int k = 0; k < 2; ++k) {
        t.labels[static_cast<std::size_t>(k)] =
            static_cast<int>(labels[static_cast<std::size_t>(k)]);
        t.class_sv[static_cast<std::size_t>(k)] =
            static_cast<int>(class_sv[static_cast<std::size_t>(k)]);
    }
    t.coef = rd.numbers(svm, "coef", "texture.svm");
    const ojson& svs = rd.at(svm, "support_vectors", "texture.svm.support_vectors");
    if (!svs.is_array()) rd.fail("texture.svm.support_vectors", "not an array");
    for (std::size_t i = 0; i < svs.size(); ++i)
        t.support_vectors.push_back(
            rd.numbers(svs[i], "texture.svm.support_vectors[" + std::to_string(i) + "]"));

    // Relaxation compatibilities.
    const ojson& rl = rd.at(j, "relaxation", "relaxation");
    const ojson& r = rd.at(rl, "r", "relaxation.r");
    if (!r.is_array() || r.size() != 8) rd.fail("relaxation.r", "must have 8 directions");
    for (std::size_t d = 0; d < 8; ++d) {
        if (!r[d].is_array() || r[d].size() != 2)
            rd.fail("relaxation.r[" + std::to_string(d) + "]", "must be 2 x 2");
        for (std::size_t a = 0; a < 2; ++a) {
            const std::string field =
                "relaxation.r[" + std::to_string(d) + "][" + std::to_string(a) + "]";
            const std::vector<double> row = rd.numbers(r[d][a], field);
            if (row.size() != 2) rd.fail(field, "must have 2 values");
            m.parts.compatibility.r[d][a] = {row[0], row[1]};
        }
    }
    const std::vector<double> prior = rd.numbers(rl, "prior", "relaxation");
    if (prior.size() != 2) rd.fail("relaxation.prior", "must have 2 values");
    m.parts.compatibility.prior = {prior[0], prior[1]};

    if (j.contains("training") && j["training"].is_object()) {
        const ojson& tr = j["training"];
        if (tr.contains("dataset") && tr["dataset"].is_string())
            m.training_dataset = tr["dataset"].get<std::string>();
        if (tr.contains("labels") && tr["labels"].is_string())
            m.labels = tr["labels"].get<std::string>();
        if (tr.contains("frame")) m.training_frame = rd.integer(tr, "frame", "training");
    }
    // The parts' consistency (sizes, labels, a patch grid that fits): the classifier's checks.
    try {
        classify::FusedClassifier check(m.config);
        check.restore(m.parts);
    } catch (const std::invalid_argument& e) {
        throw Error(file, 0, e.what());
    }
    return m;
}

}  // namespace monoscan::io
