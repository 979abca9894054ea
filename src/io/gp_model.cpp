#include "io/gp_model.hpp"

#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "io/atomic_file.hpp"

namespace monoscan::io {

namespace {

using nlohmann::json;

json to_json(const Eigen::MatrixXd& m) {
    json rows = json::array();
    for (Eigen::Index r = 0; r < m.rows(); ++r) {
        std::vector<double> row(static_cast<std::size_t>(m.cols()));
        for (Eigen::Index c = 0; c < m.cols(); ++c) row[static_cast<std::size_t>(c)] = m(r, c);
        rows.push_back(row);
    }
    return rows;
}
json to_json(const Eigen::VectorXd& v) {
    return std::vector<double>(v.data(), v.data() + v.size());
}
Eigen::MatrixXd matrix(const json& j) {
    const auto rows = static_cast<Eigen::Index>(j.size());
    const auto cols = rows > 0 ? static_cast<Eigen::Index>(j[0].size()) : 0;
    Eigen::MatrixXd m(rows, cols);
    for (Eigen::Index r = 0; r < rows; ++r) {
        const json& row = j[static_cast<std::size_t>(r)];
        if (static_cast<Eigen::Index>(row.size()) != cols)
            throw std::invalid_argument("matrix rows differ in length");
        for (Eigen::Index c = 0; c < cols; ++c)
            m(r, c) = row[static_cast<std::size_t>(c)].get<double>();
    }
    return m;
}
Eigen::VectorXd vector(const json& j) {
    const std::vector<double> v = j.get<std::vector<double>>();
    return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

}  // namespace

void write_gp_model(const std::filesystem::path& path, const scan::GpRangeModel& m) {
    json j;
    j["format"] = "monoscan-gp-range";
    j["version"] = 1;
    j["image_kind"] = scan::to_string(m.image_kind);
    j["image_width"] = m.image_width;
    j["image_height"] = m.image_height;
    j["features"] = scan::to_string(m.features);
    j["edges"] = {{"laws5_threshold", m.edges.laws5_threshold},
                  {"canny_high", m.edges.canny_high},
                  {"canny_low_ratio", m.edges.canny_low_ratio},
                  {"lightmap_downsample", m.edges.lmd.lightmap_downsample},
                  {"skip_rows", m.edges.skip_rows},
                  {"lightmap_sigma_px", m.edges.lmd.lightmap_sigma_px},
                  {"lightmap_strength", m.edges.lmd.lightmap_strength},
                  {"lightmap_max_factor", m.edges.lmd.lightmap_max_factor}};
    if (m.pca)
        j["pca"] = {{"row_step", m.pca_row_step},
                    {"mean", to_json(m.pca->mean())},
                    {"basis", to_json(m.pca->basis())},
                    {"eigenvalues", to_json(m.pca->eigenvalues())}};
    if (m.parametric.ok)
        j["parametric"] = {{"m", m.parametric.m},
                           {"horizon_row", m.parametric.horizon_row},
                           {"b", m.parametric.b},
                           {"rms_m", m.parametric.rms_m}};
    if (m.gp) {
        const auto& p = m.gp->parts();
        j["gp"] = {{"scaler_mean", to_json(p.scaler.mean)},
                   {"scaler_inv_std", to_json(p.scaler.inv_std)},
                   {"log_sf", p.hyper.log_sf},
                   {"log_l", p.hyper.log_l},
                   {"log_sn", p.hyper.log_sn},
                   {"y_mean", p.y_mean},
                   {"inducing", to_json(p.Zs)},
                   {"w", to_json(p.w)},
                   {"V", to_json(p.V)}};
    }
    j["gbp"] = m.gbp;
    j["smoothing_length_rad"] = m.smoothing.length_rad;
    j["range_min_m"] = m.range_min_m;
    j["range_max_m"] = m.range_max_m;
    j["training_columns"] = m.training_columns;
    j["nlml"] = m.nlml;
    write_file_atomic(path, j.dump() + "\n");
}

scan::GpRangeModel read_gp_model(const std::filesystem::path& path) {
    std::ifstream in(path);
    if (!in) throw Error(path.string(), 0, "cannot open the model file");
    std::stringstream buffer;
    buffer << in.rdbuf();
    try {
        const json j = json::parse(buffer.str());
        if (j.value("format", "") != "monoscan-gp-range")
            throw std::invalid_argument("not a GP range model (format is not monoscan-gp-range)");
        if (j.at("version").get<int>() != 1) throw std::invalid_argument("unknown version");
        scan::GpRangeModel m;
        const std::string kind = j.at("image_kind").get<std::string>();
        if (kind != "panorama" && kind != "perspective")
            throw std::invalid_argument("image_kind must be panorama or perspective");
        m.image_kind = kind == "panorama" ? scan::ColumnImageKind::Panorama
                                          : scan::ColumnImageKind::Perspective;
        m.image_width = j.at("image_width").get<int>();
        m.image_height = j.at("image_height").get<int>();
        const auto features =
            scan::column_feature_kind_from_string(j.at("features").get<std::string>());
        if (!features) throw std::invalid_argument("unknown features");
        m.features = *features;
        const json& e = j.at("edges");
        m.edges.laws5_threshold = e.at("laws5_threshold").get<std::array<double, 2>>();
        m.edges.canny_high = e.at("canny_high").get<std::array<double, 2>>();
        m.edges.canny_low_ratio = e.at("canny_low_ratio").get<std::array<double, 2>>();
        m.edges.lmd.lightmap_downsample = e.at("lightmap_downsample").get<int>();
        m.edges.skip_rows = e.at("skip_rows").get<int>();
        m.edges.lmd.lightmap_sigma_px = e.at("lightmap_sigma_px").get<double>();
        m.edges.lmd.lightmap_strength = e.at("lightmap_strength").get<double>();
        m.edges.lmd.lightmap_max_factor = e.at("lightmap_max_factor").get<double>();
        m.edges.validate();
        if (j.contains("pca")) {
            const json& p = j["pca"];
            m.pca_row_step = p.at("row_step").get<int>();
            m.pca = features::ColumnPca(vector(p.at("mean")), matrix(p.at("basis")),
                                        vector(p.at("eigenvalues")));
        }
        if (j.contains("parametric")) {
            const json& p = j["parametric"];
            m.parametric.ok = true;
            m.parametric.m = p.at("m").get<double>();
            m.parametric.horizon_row = p.at("horizon_row").get<double>();
            m.parametric.b = p.at("b").get<double>();
            m.parametric.rms_m = p.at("rms_m").get<double>();
        }
        if (j.contains("gp")) {
            const json& g = j["gp"];
            classify::SparseGp::Parts parts;
            parts.scaler.mean = vector(g.at("scaler_mean"));
            parts.scaler.inv_std = vector(g.at("scaler_inv_std"));
            parts.hyper = {g.at("log_sf").get<double>(), g.at("log_l").get<double>(),
                           g.at("log_sn").get<double>()};
            parts.y_mean = g.at("y_mean").get<double>();
            parts.Zs = matrix(g.at("inducing"));
            parts.w = vector(g.at("w"));
            parts.V = matrix(g.at("V"));
            m.gp = classify::SparseGp(std::move(parts));
        }
        if (m.features == scan::ColumnFeatureKind::Pca && !m.pca)
            throw std::invalid_argument("a PCA-GP model without its pca block");
        if ((m.features == scan::ColumnFeatureKind::Pca ||
             m.features == scan::ColumnFeatureKind::Edges) != m.gp.has_value())
            throw std::invalid_argument("the gp block does not match the features");
        if (!m.gp && !m.parametric.ok)
            throw std::invalid_argument("a single-feature model without its parametric block");
        m.gbp = j.at("gbp").get<bool>();
        m.smoothing.length_rad = j.at("smoothing_length_rad").get<double>();
        m.smoothing.full_circle = m.image_kind == scan::ColumnImageKind::Panorama;
        m.smoothing.validate();
        m.range_min_m = j.at("range_min_m").get<double>();
        m.range_max_m = j.at("range_max_m").get<double>();
        m.training_columns = j.value("training_columns", 0);
        m.nlml = j.value("nlml", 0.0);
        if (m.image_width < 1 || m.image_height < 1 || !(m.range_max_m > m.range_min_m))
            throw std::invalid_argument("bad image size or range limits");
        return m;
    } catch (const json::exception& ex) {
        throw Error(path.string(), 0, std::string("bad GP model: ") + ex.what());
    } catch (const std::invalid_argument& ex) {
        throw Error(path.string(), 0, std::string("bad GP model: ") + ex.what());
    }
}

}  // namespace monoscan::io
