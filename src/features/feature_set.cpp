#include "features/feature_set.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace monoscan::features {

namespace {

constexpr std::array<std::string_view, kAllFeatureCount> kNames = {
    "red_mean",        "red_var",
    "green_mean",      "green_var",
    "blue_mean",       "blue_var",
    "hue_mean",        "hue_var",
    "saturation_mean", "saturation_var",
    "value_mean",      "value_var",
    "laws_l3l3_var",   "laws_l3l3_kurtosis",
    "laws_l3e3_var",   "laws_l3e3_kurtosis",
    "laws_l3s3_var",   "laws_l3s3_kurtosis",
    "laws_e3l3_var",   "laws_e3l3_kurtosis",
    "laws_e3e3_var",   "laws_e3e3_kurtosis",
    "laws_e3s3_var",   "laws_e3s3_kurtosis",
    "laws_s3l3_var",   "laws_s3l3_kurtosis",
    "laws_s3e3_var",   "laws_s3e3_kurtosis",
    "laws_s3s3_var",   "laws_s3s3_kurtosis",
    "hs_hist_red",     "hs_hist_yellow",
    "hs_hist_green",   "hs_hist_cyan",
    "hs_hist_blue",    "hs_hist_magenta",
    "hs_hist_grey",
};
constexpr std::string_view kHsHistGroup = "hs_hist";

std::string trim(const std::string& s) {
    const auto first = s.find_first_not_of(" \t");
    if (first == std::string::npos) return {};
    const auto last = s.find_last_not_of(" \t");
    return s.substr(first, last - first + 1);
}

}  // namespace

const std::array<Feature, kFeatureCount>& all_features() {
    static const std::array<Feature, kFeatureCount> all = [] {
        std::array<Feature, kFeatureCount> a{};
        for (int i = 0; i < kFeatureCount; ++i) a[i] = static_cast<Feature>(i);
        return a;
    }();
    return all;
}

const std::array<Feature, kHsHistogramBins>& hs_histogram_features() {
    static const std::array<Feature, kHsHistogramBins> bins = [] {
        std::array<Feature, kHsHistogramBins> a{};
        for (int i = 0; i < kHsHistogramBins; ++i) a[i] = static_cast<Feature>(kFeatureCount + i);
        return a;
    }();
    return bins;
}

std::string_view feature_name(Feature f) { return kNames.at(static_cast<std::size_t>(f)); }

Feature parse_feature(std::string_view name) {
    for (int i = 0; i < kAllFeatureCount; ++i) {
        if (kNames[i] == name) return static_cast<Feature>(i);
    }
    std::string valid;
    for (const auto n : kNames) {
        if (!valid.empty()) valid += ", ";
        valid += n;
    }
    throw std::invalid_argument("unknown feature '" + std::string(name) + "' (valid: " + valid +
                                ", or " + std::string(kHsHistGroup) + " for the hs_hist_ bins)");
}

FeatureInfo feature_info(Feature f) {
    const int i = static_cast<int>(f);
    FeatureInfo info;
    if (i >= kFeatureCount) {
        info.channel = Channel::H;  // read from the HSV frame
        info.hs_bin = i - kFeatureCount;
        info.moment = 1;
    } else if (i < 12) {
        info.channel = static_cast<Channel>(i / 2);
        info.moment = (i % 2 == 0) ? 1 : 2;
    } else {
        info.is_laws = true;
        info.laws = static_cast<LawsFilter>((i - 12) / 2);
        info.moment = ((i - 12) % 2 == 0) ? 2 : 4;
    }
    return info;
}

FeatureSet FeatureSet::paper_default() {
    // PixelLaser 2.2: red and green means and variances, variance and kurtosis of Laws filter 6.
    return FeatureSet{{Feature::RMean, Feature::RVar, Feature::GMean, Feature::GVar,
                       Feature::E3S3Var, Feature::E3S3Kurt}};
}

FeatureSet FeatureSet::all() {
    const auto& a = all_features();
    return FeatureSet{std::vector<Feature>(a.begin(), a.end())};
}

std::string FeatureSet::to_string() const {
    std::string s;
    for (const Feature f : features) {
        if (!s.empty()) s += ',';
        s += feature_name(f);
    }
    return s;
}

FeatureSet FeatureSet::parse(const std::string& text) {
    if (trim(text) == "paper") return paper_default();
    FeatureSet set;
    std::size_t start = 0;
    while (start <= text.size()) {
        const auto comma = text.find(',', start);
        const std::string item = trim(
            text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        if (item.empty()) throw std::invalid_argument("empty feature name in '" + text + "'");
        if (item == "paper" && start == 0) {
            set.features = paper_default().features;
        } else if (item == kHsHistGroup) {
            const auto& bins = hs_histogram_features();
            set.features.insert(set.features.end(), bins.begin(), bins.end());
        } else {
            set.features.push_back(parse_feature(item));
        }
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    set.validate();
    return set;
}

void FeatureSet::validate() const {
    if (features.empty()) throw std::invalid_argument("features: the feature set is empty");
    for (std::size_t i = 0; i < features.size(); ++i) {
        for (std::size_t j = i + 1; j < features.size(); ++j) {
            if (features[i] == features[j]) {
                throw std::invalid_argument("features: '" + std::string(feature_name(features[i])) +
                                            "' appears twice");
            }
        }
    }
    if (hsv_smoothing != 1 && hsv_smoothing != 3 && hsv_smoothing != 5) {
        throw std::invalid_argument("features.hsv_smoothing must be 1, 3 or 5, got " +
                                    std::to_string(hsv_smoothing));
    }
}

}  // namespace monoscan::features
