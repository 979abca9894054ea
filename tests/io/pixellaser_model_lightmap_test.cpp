// The model file's illumination normalisation setting (PixelLaserConfig::lightmap_strength).
#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "io/pixellaser_model.hpp"

namespace monoscan::io {
namespace {

pipeline::PixelLaserModel tiny_model(double lightmap_strength) {
    pipeline::PixelLaserModel m;
    m.config.features = features::FeatureSet::paper_default();
    m.config.lightmap_strength = lightmap_strength;
    m.dims = m.config.features.dims();
    m.traversable.assign(static_cast<std::size_t>(m.dims) * 2, 1.0f);
    m.untraversable.assign(static_cast<std::size_t>(m.dims) * 2, 2.0f);
    m.traversable[0] = 3.0f;  // not constant: a standardisation scale of its own
    m.untraversable[1] = 5.0f;
    m.image_width = 160;
    m.image_height = 120;
    return m;
}

TEST(PixelLaserModelFile, TheLightmapStrengthRoundTrips) {
    for (const double strength : {0.0, 0.5, 1.0}) {
        const ModelFile f = to_model_file(tiny_model(strength), "d", "0:2", 2);
        const ModelSetting* s = f.find_setting("lightmap_strength");
        ASSERT_NE(s, nullptr);
        EXPECT_EQ(from_model_file(f, "m.yaml").config.lightmap_strength, strength);
    }
}

// Version 2 files written before the setting existed lack it: they mean no normalisation,
// which is what the code did then. Every other setting is still required.
TEST(PixelLaserModelFile, AVersion2FileWithoutTheSettingMeansNone) {
    ModelFile f = to_model_file(tiny_model(1.0), "d", "0:2", 2);
    const auto without = [](ModelFile file, const std::string& key) {
        file.settings.erase(std::remove_if(file.settings.begin(), file.settings.end(),
                                           [&](const ModelSetting& s) { return s.key == key; }),
                            file.settings.end());
        return file;
    };
    EXPECT_EQ(from_model_file(without(f, "lightmap_strength"), "m.yaml").config.lightmap_strength,
              0.0);
    EXPECT_THROW(from_model_file(without(f, "augment_gain"), "m.yaml"), Error);
    // An impossible value is refused, naming the model.
    for (ModelSetting& s : f.settings)
        if (s.key == "lightmap_strength") s.value = "2";
    EXPECT_THROW(from_model_file(f, "m.yaml"), Error);
}

}  // namespace
}  // namespace monoscan::io
