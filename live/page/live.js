// glassbench live page: draws the raster module's programs (embedded GLSL ES 3.00 text, assembled
// by the C++ library from raster/shaders/) with the scene's camera, beside the embedded reference
// and a per-pixel error map computed in a fragment shader. No dependencies. docs/live.md.
'use strict';
(function () {
  const D = JSON.parse(document.getElementById('gb-data').textContent);
  const S = D.scene;
  const N = D.size;
  const params = new URLSearchParams(location.search);
  const $ = (id) => document.getElementById(id);
  window.addEventListener('error', (e) => {
    $('failure').textContent = 'glassbench live: ' + e.message;
    $('failure').hidden = false;
  });

  // ---- decoding of the embedded data --------------------------------------------------------
  // base64 and RGBE decoding shared with the report (core/page/page_data.js, loaded before this script).
  const bytes_of = glassbench_page_data.bytes_of;
  const rgbe_to_rgba = (b64) => glassbench_page_data.rgbe_to_rgba(bytes_of(b64));

  // ---- camera: the raster's own uniforms (raster_camera_uniforms() in raster/), computed by the
  // C++ for every orbit step of 0.5 degrees from the scene's camera; a drag moves 0.5 degrees per
  // pixel, so every view the page can take is in the table ----------------------------------------
  const camera_table = new Float32Array(bytes_of(S.camera.table).buffer);
  const kOrbitStep = S.camera.table_step_deg, kOrbitSteps = camera_table.length / 51;
  function camera_matrices(orbit_deg) {
    const k = ((Math.round((orbit_deg - S.camera.orbit_deg) / kOrbitStep) % kOrbitSteps) + kOrbitSteps) % kOrbitSteps;
    const at = (offset, n) => camera_table.subarray(51 * k + offset, 51 * k + offset + n);
    return {tex: at(0, 16), view_projection: at(16, 16), fragcoord_to_ray: at(32, 16), eye: at(48, 3)};
  }
  // The UV sphere as the C++ builds it (uv_sphere_mesh() in scene/, rounded to float): 6 floats per
  // vertex (position, normal) and 3 indices per triangle.
  function sphere_mesh() {
    const m = S.sphere.mesh, v32 = new Float32Array(bytes_of(m.vertices).buffer), idx = new Uint32Array(bytes_of(m.triangles).buffer);
    // Unindexed, in corner_mesh()'s vertex layout (raster/): each vertex holds its position, then its
    // triangle's three corner positions and normals (21 floats), read by sphere.vert.
    const out = new Float32Array(21 * idx.length);
    for (let t = 0, o = 0; t < idx.length; t += 3)
      for (let k = 0; k < 3; ++k) {
        out.set(v32.subarray(6 * idx[t + k], 6 * idx[t + k] + 3), o); o += 3;
        for (let c = 0; c < 3; ++c) { out.set(v32.subarray(6 * idx[t + c], 6 * idx[t + c] + 3), o); o += 3; }
        for (let c = 0; c < 3; ++c) { out.set(v32.subarray(6 * idx[t + c] + 3, 6 * idx[t + c] + 6), o); o += 3; }
      }
    return {vertices: out, count: idx.length};
  }

  // ---- WebGL2 set-up --------------------------------------------------------------------------
  const canvas = $('gl');
  canvas.width = 3 * N;
  canvas.height = N;
  const gl = canvas.getContext('webgl2', {antialias: false, preserveDrawingBuffer: true, premultipliedAlpha: false, alpha: false});
  if (!gl) throw new Error('WebGL2 is not available in this browser');
  for (const ext of ['EXT_color_buffer_float', 'OES_texture_float_linear'])
    if (!gl.getExtension(ext)) throw new Error('WebGL2 extension ' + ext + ' is not available');

  function compile(name, vertex, fragment) {
    const prog = gl.createProgram();
    for (const [type, text] of [[gl.VERTEX_SHADER, vertex], [gl.FRAGMENT_SHADER, fragment]]) {
      const sh = gl.createShader(type);
      gl.shaderSource(sh, text);
      gl.compileShader(sh);
      if (!gl.getShaderParameter(sh, gl.COMPILE_STATUS)) throw new Error('program ' + name + ': ' + gl.getShaderInfoLog(sh));
      gl.attachShader(prog, sh);
    }
    gl.linkProgram(prog);
    if (!gl.getProgramParameter(prog, gl.LINK_STATUS)) throw new Error('program ' + name + ': ' + gl.getProgramInfoLog(prog));
    return prog;
  }
  const program_cache = {};
  function program(method, with_map) {
    const key = method + (with_map ? '+map' : '');
    if (!program_cache[key]) {
      const src = method === 'background' ? D.programs.background : D.programs[method][with_map ? 'normal_map' : 'plain'];
      program_cache[key] = compile(key, src.vertex, src.fragment);
    }
    return program_cache[key];
  }
  function set_uniform(prog, name, value) {
    const loc = gl.getUniformLocation(prog, name);
    if (loc === null) return;  // optimised away, as GlProgram::set ignores it
    if (Number.isInteger(value.int)) gl.uniform1i(loc, value.int);
    else if (typeof value === 'number') gl.uniform1f(loc, value);
    else if (value.length === 3) gl.uniform3fv(loc, value);
    else if (value.length === 9) gl.uniformMatrix3fv(loc, false, value);
    else gl.uniformMatrix4fv(loc, false, value);
  }

  function texture(target, filter) {
    const t = gl.createTexture();
    gl.bindTexture(target, t);
    gl.texParameteri(target, gl.TEXTURE_MIN_FILTER, filter);
    gl.texParameteri(target, gl.TEXTURE_MAG_FILTER, filter);
    gl.texParameteri(target, gl.TEXTURE_MAX_LEVEL, 0);
    gl.texParameteri(target, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
    gl.texParameteri(target, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
    return t;
  }
  function float_texture_2d(w, h, rgba, filter) {
    const t = texture(gl.TEXTURE_2D, filter);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, w, h, 0, gl.RGBA, gl.FLOAT, rgba);
    return t;
  }
  // Texture units as raster_renderer.cpp: 0 environment, 1 normal map; then the page's own.
  const UNIT = {env: 0, normal_map: 1, live: 2, reference: 3, coverage: 4, lut: 5, error: 6};

  const env_textures = {};
  function env_texture(name) {
    if (!env_textures[name]) {
      const e = D.environments.find((x) => x.name === name), face = e.size * e.size * 4;
      const rgba = rgbe_to_rgba(e.rgbe), t = texture(gl.TEXTURE_CUBE_MAP, gl.LINEAR);
      for (let f = 0; f < 6; ++f)
        gl.texImage2D(gl.TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, gl.RGBA32F, e.size, e.size, 0, gl.RGBA, gl.FLOAT,
                      rgba.subarray(f * face, (f + 1) * face));
      env_textures[name] = t;
    }
    return env_textures[name];
  }
  const normal_textures = {};
  function normal_texture(name) {
    if (!normal_textures[name]) {
      const m = D.normal_maps.find((x) => x.name === name), b = bytes_of(m.xyz8);
      const rgba = new Float32Array(m.width * m.height * 4);
      for (let p = 0; p < m.width * m.height; ++p) {
        for (let c = 0; c < 3; ++c) rgba[4 * p + c] = b[3 * p + c] / 127.5 - 1;
        rgba[4 * p + 3] = 1;
      }
      const t = float_texture_2d(m.width, m.height, rgba, gl.LINEAR);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.REPEAT);  // u wraps, v clamps
      normal_textures[name] = t;
    }
    return normal_textures[name];
  }
  const reference_textures = new Map();
  function reference_texture(ref) {
    if (!reference_textures.has(ref)) reference_textures.set(ref, float_texture_2d(N, N, rgbe_to_rgba(ref.rgbe), gl.NEAREST));
    return reference_textures.get(ref);
  }
  const coverage_tex = (function () {
    const t = texture(gl.TEXTURE_2D, gl.NEAREST);
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.R8, N, N, 0, gl.RED, gl.UNSIGNED_BYTE, bytes_of(D.coverage));
    return t;
  })();
  const lut = bytes_of(D.colormap.lut);
  const lut_tex = (function () {
    const t = texture(gl.TEXTURE_2D, gl.NEAREST);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGB8, 256, 1, 0, gl.RGB, gl.UNSIGNED_BYTE, lut);
    return t;
  })();

  function target(depth) {
    const tex = float_texture_2d(N, N, null, gl.NEAREST), fb = gl.createFramebuffer();
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 0);
    if (depth) {
      const rb = gl.createRenderbuffer();
      gl.bindRenderbuffer(gl.RENDERBUFFER, rb);
      gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT24, N, N);
      gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, rb);
    }
    if (gl.checkFramebufferStatus(gl.FRAMEBUFFER) !== gl.FRAMEBUFFER_COMPLETE) throw new Error('float framebuffer incomplete');
    return {tex: tex, fb: fb};
  }
  const live_target = target(true), error_target = target(false);

  const quad = gl.createVertexArray();
  gl.bindVertexArray(quad);
  gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer());
  gl.bufferData(gl.ARRAY_BUFFER, new Float32Array([-1, -1, 1, 1, 1, -1, 1, 1, -1, 1, 1, 1, 1, 1, 1, 1]), gl.STATIC_DRAW);
  gl.vertexAttribPointer(0, 4, gl.FLOAT, false, 16, 0);
  gl.enableVertexAttribArray(0);
  const mesh = sphere_mesh(), sphere_vao = gl.createVertexArray();
  gl.bindVertexArray(sphere_vao);
  gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer());
  gl.bufferData(gl.ARRAY_BUFFER, mesh.vertices, gl.STATIC_DRAW);
  for (let a = 0; a < 7; ++a) {
    gl.vertexAttribPointer(a, 3, gl.FLOAT, false, 84, 12 * a);
    gl.enableVertexAttribArray(a);
  }
  gl.bindVertexArray(null);

  // The page's own passes (not raster programs): the error map and the display.
  const PAGE_VS = '#version 300 es\nlayout(location = 0) in vec4 a_clip;\nvoid main() { gl_Position = vec4(a_clip.xy, 0.0, 1.0); }\n';
  // Error: mean over R, G, B of |live - reference| (compare's "abs" map), in x; y = 1 where the
  // sphere covers the pixel in the live image or the reference (the statistics' region).
  const error_prog = compile('error', PAGE_VS, `#version 300 es
precision highp float;
uniform sampler2D u_live, u_reference, u_coverage;
out vec4 o;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  ivec2 q = ivec2(p.x, ${N - 1} - p.y);  // embedded images have row 0 at the top
  vec4 a = texelFetch(u_live, p, 0);
  vec3 d = abs(a.rgb - texelFetch(u_reference, q, 0).rgb);
  float covered = max(a.a, texelFetch(u_coverage, q, 0).r);
  o = vec4((d.r + d.g + d.b) / 3.0, covered > 0.0 ? 1.0 : 0.0, 0.0, 1.0);
}`);
  // Display: mode 0 linear colour x 2^exposure, clamped, sRGB-encoded (IEC 61966-2-1, exact
  // piecewise form as linear_to_srgb in scene/); mode 1 the error through the colour map.
  const display_prog = compile('display', PAGE_VS, `#version 300 es
precision highp float;
uniform sampler2D u_image, u_lut;
uniform int u_mode, u_flip;
uniform ivec2 u_origin;
uniform float u_scale, u_heat_max;
out vec4 o;
float srgb(float v) { return v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1.0 / 2.4) - 0.055; }
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy) - u_origin;
  if (u_flip != 0) p.y = ${N - 1} - p.y;
  vec4 t = texelFetch(u_image, p, 0);
  if (u_mode == 0) {
    vec3 c = clamp(t.rgb * u_scale, 0.0, 1.0);
    o = vec4(srgb(c.r), srgb(c.g), srgb(c.b), 1.0);
  } else if (t.y == 0.0) {
    o = vec4(0.2, 0.2, 0.2, 1.0);
  } else {
    int i = int(clamp(t.x / u_heat_max, 0.0, 1.0) * 255.0 + 0.5);
    o = vec4(texelFetch(u_lut, ivec2(i, 0), 0).rgb, 1.0);
  }
}`);

  // ---- state and controls ---------------------------------------------------------------------
  const methods = Object.keys(D.programs).filter((m) => m !== 'background');
  const state = {
    env: D.environments[0].name, method: S.method, normal_map: S.normal_map || 'none', bias: S.bias, scale: S.scale,
    power: S.power, ior: S.ior, strength: S.normal_strength, exposure: 0, heat_max: 1, orbit: S.camera.orbit_deg,
  };
  const numeric = ['bias', 'scale', 'power', 'ior', 'strength', 'exposure', 'orbit'];
  // The URL may name any state: choices must be on the page, numbers are clamped to their slider's
  // range (orbit wraps, heat_max must be one of its menu's values); anything else is ignored, and
  // every change or refusal is said on the page (#url_notes), never left to a TypeError or a NaN.
  const url_notes = [];
  const choices = {
    method: methods, env: D.environments.map((e) => e.name), normal_map: ['none'].concat(D.normal_maps.map((m) => m.name)),
    heat_max: Array.from($('heat_max').options, (o) => o.value),
  };
  for (const [k, v] of params) {
    if (!(k in state)) continue;
    if (k in choices) {
      if (choices[k].includes(v)) state[k] = k === 'heat_max' ? Number(v) : v;
      else url_notes.push(k + '=' + v + ' ignored: not one of ' + choices[k].join(', '));
      continue;
    }
    const x = v.trim() === '' ? NaN : Number(v);
    if (!Number.isFinite(x)) { url_notes.push(k + '=' + v + ' ignored: not a number'); continue; }
    if (k === 'orbit') { state.orbit = ((x % 360) + 360) % 360; continue; }
    const lo = Number($(k).min), hi = Number($(k).max), c = Math.min(hi, Math.max(lo, x));
    if (c !== x) url_notes.push(k + '=' + v + ' clamped to ' + c + ' (the slider runs from ' + lo + ' to ' + hi + ')');
    state[k] = c;
  }
  if (url_notes.length) {
    $('url_notes').textContent = 'URL parameters: ' + url_notes.join('; ') + '.';
    $('url_notes').hidden = false;
  }
  // Absorption (Beer-Lambert, per scene unit) is modelled by sphere-exact only, as in the raster;
  // the references have it, so every other program's error includes it.
  if (S.absorption.some((a) => a !== 0)) {
    $('absorption_note').textContent = 'The scene absorbs (sigma ' + S.absorption.join(', ') + ' per unit): ' +
        'sphere-exact models it, as the raster does; the other programs ignore it, so their error includes it.';
    $('absorption_note').hidden = false;
  }

  function fill_select(id, options) {
    const sel = $(id);
    for (const o of options) sel.add(new Option(o, o));
    sel.value = String(state[id]);
  }
  fill_select('env', D.environments.map((e) => e.name));
  fill_select('normal_map', ['none'].concat(D.normal_maps.map((m) => m.name)));
  fill_select('method', methods);
  $('heat_max').value = String(state.heat_max);
  const grid = [...new Set(D.references.filter((r) => r.material === 'glass').map((r) => r.ior))];
  for (const g of grid) $('ior_grid').appendChild(new Option('', g));

  // ---- drawing ----------------------------------------------------------------------------------
  function reference_for() {
    const why = [];
    if (state.method === 'normal') why.push('the normal program shows a texture lookup, not a material');
    if (state.normal_map !== 'none' && state.strength !== 0) why.push('references are rendered without a normal map');
    if (Math.abs(state.orbit - S.camera.orbit_deg) > 1e-9) why.push('the camera has been orbited (reset view)');
    const material = state.method === 'reflect' ? 'mirror' : state.method === 'dispersion' ? 'dispersion' : 'glass';
    const ref = D.references.find((r) => r.env === state.env && r.material === material &&
                                         (material === 'mirror' || Math.abs(r.ior - state.ior) < 1e-9));
    if (!ref && material !== 'mirror') why.push('IOR ' + state.ior + ' is not on the grid (' + grid.join(', ') + ')');
    return why.length ? {why: why} : {ref: ref, material: material};
  }

  function draw_live(m) {
    const with_map = state.normal_map !== 'none';
    gl.bindFramebuffer(gl.FRAMEBUFFER, live_target.fb);
    gl.viewport(0, 0, N, N);
    gl.clearBufferfv(gl.COLOR, 0, [0, 0, 0, 0]);
    gl.clearBufferfv(gl.DEPTH, 0, [1]);
    gl.activeTexture(gl.TEXTURE0 + UNIT.env);
    gl.bindTexture(gl.TEXTURE_CUBE_MAP, env_texture(state.env));
    if (with_map) {
      gl.activeTexture(gl.TEXTURE0 + UNIT.normal_map);
      gl.bindTexture(gl.TEXTURE_2D, normal_texture(state.normal_map));
    }
    const bg = program('background', false);
    gl.useProgram(bg);
    set_uniform(bg, 'u_tex', m.tex);
    set_uniform(bg, 'u_world_to_env', S.world_to_env);
    set_uniform(bg, 'u_env', {int: UNIT.env});
    gl.disable(gl.DEPTH_TEST);
    gl.bindVertexArray(quad);
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4);
    const sp = program(state.method, with_map), ior = state.ior;
    const channel = state.method === 'dispersion' ? S.dispersion_offsets.map((o) => ior + o) : [ior, ior, ior];
    gl.useProgram(sp);
    const u = {
      u_view_projection: m.view_projection, u_fragcoord_to_ray: m.fragcoord_to_ray, u_eye: m.eye, u_center: S.sphere.center, u_radius: S.sphere.radius,
      u_world_to_env: S.world_to_env, u_env: {int: UNIT.env}, u_normal_map: {int: UNIT.normal_map},
      u_normal_strength: state.strength, u_fresnel_approx: [state.bias, state.scale, state.power],
      u_eta_ratio: S.ior_outside / ior, u_eta_ratios: channel.map((c) => S.ior_outside / c), u_channel_ior: channel,
      u_ior_outside: S.ior_outside, u_absorption: S.absorption, u_bounces: {int: S.bounces}, u_mirror: {int: 0},
    };
    for (const k in u) set_uniform(sp, k, u[k]);
    gl.enable(gl.DEPTH_TEST);
    gl.depthFunc(gl.LESS);
    gl.enable(gl.CULL_FACE);
    gl.cullFace(gl.BACK);
    gl.bindVertexArray(sphere_vao);
    gl.drawArrays(gl.TRIANGLES, 0, mesh.count);
    gl.disable(gl.CULL_FACE);
    gl.disable(gl.DEPTH_TEST);
  }

  function bind_unit(unit, tex) {
    gl.activeTexture(gl.TEXTURE0 + unit);
    gl.bindTexture(gl.TEXTURE_2D, tex);
  }
  function draw_error(ref_tex) {
    gl.bindFramebuffer(gl.FRAMEBUFFER, error_target.fb);
    gl.viewport(0, 0, N, N);
    gl.useProgram(error_prog);
    bind_unit(UNIT.live, live_target.tex);
    bind_unit(UNIT.reference, ref_tex);
    bind_unit(UNIT.coverage, coverage_tex);
    set_uniform(error_prog, 'u_live', {int: UNIT.live});
    set_uniform(error_prog, 'u_reference', {int: UNIT.reference});
    set_uniform(error_prog, 'u_coverage', {int: UNIT.coverage});
    gl.bindVertexArray(quad);
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4);
  }
  function display(slot, tex, mode, flip) {
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.viewport(slot * N, 0, N, N);
    gl.useProgram(display_prog);
    bind_unit(UNIT.error, tex);
    bind_unit(UNIT.lut, lut_tex);
    gl.uniform1i(gl.getUniformLocation(display_prog, 'u_image'), UNIT.error);
    gl.uniform1i(gl.getUniformLocation(display_prog, 'u_lut'), UNIT.lut);
    gl.uniform1i(gl.getUniformLocation(display_prog, 'u_mode'), mode);
    gl.uniform1i(gl.getUniformLocation(display_prog, 'u_flip'), flip ? 1 : 0);
    gl.uniform2i(gl.getUniformLocation(display_prog, 'u_origin'), slot * N, 0);
    gl.uniform1f(gl.getUniformLocation(display_prog, 'u_scale'), Math.pow(2, state.exposure));
    gl.uniform1f(gl.getUniformLocation(display_prog, 'u_heat_max'), state.heat_max);
    gl.bindVertexArray(quad);
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4);
  }
  function clear_slot(slot) {
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.enable(gl.SCISSOR_TEST);
    gl.scissor(slot * N, 0, N, N);
    gl.clearColor(0.2, 0.2, 0.2, 1);
    gl.clear(gl.COLOR_BUFFER_BIT);
    gl.disable(gl.SCISSOR_TEST);
  }

  // Mean and 95th percentile of the error over the region, from a readback of the N x N error
  // image the shader computed (one float readback per frame: 1 MB at 256 x 256, well under a
  // millisecond to sort).
  function error_stats() {
    gl.bindFramebuffer(gl.FRAMEBUFFER, error_target.fb);
    const px = new Float32Array(N * N * 4);
    gl.readPixels(0, 0, N, N, gl.RGBA, gl.FLOAT, px);
    const values = [];
    for (let p = 0; p < N * N; ++p) if (px[4 * p + 1] > 0) values.push(px[4 * p]);
    const sorted = Float32Array.from(values).sort();
    const mean = values.reduce((a, b) => a + b, 0) / Math.max(1, values.length);
    const p95 = sorted.length ? sorted[Math.min(sorted.length - 1, Math.floor(0.95 * sorted.length))] : 0;
    return {mean: mean, p95: p95, pixels: values.length};
  }

  function render() {
    const m = camera_matrices(state.orbit);
    draw_live(m);
    display(0, live_target.tex, 0, false);
    const r = reference_for();
    let stats = null;
    if (r.ref) {
      const ref_tex = reference_texture(r.ref);
      display(1, ref_tex, 0, true);
      draw_error(ref_tex);
      display(2, error_target.tex, 1, false);
      stats = error_stats();
      $('ref_caption').textContent = r.material + (r.material === 'mirror' ? '' : ' IOR ' + r.ref.ior) + ', ' + state.env;
      $('stats').textContent = 'error over the sphere (' + stats.pixels + ' pixels): mean ' + stats.mean.toPrecision(4) +
                               ', p95 ' + stats.p95.toPrecision(4);
      $('no_reference').hidden = true;
    } else {
      clear_slot(1);
      clear_slot(2);
      $('ref_caption').textContent = '(none)';
      $('stats').textContent = 'no error figure: there is no reference for these settings';
      $('no_reference').textContent = 'No reference for the current settings: ' + r.why.join('; ') + '.';
      $('no_reference').hidden = false;
    }
    $('live_caption').textContent = state.method + ', ' + state.env + (state.normal_map !== 'none' ? ', ' + state.normal_map : '');
    const err = gl.getError();
    if (err !== gl.NO_ERROR) throw new Error('WebGL error ' + err);
    return stats;
  }

  function draw_colour_bar() {
    const c = $('colour_bar'), g = c.getContext('2d'), h = c.height, top = 8, bar = h - 2 * top;
    g.fillStyle = '#1b1b1b';
    g.fillRect(0, 0, c.width, h);
    for (let y = 0; y < bar; ++y) {
      const i = Math.round((1 - y / (bar - 1)) * 255);
      g.fillStyle = 'rgb(' + lut[3 * i] + ',' + lut[3 * i + 1] + ',' + lut[3 * i + 2] + ')';
      g.fillRect(0, top + y, 16, 1);
    }
    g.fillStyle = '#ddd';
    g.font = '12px sans-serif';
    g.textBaseline = 'middle';
    for (const t of [0, 0.25, 0.5, 0.75, 1]) g.fillText(String(+(t * state.heat_max).toPrecision(3)), 22, top + (1 - t) * (bar - 1));
  }

  function show_values() {
    for (const k of numeric) {
      const el = $(k);
      if (!el) continue;
      el.value = String(state[k]);
      el.nextElementSibling.textContent = (+state[k]).toFixed(2);
    }
  }
  function update() {
    show_values();
    draw_colour_bar();
    return render();
  }
  for (const k of numeric) {
    const el = $(k);
    if (el) el.addEventListener('input', () => { state[k] = parseFloat(el.value); update(); });
  }
  for (const k of ['env', 'normal_map', 'method', 'heat_max'])
    $(k).addEventListener('change', () => { state[k] = k === 'heat_max' ? parseFloat($(k).value) : $(k).value; update(); });
  $('reset_view').addEventListener('click', () => { state.orbit = S.camera.orbit_deg; update(); });

  // Orbit by drag on the live image, as the seed's spinning camera (about the up axis).
  let drag = null, pending = false;
  canvas.addEventListener('pointerdown', (e) => { if (e.offsetX < N) { drag = e.clientX; canvas.setPointerCapture(e.pointerId); } });
  canvas.addEventListener('pointerup', () => { drag = null; });
  canvas.addEventListener('pointermove', (e) => {
    if (drag === null) return;
    state.orbit = ((state.orbit - 0.5 * (e.clientX - drag)) % 360 + 360) % 360;
    drag = e.clientX;
    if (!pending) { pending = true; requestAnimationFrame(() => { pending = false; update(); }); }
  });

  // ---- test hook: ?capture=1 writes the first frame's 8-bit pixels (base64 RGBA, rows from the top)
  // and its error figures into the DOM for --dump-dom; &then=NAME:VALUE then moves that slider with
  // a real input event and captures again.
  function capture(index, stats) {
    const px = new Uint8Array(N * N * 4), rows = new Uint8Array(N * N * 4);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.readPixels(0, 0, N, N, gl.RGBA, gl.UNSIGNED_BYTE, px);
    for (let y = 0; y < N; ++y) rows.set(px.subarray((N - 1 - y) * N * 4, (N - y) * N * 4), y * N * 4);
    let bin = '';
    for (let i = 0; i < rows.length; i += 8192) bin += String.fromCharCode.apply(null, rows.subarray(i, i + 8192));
    const pre = document.createElement('pre');
    pre.id = 'gb-capture-' + index;
    pre.className = 'capture';
    pre.dataset.reference = stats ? '1' : '0';
    pre.dataset.mean = stats ? String(stats.mean) : '';
    pre.dataset.p95 = stats ? String(stats.p95) : '';
    pre.dataset.ior = String(state.ior);
    pre.textContent = btoa(bin);
    document.body.appendChild(pre);
  }

  try {
    const first = update();
    if (params.get('capture') === '1') {
      capture(0, first);
      const then = params.get('then');
      if (then) {
        const [name, value] = then.split(':');
        $(name).value = value;
        $(name).dispatchEvent(new Event('input'));
        capture(1, render());
      }
    }
    document.body.dataset.ready = '1';
  } finally {
    for (const el of document.querySelectorAll('#captions div')) el.style.width = N + 'px';
  }
})();
