#include "features/feature_set.hpp"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>

namespace monoscan::features {
namespace {

TEST(FeatureSet, NamesAreUniqueAndRoundTrip) {
    std::set<std::string> names;
    for (const Feature f : all_features()) {
        const std::string name(feature_name(f));
        EXPECT_TRUE(names.insert(name).second) << name;
        EXPECT_EQ(parse_feature(name), f);
    }
    EXPECT_EQ(names.size(), static_cast<std::size_t>(kFeatureCount));
}

TEST(FeatureSet, PaperDefaultIsTheSixFeaturesOfSection22) {
    const FeatureSet set = FeatureSet::paper_default();
    EXPECT_EQ(set.to_string(),
              "red_mean,red_var,green_mean,green_var,laws_e3s3_var,laws_e3s3_kurtosis");
    EXPECT_EQ(FeatureSet::parse(set.to_string()), set);
    EXPECT_EQ(FeatureSet::parse("paper"), set);
    EXPECT_EQ(FeatureSet::parse(" red_mean , hue_var").dims(), 2);
}

TEST(FeatureSet, InfoDescribesChannelAndMoment) {
    const FeatureInfo kurt = feature_info(Feature::E3S3Kurt);
    EXPECT_TRUE(kurt.is_laws);
    EXPECT_EQ(kurt.laws, LawsFilter::E3S3);
    EXPECT_EQ(kurt.moment, 4);
    const FeatureInfo sv = feature_info(Feature::SVar);
    EXPECT_FALSE(sv.is_laws);
    EXPECT_EQ(sv.channel, Channel::S);
    EXPECT_EQ(sv.moment, 2);
    EXPECT_EQ(feature_info(Feature::L3L3Var).moment, 2);
    EXPECT_EQ(feature_info(Feature::BMean).moment, 1);
}

TEST(FeatureSet, BadTextIsRejected) {
    EXPECT_THROW(FeatureSet::parse(""), std::invalid_argument);
    EXPECT_THROW(FeatureSet::parse("red_mean,,red_var"), std::invalid_argument);
    EXPECT_THROW(FeatureSet::parse("red_mean,red_mean"), std::invalid_argument);
    EXPECT_THROW(FeatureSet::parse("purple_mean"), std::invalid_argument);
    EXPECT_THROW(FeatureSet{}.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::features
