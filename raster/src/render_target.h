// The float render target of a frame: two RGBA32F colour attachments (colour + coverage, and the
// per-pixel flags) and a depth buffer, optionally multisampled and resolved by a blit. Private to
// the raster library. Depends on GL (hidden in the .cpp).
#pragma once

#include <vector>

namespace glassbench::raster_detail {

class RenderTarget {
public:
    // Throws BackendError if the framebuffer is incomplete.
    RenderTarget(int width, int height, int samples);
    ~RenderTarget();
    RenderTarget(const RenderTarget&) = delete;
    RenderTarget& operator=(const RenderTarget&) = delete;

    // Binds the (multisampled) framebuffer for drawing and clears it.
    void begin();
    // Resolves the samples (averaging, so coverage becomes the covered fraction) and reads both
    // attachments back as RGBA floats, rows bottom-up as GL stores them.
    void resolve_and_read(std::vector<float>& colour, std::vector<float>& flags);

private:
    int m_width, m_height, m_samples;
    unsigned m_draw_fbo = 0, m_resolve_fbo = 0;
    unsigned m_draw_rb[3] = {0, 0, 0};     // colour, flags, depth
    unsigned m_resolve_rb[2] = {0, 0};     // colour, flags (only when multisampled)
};

}  // namespace glassbench::raster_detail
