#include "compare_options.h"

#include <CLI/CLI.hpp>

namespace glassbench::app {

void add_compare_options(CLI::App* cmd, CompareCli& o) {
    cmd->add_option("--flip", o.flip, "FLIP variant: auto (HDR-FLIP for float files or values > 1), ldr, hdr")
        ->check(CLI::IsMember({"auto", "ldr", "hdr"}));
    cmd->add_option("--nonfinite", o.nonfinite, "NaN/Inf in an input: error (exit 4) or exclude those pixels")
        ->check(CLI::IsMember({"error", "exclude"}));
    cmd->add_option("--mask", o.mask, "Mask image for the regions (channel coverage, A or the first); same size");
    cmd->add_option("--thresholds", o.thresholds, "Report the fraction of pixels over each value")
        ->delimiter(',')
        ->check(CLI::Range(0.0, 1e30));
    cmd->add_option("--ppd", o.ppd, "FLIP viewing condition, pixels per degree (default 67.02)")
        ->check(CLI::Range(1.0, 1000.0));
    cmd->add_option("--silhouette-radius", o.silhouette_radius, "Half-width of the silhouette band, pixels")
        ->check(CLI::Range(0, 64));
}

CompareOptions compare_options(const CompareCli& o) {
    CompareOptions c;
    c.flip_mode = o.flip == "ldr" ? FlipMode::ldr : o.flip == "hdr" ? FlipMode::hdr : FlipMode::automatic;
    c.nonfinite = o.nonfinite == "exclude" ? NonFinite::exclude : NonFinite::error;
    c.mask = o.mask;
    c.stats.thresholds = o.thresholds;
    if (o.ppd > 0) c.flip.pixels_per_degree = o.ppd;
    c.regions.silhouette_radius = o.silhouette_radius;
    return c;
}

}  // namespace glassbench::app
