#include "cluster/terrain_lookup.hpp"

#include <cstdint>
#include <map>
#include <stdexcept>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

namespace monoscan::cluster {
namespace {

// A 16 x 24 image of 8-pixel cells: cluster 0 (left column of cells) is ground, cluster 1
// (middle) stands off the ground and moves, cluster 2 (right) stands off the ground and does not.
struct Scene {
    cv::Mat labels = cv::Mat(2, 3, CV_32SC1);
    cv::Mat geometry = cv::Mat(16, 24, CV_8UC1, cv::Scalar(0));
    cv::Mat depth = cv::Mat(16, 24, CV_16UC1, cv::Scalar(1500));
    cv::Mat moving = cv::Mat(16, 24, CV_8UC1, cv::Scalar(0));
    Scene() {
        for (int r = 0; r < 2; ++r)
            for (int c = 0; c < 3; ++c) labels.at<std::int32_t>(r, c) = c;
        geometry(cv::Rect(0, 0, 8, 16)).setTo(255);
        moving(cv::Rect(8, 0, 8, 16)).setTo(255);
    }
};

LookupConfig small() {
    LookupConfig c;
    c.min_pixels = 16;
    c.min_tested = 16;
    return c;
}

TEST(TerrainLookup, GroundIsDrivableMovingCandidatesTooAndRigidOnesAreObstacles) {
    const Scene s;
    std::map<int, ClusterEvidence> evidence;
    add_evidence(evidence, s.labels, 8, {}, s.geometry, s.depth, s.moving, small());
    EXPECT_EQ(evidence[1].tested, 128);
    EXPECT_EQ(evidence[1].moving, 128);
    const ClusterLookup lookup = classify_clusters(evidence, small());
    EXPECT_EQ(lookup.at(0), Terrain::kDrivable);
    EXPECT_EQ(lookup.at(1), Terrain::kDrivable);
    EXPECT_EQ(lookup.at(2), Terrain::kObstacle);
    EXPECT_EQ(lookup.at(42), Terrain::kUnknown);

    const cv::Mat mask =
        traversability_mask(s.labels, 8, {}, s.geometry.size(), s.geometry, lookup);
    EXPECT_EQ(mask.at<std::uint8_t>(4, 4), 255);
    EXPECT_EQ(mask.at<std::uint8_t>(4, 12), 255);
    EXPECT_EQ(mask.at<std::uint8_t>(4, 20), 0);
    // An obstacle cluster's pixels on the ground plane (a rock's foot) stay obstacles; an
    // unknown cluster's ground pixels are drivable.
    cv::Mat ground_everywhere(16, 24, CV_8UC1, cv::Scalar(255));
    EXPECT_EQ(traversability_mask(s.labels, 8, {}, s.geometry.size(), ground_everywhere, lookup)
                  .at<std::uint8_t>(4, 20),
              0);
    EXPECT_EQ(traversability_mask(s.labels, 8, {}, s.geometry.size(), ground_everywhere, {})
                  .at<std::uint8_t>(4, 20),
              255);
    EXPECT_EQ(traversability_mask(s.labels, 8, {}, s.geometry.size(), s.geometry, {})
                  .at<std::uint8_t>(4, 20),
              128);
}

TEST(TerrainLookup, WithoutAFanTestOrOutOfReachCandidatesStayUnknown) {
    const Scene s;
    std::map<int, ClusterEvidence> no_fan;
    add_evidence(no_fan, s.labels, 8, {}, s.geometry, s.depth, cv::Mat(), small());
    EXPECT_EQ(classify_clusters(no_fan, small()).at(2), Terrain::kUnknown);
    EXPECT_EQ(classify_clusters(no_fan, small()).at(0), Terrain::kDrivable);
    std::map<int, ClusterEvidence> far;
    const cv::Mat far_depth(16, 24, CV_16UC1, cv::Scalar(3500));
    add_evidence(far, s.labels, 8, {}, s.geometry, far_depth, s.moving, small());
    EXPECT_EQ(classify_clusters(far, small()).at(1), Terrain::kUnknown);
}

TEST(TerrainLookup, CellsMustFitTheImage) {
    const Scene s;
    std::map<int, ClusterEvidence> e;
    EXPECT_THROW(
        add_evidence(e, s.labels, 8, cv::Rect(4, 0, 24, 16), s.geometry, s.depth, s.moving),
        std::invalid_argument);
    EXPECT_THROW((void)traversability_mask(s.labels, 16, {}, s.geometry.size(), s.geometry, {}),
                 std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::cluster
