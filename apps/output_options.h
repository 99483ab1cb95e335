// Command-line options for how an image output is encoded, shared by every command that writes a
// rendered image (raster, reference) and by compare's sheet: the exposure and tone map of 8-bit
// outputs (PNG, JPEG) and the OpenEXR choices (half floats, compression, layers). Depends on
// CLI11 and the core image writer, which owns the formulas (core/image.h).
#pragma once

#include <optional>
#include <string>

#include "glassbench/core/image.h"

namespace CLI {
class App;
}

namespace glassbench::app {

struct ImageOutputCli {
    std::optional<double> exposure;       // stops
    std::optional<std::string> tonemap;   // one of tone_map_names()
    bool half = false;
    std::optional<std::string> compression;  // one of exr_compression_names()
    std::optional<std::string> layers;       // main or all
    std::optional<std::string> format;       // one of image_format_names(): the encoding, whatever the path
};

// Registers --tonemap on cmd (compare's sheet takes it with its own --exposure E|auto).
void add_tone_map_option(CLI::App* cmd, std::optional<std::string>& tonemap);

// Registers --exposure, --tonemap, --half, --compression and --layers on cmd.
void add_image_output_options(CLI::App* cmd, ImageOutputCli& o);
// Registers --format, for commands with one image output: it names the encoding, so the output may
// be - (standard output) or a path without the format's extension.
void add_image_format_option(CLI::App* cmd, ImageOutputCli& o);

struct ImageWriteOptions {
    PngOptions display;
    ExrOptions exr;
    std::string format;  // "" : by the path's extension
};

// The writer options for `path`. An option that does not apply to the path's format (--tonemap on
// an .exr, --half on a .png) is a usage error (exit 3): it would silently do nothing.
ImageWriteOptions image_write_options(const ImageOutputCli& o, const std::string& path);

}  // namespace glassbench::app
