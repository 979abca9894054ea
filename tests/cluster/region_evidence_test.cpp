#include "cluster/region_evidence.hpp"

#include <cstdint>
#include <map>
#include <stdexcept>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "cluster/terrain_lookup.hpp"

namespace monoscan::cluster {
namespace {

// A 16 x 32 image of 8-pixel cells, 2 rows x 4 columns. Cluster 0 holds the left and the right
// column, both off the ground: two regions of one id, the left one moves in the air stream (a
// bush), the right one does not (the hedge that looks like it). Cluster 1 holds the two middle
// columns, on the ground, except cell (1, 2), which stands off it and does not move (a rock's
// border cell in a lawn cluster).
struct TwoRegionFrame {
    cv::Mat labels = cv::Mat(2, 4, CV_32SC1, cv::Scalar(1));
    cv::Mat geometry = cv::Mat(16, 32, CV_8UC1, cv::Scalar(255));
    cv::Mat depth = cv::Mat(16, 32, CV_16UC1, cv::Scalar(1500));
    cv::Mat moving = cv::Mat(16, 32, CV_8UC1, cv::Scalar(0));
    TwoRegionFrame() {
        for (int r = 0; r < 2; ++r)
            labels.at<std::int32_t>(r, 0) = labels.at<std::int32_t>(r, 3) = 0;
        geometry(cv::Rect(0, 0, 8, 16)).setTo(0);
        geometry(cv::Rect(24, 0, 8, 16)).setTo(0);
        geometry(cv::Rect(16, 8, 8, 8)).setTo(0);
        moving(cv::Rect(0, 0, 8, 16)).setTo(255);
    }
};

LookupConfig test_lookup() {
    LookupConfig c;
    c.min_pixels = 16;
    c.min_tested = 16;
    return c;
}

TEST(RegionEvidence, TwoRegionsOfOneClusterAreDecidedApart) {
    const TwoRegionFrame f;
    const FrameRegions regions =
        find_regions(f.labels, 8, {}, f.geometry, f.depth, f.moving, test_lookup());
    ASSERT_EQ(regions.regions.size(), 3u);
    const auto region_at = [&](int r, int c) {
        return regions.regions.at(
            static_cast<std::size_t>(regions.cell_region.at<std::int32_t>(r, c)));
    };
    EXPECT_EQ(regions.cell_region.at<std::int32_t>(0, 0),
              regions.cell_region.at<std::int32_t>(1, 0));
    EXPECT_NE(regions.cell_region.at<std::int32_t>(0, 0),
              regions.cell_region.at<std::int32_t>(0, 3));
    EXPECT_EQ(regions.cell_region.at<std::int32_t>(0, 1), -1);  // on the ground: no candidate
    EXPECT_EQ(region_at(0, 0).cluster, 0);
    EXPECT_EQ(region_at(0, 0).cells, 2);
    EXPECT_EQ(region_at(0, 0).pixels.tested, 128);
    EXPECT_EQ(region_at(0, 0).pixels.moving, 128);
    EXPECT_EQ(region_at(0, 0).terrain, Terrain::kDrivable);
    EXPECT_EQ(region_at(0, 3).terrain, Terrain::kObstacle);
    EXPECT_EQ(region_at(1, 2).cluster, 1);
    EXPECT_EQ(region_at(1, 2).terrain, Terrain::kObstacle);

    // Pooled per cluster, half of cluster 0's tested pixels moved: one answer, drivable, for
    // the hedge too; cluster 1 is flat ground and drivable, the rock's cell with it.
    std::map<int, ClusterEvidence> evidence;
    add_evidence(evidence, f.labels, 8, {}, f.geometry, f.depth, f.moving, test_lookup());
    const ClusterLookup pooled = classify_clusters(evidence, test_lookup());
    EXPECT_EQ(pooled.at(0), Terrain::kDrivable);
    EXPECT_EQ(pooled.at(1), Terrain::kDrivable);

    // The frame's mask keeps each region's decision.
    cv::Mat mask = traversability_mask(f.labels, 8, {}, f.geometry.size(), f.geometry, pooled);
    EXPECT_EQ(mask.at<std::uint8_t>(4, 28), 255);
    apply_region_decisions(mask, regions, 8, {}, f.geometry);
    EXPECT_EQ(mask.at<std::uint8_t>(4, 4), 255);  // the bush
    EXPECT_EQ(mask.at<std::uint8_t>(12, 4), 255);
    EXPECT_EQ(mask.at<std::uint8_t>(4, 28), 0);     // the hedge
    EXPECT_EQ(mask.at<std::uint8_t>(12, 20), 0);    // the rock's cell
    EXPECT_EQ(mask.at<std::uint8_t>(12, 12), 255);  // the lawn
    // Only the pixels off the plane take a region's answer: a pixel of the hedge's cell on the
    // plane (the foot of the thing) keeps what the lookup and the geometry gave it.
    cv::Mat foot = f.geometry.clone();
    foot.at<std::uint8_t>(7, 28) = 255;
    cv::Mat mask2 = traversability_mask(f.labels, 8, {}, f.geometry.size(), foot, pooled);
    apply_region_decisions(mask2, regions, 8, {}, foot);
    EXPECT_EQ(mask2.at<std::uint8_t>(7, 28), 255);
    EXPECT_EQ(mask2.at<std::uint8_t>(6, 28), 0);

    // Votes: equal tested pixels on either side keep cluster 0 an obstacle (the safe side);
    // the flat cluster stays drivable whatever its candidate cells voted.
    std::map<int, RegionVotes> votes;
    add_region_votes(votes, regions);
    EXPECT_EQ(votes[0].drivable, 128);
    EXPECT_EQ(votes[0].obstacle, 128);
    EXPECT_EQ(votes[1].obstacle, 64);
    const ClusterLookup voted = classify_by_votes(evidence, votes, test_lookup());
    EXPECT_EQ(voted.at(0), Terrain::kObstacle);
    EXPECT_EQ(voted.at(1), Terrain::kDrivable);
    // A second frame in which only the bush is seen tips the vote.
    TwoRegionFrame bush_only;
    bush_only.geometry(cv::Rect(24, 0, 8, 16)).setTo(255);
    add_region_votes(votes, find_regions(bush_only.labels, 8, {}, bush_only.geometry,
                                         bush_only.depth, bush_only.moving, test_lookup()));
    EXPECT_EQ(classify_by_votes(evidence, votes, test_lookup()).at(0), Terrain::kDrivable);
}

TEST(RegionEvidence, UntestedRegionsAreUndecidedAndLeaveTheMask) {
    const TwoRegionFrame f;
    const cv::Mat far(16, 32, CV_16UC1, cv::Scalar(3500));  // beyond the 3 m reach
    for (const cv::Mat& moving : {f.moving, cv::Mat()}) {
        const FrameRegions regions = find_regions(
            f.labels, 8, {}, f.geometry, moving.empty() ? f.depth : far, moving, test_lookup());
        ASSERT_EQ(regions.regions.size(), 3u);
        for (const RegionEvidence& r : regions.regions) EXPECT_EQ(r.terrain, Terrain::kUnknown);
        cv::Mat mask(16, 32, CV_8UC1, cv::Scalar(128));
        apply_region_decisions(mask, regions, 8, {}, f.geometry);
        EXPECT_EQ(cv::countNonZero(mask != 128), 0);
        std::map<int, RegionVotes> votes;
        add_region_votes(votes, regions);
        EXPECT_TRUE(votes.empty());
    }
    // min_tested: one cell of 64 tested pixels is decided at 32, not at 65.
    RegionConfig strict;
    strict.min_tested = 65;
    TwoRegionFrame one;
    one.geometry(cv::Rect(0, 0, 8, 16)).setTo(255);
    one.geometry(cv::Rect(24, 0, 8, 16)).setTo(255);
    EXPECT_EQ(find_regions(one.labels, 8, {}, one.geometry, one.depth, one.moving, test_lookup())
                  .regions.at(0)
                  .terrain,
              Terrain::kObstacle);
    EXPECT_EQ(
        find_regions(one.labels, 8, {}, one.geometry, one.depth, one.moving, test_lookup(), strict)
            .regions.at(0)
            .terrain,
        Terrain::kUnknown);
}

// Beyond still_reach_mm (2 m) only movement decides: a still region there is undecided, a
// moving one drivable. A region only partly tested (its near corner) is not decided by it.
TEST(RegionEvidence, StillnessCountsOnlyNearAndTheTestMustCoverTheRegion) {
    const TwoRegionFrame f;
    const cv::Mat mid(16, 32, CV_16UC1, cv::Scalar(2500));  // within the 3 m reach, beyond 2 m
    const FrameRegions regions =
        find_regions(f.labels, 8, {}, f.geometry, mid, f.moving, test_lookup());
    const auto terrain_at = [&](int r, int c) {
        return regions.regions
            .at(static_cast<std::size_t>(regions.cell_region.at<std::int32_t>(r, c)))
            .terrain;
    };
    EXPECT_EQ(terrain_at(0, 0), Terrain::kDrivable);  // the bush moves
    EXPECT_EQ(terrain_at(0, 3), Terrain::kUnknown);   // the hedge: too far to call it still
    RegionConfig farther;
    farther.still_reach_mm = 3000;
    const FrameRegions decided =
        find_regions(f.labels, 8, {}, f.geometry, mid, f.moving, test_lookup(), farther);
    EXPECT_EQ(
        decided.regions.at(static_cast<std::size_t>(decided.cell_region.at<std::int32_t>(0, 3)))
            .terrain,
        Terrain::kObstacle);

    // The hedge's column: only its top 3 pixel rows are near (48 of 128 pixels tested, over 32
    // but under half); with the share lowered to 1/4 they decide it.
    cv::Mat corner = mid.clone();
    corner(cv::Rect(24, 0, 8, 6)).setTo(1500);
    const auto hedge = [&](const RegionConfig& config) {
        const FrameRegions r =
            find_regions(f.labels, 8, {}, f.geometry, corner, f.moving, test_lookup(), config);
        const RegionEvidence& e =
            r.regions.at(static_cast<std::size_t>(r.cell_region.at<std::int32_t>(0, 3)));
        EXPECT_EQ(e.near.tested, 48);
        return e.terrain;
    };
    EXPECT_EQ(hedge({}), Terrain::kUnknown);
    RegionConfig quarter;
    quarter.min_tested_share = 0.25;
    EXPECT_EQ(hedge(quarter), Terrain::kObstacle);
}

// Against a slow obvious reference: the regions are the 4-connected components of each id's
// candidate cells (cv::connectedComponents), and their pixels add up to the candidates' own.
TEST(RegionEvidence, RegionsAreTheConnectedComponentsOfEachIdsCandidates) {
    cv::RNG rng(7);
    const int rows = 12, cols = 15, px = 4;
    cv::Mat labels(rows, cols, CV_32SC1), geometry(rows * px, cols * px, CV_8UC1);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            labels.at<std::int32_t>(r, c) = rng.uniform(-1, 3);
            geometry(cv::Rect(c * px, r * px, px, px)).setTo(rng.uniform(0, 2) == 0 ? 0 : 255);
        }
    const cv::Mat depth(geometry.size(), CV_16UC1, cv::Scalar(1000));
    cv::Mat moving(geometry.size(), CV_8UC1);
    rng.fill(moving, cv::RNG::UNIFORM, 0, 2);
    moving *= 255;
    LookupConfig config = test_lookup();
    const FrameRegions regions = find_regions(labels, px, {}, geometry, depth, moving, config, {});
    std::size_t components = 0;
    for (int id = 0; id < 3; ++id) {
        cv::Mat member(rows, cols, CV_8UC1, cv::Scalar(0));
        for (int r = 0; r < rows; ++r)
            for (int c = 0; c < cols; ++c)
                member.at<std::uint8_t>(r, c) =
                    labels.at<std::int32_t>(r, c) == id &&
                            geometry.at<std::uint8_t>(r * px, c * px) == 0
                        ? 255
                        : 0;
        cv::Mat component;
        components += static_cast<std::size_t>(cv::connectedComponents(member, component, 4)) - 1;
        for (int r = 0; r < rows; ++r)
            for (int c = 0; c < cols; ++c)
                for (int r2 = 0; r2 < rows; ++r2)
                    for (int c2 = 0; c2 < cols; ++c2) {
                        if (!member.at<std::uint8_t>(r, c) || !member.at<std::uint8_t>(r2, c2))
                            continue;
                        EXPECT_EQ(component.at<int>(r, c) == component.at<int>(r2, c2),
                                  regions.cell_region.at<std::int32_t>(r, c) ==
                                      regions.cell_region.at<std::int32_t>(r2, c2));
                    }
    }
    ASSERT_EQ(regions.regions.size(), components);
    long long tested = 0, moved = 0, candidates = 0;
    for (const RegionEvidence& region : regions.regions) {
        tested += region.pixels.tested;
        moved += region.pixels.moving;
        candidates += region.cells;
    }
    long long expected_moved = 0;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            if (regions.cell_region.at<std::int32_t>(r, c) < 0) continue;
            expected_moved += cv::countNonZero(moving(cv::Rect(c * px, r * px, px, px)));
        }
    EXPECT_EQ(tested, candidates * px * px);
    EXPECT_EQ(moved, expected_moved);
    EXPECT_GT(candidates, 20);
}

