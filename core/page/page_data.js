// Decoding of the data the HTML pages (the report and the live view) embed, as core/src/rgbe.cpp
// writes it: base64 bytes, and Radiance RGBE (Ward 1991) texels. Loaded before each page's script.
const glassbench_page_data = (function () {
  'use strict';
  function bytes_of(b64) {
    const bin = atob(b64);
    const out = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; ++i) out[i] = bin.charCodeAt(i);
    return out;
  }
  // RGBE bytes -> RGBA float32, as decode_rgbe(): channel = (mantissa + 0.5) * 2^(e - 136), e = 0 is
  // black; Math.fround keeps the float32 arithmetic of the C++.
  function rgbe_to_rgba(bytes) {
    const out = new Float32Array(bytes.length);
    for (let p = 0; p < bytes.length; p += 4) {
      const unit = bytes[p + 3] === 0 ? 0 : Math.pow(2, bytes[p + 3] - 136);
      for (let c = 0; c < 3; ++c) out[p + c] = Math.fround((bytes[p + c] + 0.5) * unit);
      out[p + 3] = 1;
    }
    return out;
  }
  return {bytes_of: bytes_of, rgbe_to_rgba: rgbe_to_rgba};
})();
