#include "cluster/cluster_metrics.hpp"

#include <cstdint>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

namespace monoscan::cluster {
namespace {

TEST(ClusterMetrics, EqualPartitionsUnderOtherNamesScoreOne) {
    const std::vector<int> clusters{7, 7, 3, 3, 9, 9};
    const std::vector<int> classes{0, 0, 1, 1, 2, 2};
    const ClusterScores s = score_clusters(clusters, classes);
    EXPECT_DOUBLE_EQ(s.purity, 1.0);
    EXPECT_NEAR(s.nmi, 1.0, 1e-12);
    EXPECT_EQ(s.clusters, 3);
    EXPECT_EQ(s.classes, 3);
}

TEST(ClusterMetrics, OneClusterOverTwoEqualClassesHasHalfPurityAndNoInformation) {
    const ClusterScores s =
        score_clusters(std::vector<int>{1, 1, 1, 1}, std::vector<int>{0, 0, 5, 5});
    EXPECT_DOUBLE_EQ(s.purity, 0.5);
    EXPECT_NEAR(s.nmi, 0.0, 1e-12);
}

TEST(ClusterMetrics, OversegmentationIsPureButLosesInformation) {
    // Every cell its own cluster: purity 1, NMI = H(classes) / ((log 4 + H(classes)) / 2).
    const ClusterScores s =
        score_clusters(std::vector<int>{0, 1, 2, 3}, std::vector<int>{0, 0, 1, 1});
    EXPECT_DOUBLE_EQ(s.purity, 1.0);
    EXPECT_NEAR(s.nmi, std::log(2.0) / (0.5 * (std::log(4.0) + std::log(2.0))), 1e-12);
}

TEST(ClusterMetrics, NegativeEntriesAreLeftOutAndLengthsMustMatch) {
    const ClusterScores s = score_clusters(std::vector<int>{0, -1, 1}, std::vector<int>{0, 1, -1});
    EXPECT_EQ(s.cells, 1);
    EXPECT_THROW((void)score_clusters(std::vector<int>{0}, std::vector<int>{0, 1}),
                 std::invalid_argument);
}

TEST(ClusterMetrics, IdAgreementCountsEqualCells) {
    cv::Mat a(2, 2, CV_32SC1, cv::Scalar(1)), b = a.clone();
    b.at<std::int32_t>(0, 0) = 2;
    EXPECT_DOUBLE_EQ(id_agreement(a, b), 0.75);
    EXPECT_THROW((void)id_agreement(a, cv::Mat(3, 2, CV_32SC1)), std::invalid_argument);
}

TEST(ClusterMetrics, CellMajorityTakesTheCommonestValueInsideTheCrop) {
    cv::Mat m(6, 8, CV_8UC1, cv::Scalar(0));
    m(cv::Rect(2, 2, 4, 4)).setTo(3);
    m.at<std::uint8_t>(2, 2) = 5;
    const cv::Mat cells = cell_majority(m, 2, cv::Rect(2, 2, 6, 4), 0);
    ASSERT_EQ(cells.size(), cv::Size(3, 2));
    EXPECT_EQ(cells.at<std::int32_t>(0, 0), 3);   // three 3s beat one 5
    EXPECT_EQ(cells.at<std::int32_t>(0, 2), -1);  // only the ignored value
}

}  // namespace
}  // namespace monoscan::cluster