TEST(RegionEvidence, BadInputIsRefused) {
    const TwoRegionFrame f;
    EXPECT_THROW((void)find_regions(cv::Mat(2, 4, CV_8UC1), 8, {}, f.geometry, f.depth, f.moving),
                 std::invalid_argument);
    EXPECT_THROW((void)find_regions(cv::Mat(3, 4, CV_32SC1, cv::Scalar(0)), 8, {}, f.geometry,
                                    f.depth, f.moving),
                 std::invalid_argument);
    RegionConfig bad;
    bad.min_tested = 0;
    EXPECT_THROW(bad.validate(), std::invalid_argument);
    const FrameRegions regions = find_regions(f.labels, 8, {}, f.geometry, f.depth, f.moving);
    cv::Mat small_mask(8, 8, CV_8UC1, cv::Scalar(128));
    EXPECT_THROW(apply_region_decisions(small_mask, regions, 8, {}, cv::Mat(8, 8, CV_8UC1)),
                 std::invalid_argument);
    cv::Mat mask(16, 32, CV_8UC1, cv::Scalar(128));
    EXPECT_THROW(apply_region_decisions(mask, regions, 8, {}, cv::Mat(8, 8, CV_8UC1)),
                 std::invalid_argument);
    EXPECT_EQ(fan_evidence_from_name("frame"), FanEvidence::kFrame);
    EXPECT_FALSE(fan_evidence_from_name("pixels").has_value());
}

}  // namespace
}  // namespace monoscan::cluster
