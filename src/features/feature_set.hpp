#pragma once
// The patch features of PixelLaser 2.2: per 20x20 patch, the mean and variance of each colour
// channel in RGB and HSV, and the variance and kurtosis of the responses of the nine 3x3 Laws
// texture filters. A FeatureSet is an ordered list of them: the order is the order of the
// values in a feature vector, and the text names are stable (model files and the command line
// use them).

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace monoscan::features {

/// Colour channels. R, G, B are the 8-bit values (0..255); H, S, V are OpenCV's 8-bit HSV
/// (H in 0..179 is half the hue angle, S and V 0..255) of the frame after a small binomial
/// smoothing (FeatureSet::hsv_smoothing). Hue is circular; the paper treats it as a plain
/// number, and so do we.
enum class Channel { R, G, B, H, S, V };

/// The nine 3x3 Laws masks are the outer products a^T b of L3 = [1 2 1] (level), E3 = [-1 0 1]
/// (edge) and S3 = [-1 2 -1] (spot); the first name is the vertical factor, the second the
/// horizontal one (L3E3 = L3^T E3 responds to vertical edges). They are numbered 1..9 in
/// row-major order of (L3, E3, S3) x (L3, E3, S3), the order in which Laws' 3x3 masks are
/// usually listed: 1 L3L3, 2 L3E3, 3 L3S3, 4 E3L3, 5 E3E3, 6 E3S3, 7 S3L3, 8 S3E3, 9 S3S3. So the
/// paper's "sixth filter" is E3S3 (the paper does not list its numbering; this is the
/// conventional one). Filters run on the 8-bit grey image (cv::COLOR_BGR2GRAY).
enum class LawsFilter { L3L3, L3E3, L3S3, E3L3, E3E3, E3S3, S3L3, S3E3, S3S3 };

/// Every feature PixelLaser 2.2 studies. Colour features: mean and variance of a channel over
/// the patch; texture features: variance and kurtosis (fourth central moment / variance^2, not
/// excess; 0 for a patch with zero variance) of one Laws filter's response over the patch.
enum class Feature {
    RMean,
    RVar,
    GMean,
    GVar,
    BMean,
    BVar,
    HMean,
    HVar,
    SMean,
    SVar,
    VMean,
    VVar,
    L3L3Var,
    L3L3Kurt,
    L3E3Var,
    L3E3Kurt,
    L3S3Var,
    L3S3Kurt,
    E3L3Var,
    E3L3Kurt,
    E3E3Var,
    E3E3Kurt,
    E3S3Var,
    E3S3Kurt,
    S3L3Var,
    S3L3Kurt,
    S3E3Var,
    S3E3Kurt,
    S3S3Var,
    S3S3Kurt,
    // Beyond PixelLaser: the hue-saturation histogram of the patch (Maier et al. IV-B.2), one
    // feature per bin, the share of the patch's pixels in it (the bins sum to 1). Six hue bins
    // centred on red, yellow, green, cyan, blue and magenta, each pixel's weight its saturation
    // S / 255 split linearly between the two nearest hue centres, and one grey bin of weight
    // 1 - S / 255 (see patch_features.cpp). Not in FeatureSet::all(): the study chooses among
    // them only when asked (StudyPool).
    HsRed,
    HsYellow,
    HsGreen,
    HsCyan,
    HsBlue,
    HsMagenta,
    HsGrey,
};
/// PixelLaser 2.2's features (the first kFeatureCount of the enum).
inline constexpr int kFeatureCount = 30;
/// The hue-saturation histogram's bins, after them.
inline constexpr int kHsHistogramBins = 7;
inline constexpr int kHsHueBins = 6;  ///< the chromatic bins; the last bin is grey
inline constexpr int kAllFeatureCount = kFeatureCount + kHsHistogramBins;

/// PixelLaser 2.2's features in enum order (the feature study's pool).
const std::array<Feature, kFeatureCount>& all_features();
/// The hue-saturation histogram's bins in enum order (HsRed .. HsGrey); `hs_hist` on the
/// command line.
const std::array<Feature, kHsHistogramBins>& hs_histogram_features();
/// Stable text name, e.g. "red_mean", "laws_e3s3_kurtosis".
std::string_view feature_name(Feature f);
/// Inverse of feature_name; throws std::invalid_argument listing the valid names when unknown.
Feature parse_feature(std::string_view name);

/// What a feature measures, for the extractor.
struct FeatureInfo {
    bool is_laws = false;
    Channel channel = Channel::R;        ///< when !is_laws
    LawsFilter laws = LawsFilter::L3L3;  ///< when is_laws
    int moment = 1;                      ///< 1 mean, 2 variance, 4 kurtosis
    int hs_bin = -1;  ///< >= 0: a hue-saturation histogram bin (0..5 hue, 6 grey), moment 1
};
FeatureInfo feature_info(Feature f);

struct FeatureSet {
    std::vector<Feature> features;  ///< order = order of values in a feature vector
    /// Side of the binomial kernel ([1 2 1] for 3, [1 4 6 4 1] for 5, squared; reflect-101 at
    /// the image border) that smooths the frame before its HSV conversion: 1 (none, as the
    /// paper), 3 or 5. Hue and saturation are nonlinear in R, G and B, so pixel noise does not
    /// average out of their patch means: it raises the mean saturation of a grey surface and
    /// scatters its hue, the more the darker the pixels (vignetted corners, a floor after the
    /// auto-exposure darkened the frame). Smoothing first takes most of the noise out (5 cuts
    /// its standard deviation by 3.7) at the cost of blurring texture finer than ~2 pixels in
    /// the HSV variances. RGB and the Laws filters never see the smoothing.
    int hsv_smoothing = 5;

    /// PixelLaser 2.2: red and green means and variances, variance and kurtosis of Laws filter 6
    /// (E3S3): [red_mean, red_var, green_mean, green_var, laws_e3s3_var, laws_e3s3_kurtosis].
    static FeatureSet paper_default();
    /// Every feature in enum order (for the feature study).
    static FeatureSet all();
    /// Comma-separated names, e.g. "red_mean,red_var,...".
    std::string to_string() const;
    /// Parses to_string()'s format (spaces around names allowed), the word "paper" (the
    /// default set) in place of the list or as its first item, and the word "hs_hist" for the
    /// seven histogram bins (e.g. "paper,hs_hist"). Throws std::invalid_argument on an unknown
    /// name, a duplicate or an empty list.
    static FeatureSet parse(const std::string& text);

    int dims() const { return static_cast<int>(features.size()); }
    /// Throws std::invalid_argument when empty, when a feature repeats or when hsv_smoothing
    /// is not 1, 3 or 5.
    void validate() const;
    bool operator==(const FeatureSet&) const = default;
};

}  // namespace monoscan::features
