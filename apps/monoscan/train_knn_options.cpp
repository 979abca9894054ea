#include "train_knn_options.hpp"

#include <algorithm>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.hpp"
#include "core/error.hpp"
#include "io/pixellaser_settings.hpp"
#include "io/text.hpp"
#include "io/train_config.hpp"

namespace monoscan::cli {
using pipeline::PixelLaserModel;

namespace {

CLI::Validator check_of(const io::SettingFlag& f) {
    switch (f.check) {
        case io::FlagCheck::at_least:
            return at_least(f.lo);
        case io::FlagCheck::greater_than:
            return greater_than(f.lo);
        case io::FlagCheck::in_range:
            return in_range(f.lo, f.hi);
        default:
            return CLI::Validator();
    }
}

std::vector<std::string> names_of(const char* list) {
    std::vector<std::string> out;
    for (const auto name : io::split(list, ',')) out.emplace_back(name);
    return out;
}

// "--beam-edges,!--no-beam-edges" -> "--beam-edges" (CLI11 counts both under it).
std::string primary_name(const char* names) { return names_of(names).front(); }

void add_flag_of(CLI::App* cmd, const io::SettingField& s, PixelLaserModel& values) {
    const io::SettingFlag& f = *s.flag;
    CLI::Option* opt = nullptr;
    if (const auto* ref = std::get_if<io::IntRef>(&s.ref)) {
        opt = cmd->add_option(f.name, (*ref)(values), f.help)->capture_default_str();
        if (f.check == io::FlagCheck::one_of) {
            std::vector<int> allowed;
            for (const auto& n : names_of(f.one_of)) allowed.push_back(std::stoi(n));
            opt->check(CLI::IsMember(allowed));
        }
    } else if (const auto* dref = std::get_if<io::DoubleRef>(&s.ref)) {
        opt = cmd->add_option(f.name, (*dref)(values), f.help)->capture_default_str();
    } else if (const auto* bref = std::get_if<io::BoolRef>(&s.ref)) {
        if (f.is_switch) {
            cmd->add_flag(f.name, (*bref)(values), f.help);
            return;
        }
        opt = cmd->add_option(f.name, (*bref)(values), f.help)->default_str(s.text(values));
    } else {  // the snap edge: by name, through the table
        opt =
            cmd->add_option_function<std::string>(
                   f.name, [&s, &values](const std::string& v) { s.set(values, v, "", 0); }, f.help)
                ->default_str(s.text(values))
                ->check(CLI::IsMember(names_of(f.one_of)));
    }
    if (f.check != io::FlagCheck::none && f.check != io::FlagCheck::one_of) opt->check(check_of(f));
}

// TrainOptions' named fields by the table's keys: the feature study's and demo's interface.
template <typename F>
void for_each_named_field(TrainOptions& o, F&& f) {
    f("features.hsv_smoothing", o.hsv_smoothing);
    f("augment_gain", o.augment_gain);
    f("augment_keep_noise", o.augment_keep_noise);
    f("lightmap_strength", o.lightmap_strength);
    f("superpixels.region_size_px", o.superpixel_px);
    f("knn.neighbors", o.neighbors);
    f("knn.threshold", o.threshold);
    f("search.confirm_patches", o.confirm_patches);
    f("search.snap_radius_px", o.snap_radius_px);
    f("search.snap_edge", o.snap_edge);
    f("search.thin_min_contrast", o.thin_contrast);
    f("search.side_min_contrast", o.side_contrast);
    f("search.floor_reference_rows", o.floor_rows);
    f("search.beam_edges", o.beam_edges);
    f("search.grow_floor_references", o.grow_references);
}

std::string text_of(int v) { return std::to_string(v); }
std::string text_of(double v) { return io::format_number(v); }
std::string text_of(bool v) { return v ? "true" : "false"; }
std::string text_of(const std::string& v) { return v; }
void read_text(const std::string& t, int& v) { v = std::stoi(t); }
void read_text(const std::string& t, double& v) { io::parse_double(t, v); }
void read_text(const std::string& t, bool& v) { v = t == "true"; }
void read_text(const std::string& t, std::string& v) { v = t; }

const io::SettingField& row(const char* key) {
    const io::SettingField* s = io::find_pixellaser_setting(key);
    if (s == nullptr) throw std::logic_error(std::string("no setting ") + key);
    return *s;
}

}  // namespace

void add_train_setting_options(CLI::App* cmd, TrainOptions& o, PixelLaserModel& values) {
    std::vector<const io::SettingField*> flagged;
    for (const auto& s : io::pixellaser_settings())
        if (s.flag) flagged.push_back(&s);
    std::sort(flagged.begin(), flagged.end(),
              [](const auto* a, const auto* b) { return a->flag->position < b->flag->position; });
    for (const auto* s : flagged) add_flag_of(cmd, *s, values);
    cmd->add_option("--config", o.config,
                    "training settings from a YAML file of setting keys (e.g. 'knn.neighbors: "
                    "5', the model file's keys; 'train --print-config' writes one); flags given "
                    "as well override it")
        ->check(CLI::ExistingFile);
    cmd->add_flag_callback(
        "--print-config",
        [cmd, &o, &values] {
            const TrainOptions t = with_given_settings(*cmd, o, values);
            std::cout << io::train_config_yaml(effective_settings(t), t.features);
            throw CLI::Success();
        },
        "print the training settings that --config and the flags given make, as a --config "
        "file, and exit (--features auto: the study still chooses when training)");
}

TrainOptions with_given_settings(const CLI::App& cmd, TrainOptions o,
                                 const PixelLaserModel& values) {
    o.settings.clear();
    if (!o.config.empty()) {
        io::TrainConfigFile file = io::read_train_config(o.config);
        if (file.features && cmd.count("--features") == 0) o.features = *file.features;
        o.settings = std::move(file.settings);
    }
    for (const auto& s : io::pixellaser_settings())
        if (s.flag && cmd.count(primary_name(s.flag->name)) > 0)
            o.settings.push_back({s.key, s.text(values), 0});
    effective_settings(o);  // every check before any work
    return o;
}

PixelLaserModel effective_settings(const TrainOptions& o) {
    PixelLaserModel m;
    TrainOptions named = o;
    for_each_named_field(named,
                         [&m](const char* key, auto& v) { row(key).set(m, text_of(v), "", 0); });
    const std::string file = o.config.string();
    for (const auto& s : o.settings) row(s.key.c_str()).set(m, s.value, file, s.line);
    try {
        m.config.validate();
    } catch (const std::invalid_argument& e) {
        const int line = io::line_named_by(e.what(), o.settings);  // 0: a flag's, or none
        if (line > 0) throw Error(file, line, e.what());
        throw UsageError(e.what());
    }
    return m;
}

void set_named_fields(TrainOptions& o, const PixelLaserModel& model) {
    for_each_named_field(
        o, [&model](const char* key, auto& v) { read_text(row(key).text(model), v); });
}

}  // namespace monoscan::cli
