#include "output_options.h"

#include <CLI/CLI.hpp>

#include "compare_options.h"
#include "glassbench/core/error.h"

namespace glassbench::app {

void add_tone_map_option(CLI::App* cmd, std::optional<std::string>& tonemap) {
    cmd->add_option("--tonemap", tonemap, "8-bit outputs: clip (default) or aces (Narkowicz's ACES fit), after the exposure")
        ->check(CLI::IsMember(tone_map_names()));
}

void add_image_output_options(CLI::App* cmd, ImageOutputCli& o) {
    cmd->add_option("--exposure", o.exposure, "PNG/JPEG: multiply by 2^EV before the tone map (default 0)")
        ->check(finite_number())
        ->check(CLI::Range(-64.0, 64.0));
    add_tone_map_option(cmd, o.tonemap);
    cmd->add_flag("--half", o.half, "EXR: 16-bit half floats (half the size, about 3 significant digits)");
    cmd->add_option("--compression", o.compression, "EXR compression (default zip; pxr24, b44*, dwa* are lossy)")
        ->check(CLI::IsMember(exr_compression_names()));
    cmd->add_option("--layers", o.layers, "EXR: all channels (default) or main (drop the order*.RGB layers)")
        ->check(CLI::IsMember({"main", "all"}));
}

void add_image_format_option(CLI::App* cmd, ImageOutputCli& o) {
    cmd->add_option("--format", o.format, "Image encoding, whatever the output's extension; with it, -o - writes to stdout")
        ->check(CLI::IsMember(image_format_names()));
}

namespace {

void refuse(const std::string& option, const std::string& path, const std::string& why) {
    throw Error(option + ": " + why + " (" + path + ")", ExitCode::usage);
}

}  // namespace

ImageWriteOptions image_write_options(const ImageOutputCli& o, const std::string& path) {
    const std::string ext = image_output_extension(path, o.format.value_or(""));
    const bool display = ext == ".png" || ext == ".jpg" || ext == ".jpeg";
    if (!display && o.exposure) refuse("--exposure", path, "applies to .png and .jpg outputs; this one keeps linear values");
    if (!display && o.tonemap) refuse("--tonemap", path, "applies to .png and .jpg outputs; this one keeps linear values");
    if (ext != ".exr" && o.half) refuse("--half", path, "applies to .exr outputs");
    if (ext != ".exr" && o.compression) refuse("--compression", path, "applies to .exr outputs");
    if (ext != ".exr" && o.layers) refuse("--layers", path, "applies to .exr outputs");
    ImageWriteOptions w;
    if (o.exposure) w.display.exposure = static_cast<float>(*o.exposure);
    if (o.tonemap) w.display.tonemap = tone_map_by_name("--tonemap", *o.tonemap);
    w.exr.half = o.half;
    if (o.compression) w.exr.compression = *o.compression;
    w.exr.main_layer_only = o.layers && *o.layers == "main";
    w.format = o.format.value_or("");
    return w;
}

}  // namespace glassbench::app
