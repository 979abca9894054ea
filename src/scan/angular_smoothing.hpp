#pragma once
// Angular smoothing of a predicted range scan (Plagemann et al. V-A, configurations C6 and
// C8): the paper applies its Gaussian beam process [15] as a post-processing step, "a Gaussian
// process prior on the range function" over bearing, which models the angular dependencies
// between beams. Here: a GP over bearing with a squared-exponential kernel on the chord
// distance between bearings (periodic over a full circle), whose observations are the
// per-beam predictions with their own predictive variances as heteroscedastic noise; the
// smoothed range is the posterior mean. The paper gives neither the kernel nor its parameters
// for this step; the length scale is a config value chosen by measurement (docs/gp.md).

#include <vector>

namespace monoscan::scan {

struct AngularSmoothingConfig {
    double length_rad = 0.05;  ///< kernel length scale over bearing
    bool full_circle = true;   ///< bearings wrap (panorama); false for a perspective scan
    void validate() const;     ///< throws std::invalid_argument naming the field
};

/// Smooths `mean` in place (one value per beam at bearings `angle_rad`, variances `variance`,
/// all finite, variance > 0). The prior mean is the scan's mean, the prior variance the
/// scan's variance of the means. The per-beam variances are returned unchanged: the
/// posterior's would treat the beams' errors as independent, which they are not.
void smooth_scan(std::vector<double>& mean, const std::vector<double>& variance,
                 const std::vector<double>& angle_rad, const AngularSmoothingConfig& cfg);

}  // namespace monoscan::scan
