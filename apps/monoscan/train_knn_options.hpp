#pragma once
// `train`'s PixelLaser settings on the command line: the flags, registered from io's settings
// table (io/pixellaser_settings.hpp), `--config <file.yaml>` and `--print-config`, and the
// effective training config they make together (docs/cli.md, "train --config").

#include <CLI/CLI.hpp>

#include "jobs.hpp"

namespace monoscan::cli {

/// The table's flags (train --help's order), bound to `values`' fields, then --config and
/// --print-config (which prints the effective config and exits: registered after the others so
/// that their values are parsed when it runs).
void add_train_setting_options(CLI::App* cmd, TrainOptions& o, pipeline::PixelLaserModel& values);

/// `o` with the --config file read and checked (its settings, and its features unless
/// --features was given) and the flags given appended to o.settings; throws monoscan::Error
/// naming the file and line, or UsageError, before any work.
TrainOptions with_given_settings(const CLI::App& cmd, TrainOptions o,
                                 const pipeline::PixelLaserModel& values);

/// The named fields of `o`, then o.settings in order, through the table; validated.
pipeline::PixelLaserModel effective_settings(const TrainOptions& o);

/// o's named fields set from `model` (what the feature study reads and reports).
void set_named_fields(TrainOptions& o, const pipeline::PixelLaserModel& model);

}  // namespace monoscan::cli
