// The superpixel vote (segment/superpixel_vote.hpp): against a slow per-pixel reference, by
// properties (a column that disagrees with its region's majority follows it; regions with too
// few columns change nothing; the vote is idempotent), and with SLICO on a two-surface frame.
#include "segment/superpixel_vote.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

namespace monoscan::segment {
namespace {

constexpr float kNone = std::numeric_limits<float>::quiet_NaN();

Boundary every_column(int width, const std::vector<float>& rows) {
    Boundary b;
    for (int x = 0; x < width; ++x) b.columns.push_back(x);
    b.rows = rows;
    b.raw_rows = rows;
    b.edge_rows = rows;
    return b;
}

// Two regions split at row `split`: floor below (label 0), obstacle from it up (label 1).
cv::Mat two_regions(int width, int height, int split) {
    cv::Mat labels(height, width, CV_32SC1, cv::Scalar(0));
    labels.rowRange(0, split).setTo(1);
    return labels;
}

// The obvious reference: every pixel of every region is visited once per pixel of the frame to
// count its votes (quadratic), then each column is walked from the bottom.
std::vector<float> reference_vote(const cv::Mat& labels, int top, const SuperpixelVoteConfig& c,
                                  const Boundary& b) {
    std::vector<float> out(b.size(), kNone);
    auto floor_of = [](int y, float row) { return std::isnan(row) || static_cast<float>(y) > row; };
    for (std::size_t i = 0; i < b.size(); ++i) {
        const int x = b.columns[i];
        for (int y = labels.rows - 1; y >= top; --y) {
            const int l = labels.at<int>(y, x);
            double pixels = 0, floor = 0;
            std::vector<bool> seen(b.size(), false);
            int columns = 0;
            for (std::size_t j = 0; j < b.size(); ++j)
                for (int yy = top; yy < labels.rows; ++yy)
                    if (labels.at<int>(yy, b.columns[j]) == l) {
                        ++pixels;
                        if (floor_of(yy, b.rows[j])) ++floor;
                        if (!seen[j]) ++columns;
                        seen[j] = true;
                    }
            const bool votes = columns >= c.min_columns && (floor >= c.agreement * pixels ||
                                                            floor <= (1 - c.agreement) * pixels);
            const bool here = votes ? floor >= c.agreement * pixels : floor_of(y, b.rows[i]);
            if (!here) {
                out[i] = static_cast<float>(y);
                break;
            }
        }
    }
    return out;
}

SuperpixelVoteConfig on(int min_columns = 3) {
    SuperpixelVoteConfig c;
    c.region_size_px = 20;
    c.min_columns = min_columns;
    return c;
}

TEST(SuperpixelVote, ColumnsThatDisagreeWithTheirRegionFollowItsBorder) {
    const cv::Mat labels = two_regions(12, 40, 20);
    std::vector<float> rows(12, 19.0f);  // the first obstacle row is 19 (the border is 19/20)
    rows[3] = 30.0f;                     // stopped short on the floor (a shadow)
    rows[7] = 5.0f;                      // ran past into the obstacle
    rows[9] = kNone;                     // ran to the top
    Boundary b = every_column(12, rows);
    EXPECT_EQ(superpixel_vote(labels, 0, on(), b), 3u);
    for (std::size_t i = 0; i < b.size(); ++i) {
        EXPECT_EQ(b.rows[i], 19.0f) << "column " << i;
        EXPECT_EQ(b.edge_rows[i], 19.0f) << "column " << i;
    }
    EXPECT_EQ(b.raw_rows[3], 30.0f);  // the classifier's rows stay
}

TEST(SuperpixelVote, MatchesTheSlowReference) {
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> label(0, 5), row(-1, 29);
    for (int trial = 0; trial < 20; ++trial) {
        cv::Mat labels(30, 16, CV_32SC1);
        for (int y = 0; y < labels.rows; ++y)
            for (int x = 0; x < labels.cols; ++x) labels.at<int>(y, x) = label(rng);
        labels.rowRange(0, 4).setTo(-1);  // above the search region
        std::vector<float> rows(16);
        for (float& r : rows) {
            const int v = row(rng);
            r = v < 4 ? kNone : static_cast<float>(v);
        }
        Boundary b = every_column(16, rows);
        b.columns.erase(b.columns.begin() + 5);  // not every column: one is not searched
        b.rows.erase(b.rows.begin() + 5);
        b.raw_rows.erase(b.raw_rows.begin() + 5);
        b.edge_rows.erase(b.edge_rows.begin() + 5);
        SuperpixelVoteConfig c = on(1 + trial % 4);
        c.agreement = trial % 2 == 0 ? 0.75 : 0.55;
        c.min_move_px = trial % 3 * 4;
        std::vector<float> expected = reference_vote(labels, 4, c, b);
        for (std::size_t i = 0; i < b.size(); ++i)  // a move shorter than min_move_px is none
            if (!std::isnan(expected[i]) && !std::isnan(b.rows[i]) &&
                std::abs(expected[i] - b.rows[i]) < static_cast<float>(c.min_move_px))
                expected[i] = b.rows[i];
        superpixel_vote(labels, 4, c, b);
        for (std::size_t i = 0; i < b.size(); ++i) {
            if (std::isnan(expected[i]))
                EXPECT_TRUE(std::isnan(b.rows[i])) << "trial " << trial << " column " << i;
            else
                EXPECT_EQ(b.rows[i], expected[i]) << "trial " << trial << " column " << i;
        }
    }
}

TEST(SuperpixelVote, RegionsWithTooFewColumnsChangeNothingAndTheVoteIsIdempotent) {
    const cv::Mat labels = two_regions(12, 40, 20);
    std::vector<float> rows = {19, 30, 5, 19, 25, 19, 19, 12, 19, 19, 33, 19};
    Boundary b = every_column(12, rows);
    EXPECT_EQ(superpixel_vote(labels, 0, on(13), b), 0u);  // 12 columns < 13: no region votes
    EXPECT_EQ(b.rows, rows);
    std::vector<std::size_t> moved;
    EXPECT_EQ(superpixel_vote(labels, 0, on(), b, &moved), 3u);  // 30, 5, 33: 11 rows or more
    EXPECT_EQ(moved, (std::vector<std::size_t>{1, 2, 10}));
    EXPECT_EQ(b.rows[4], 25.0f);  // 6 and 7 rows off: the edge snap's business, not the vote's
    EXPECT_EQ(b.rows[7], 12.0f);
    const std::vector<float> once = b.rows;
    EXPECT_EQ(superpixel_vote(labels, 0, on(), b), 0u);
    EXPECT_EQ(b.rows, once);
}

// SLICO on a frame of two surfaces (a grey floor below row 70 and a brown wall above, both
// noisy): its regions follow the surfaces' border, so columns whose boundaries scatter around it
// come back to it.
TEST(SuperpixelVote, SlicoRegionsFollowTheSurfaceBorder) {
    const int width = 160, height = 120, border = 70;
    cv::Mat bgr(height, width, CV_8UC3);
    std::mt19937 rng(3);
    std::normal_distribution<double> noise(0.0, 6.0);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const cv::Vec3d base = y >= border ? cv::Vec3d(120, 120, 120) : cv::Vec3d(60, 110, 170);
            cv::Vec3b& p = bgr.at<cv::Vec3b>(y, x);
            for (int k = 0; k < 3; ++k)
                p[k] = cv::saturate_cast<std::uint8_t>(base[k] + noise(rng));
        }
    const int top = 30;
    std::vector<float> rows(width, static_cast<float>(border - 1));
    std::uniform_int_distribution<int> scatter(10, 16), sign(0, 1);
    int wrong = 0;
    for (int x = 0; x < width; x += 5) {  // every fifth column off by 10 to 16 rows
        const int off = scatter(rng) * (sign(rng) == 0 ? -1 : 1);
        rows[static_cast<std::size_t>(x)] = static_cast<float>(border - 1 + off);
        ++wrong;
    }
    ASSERT_GT(wrong, 20);
    Boundary b = every_column(width, rows);
    ColumnSearchConfig search;
    search.top_row = top;
    superpixel_vote_frame(bgr, search, on(), b);
    // Most scattered columns come back; the others lie in regions that straddle the border
    // (no clear majority: they keep their rows). No column that was right moves off by more
    // than a row (a region may reach a row past the border).
    int still_wrong = 0, made_wrong = 0;
    for (std::size_t x = 0; x < b.size(); ++x) {
        const bool off = std::isnan(b.rows[x]) || std::abs(b.rows[x] - (border - 1.0f)) > 1.0f;
        still_wrong += off && rows[x] != static_cast<float>(border - 1);
        made_wrong += off && rows[x] == static_cast<float>(border - 1);
    }
    EXPECT_LE(still_wrong, wrong / 3) << "of " << wrong;
    EXPECT_EQ(made_wrong, 0);
    const cv::Mat labels = superpixel_labels(bgr, top, on());
    EXPECT_EQ(labels.at<int>(top - 1, 0), -1);  // nothing above the search region
    EXPECT_GE(labels.at<int>(top, 0), 0);
}

TEST(SuperpixelVote, BadInputIsRefused) {
    SuperpixelVoteConfig c = on();
    c.agreement = 0.5;
    EXPECT_THROW(c.validate(), std::invalid_argument);
    c = on();
    c.region_size_px = -1;
    EXPECT_THROW(c.validate(), std::invalid_argument);
    const cv::Mat grey(20, 20, CV_8UC1, cv::Scalar(0));
    EXPECT_THROW(superpixel_labels(grey, 0, on()), std::invalid_argument);
    const cv::Mat bgr(20, 20, CV_8UC3, cv::Scalar(0, 0, 0));
    EXPECT_THROW(superpixel_labels(bgr, 20, on()), std::invalid_argument);
    EXPECT_THROW(superpixel_labels(bgr, 0, SuperpixelVoteConfig{}), std::invalid_argument);  // off
    Boundary b = every_column(20, std::vector<float>(20, 5.0f));
    b.columns[0] = 25;
    EXPECT_THROW(superpixel_vote(two_regions(20, 20, 10), 0, on(), b), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::segment
