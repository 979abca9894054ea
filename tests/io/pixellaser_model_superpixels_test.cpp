// The model file's superpixel vote settings (PixelLaserConfig::superpixels).
#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "io/pixellaser_model.hpp"

namespace monoscan::io {
namespace {

pipeline::PixelLaserModel tiny_model(int region_size_px) {
    pipeline::PixelLaserModel m;
    m.config.features = features::FeatureSet::paper_default();
    m.config.superpixels.region_size_px = region_size_px;
    m.config.superpixels.min_columns = 4;
    m.dims = m.config.features.dims();
    m.traversable.assign(static_cast<std::size_t>(m.dims) * 2, 1.0f);
    m.untraversable.assign(static_cast<std::size_t>(m.dims) * 2, 2.0f);
    m.traversable[0] = 3.0f;
    m.untraversable[1] = 5.0f;
    m.image_width = 160;
    m.image_height = 120;
    return m;
}

TEST(PixelLaserModelFile, TheSuperpixelSettingsRoundTrip) {
    for (const int size : {0, 12, 20}) {
        const ModelFile f = to_model_file(tiny_model(size), "d", "0:2", 2);
        ASSERT_NE(f.find_setting("superpixels.region_size_px"), nullptr);
        const auto back = from_model_file(f, "m.yaml").config.superpixels;
        EXPECT_EQ(back.region_size_px, size);
        EXPECT_EQ(back.min_columns, 4);
    }
}

// Version 2 files written before the settings existed lack them: no vote, as the code did then.
TEST(PixelLaserModelFile, AVersion2FileWithoutTheSuperpixelSettingsMeansNoVote) {
    ModelFile f = to_model_file(tiny_model(20), "d", "0:2", 2);
    f.settings.erase(
        std::remove_if(f.settings.begin(), f.settings.end(),
                       [](const ModelSetting& s) { return s.key.rfind("superpixels.", 0) == 0; }),
        f.settings.end());
    EXPECT_EQ(from_model_file(f, "m.yaml").config.superpixels.region_size_px, 0);
    ModelFile bad = to_model_file(tiny_model(20), "d", "0:2", 2);
    for (ModelSetting& s : bad.settings)
        if (s.key == "superpixels.agreement") s.value = "1.5";
    EXPECT_THROW(from_model_file(bad, "m.yaml"), Error);
}

}  // namespace
}  // namespace monoscan::io
