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
  // Entry k of a table of camera uniforms, 51 floats each (live_page.cpp's push_uniforms).
  function uniforms_at(table, k) {
    const at = (offset, n) => table.subarray(51 * k + offset, 51 * k + offset + n);
    return {tex: at(0, 16), view_projection: at(16, 16), fragcoord_to_ray: at(32, 16), eye: at(48, 3)};
  }
  function camera_matrices(orbit_deg) {
    return uniforms_at(camera_table, ((Math.round((orbit_deg - S.camera.orbit_deg) / kOrbitStep) % kOrbitSteps) + kOrbitSteps) % kOrbitSteps);
  }
  // Method dynamic-cube's views of each object's cube (raster_cube_faces() in raster/), computed by
  // the C++ at every position of the offset slider (object 0 moves in the other objects' cubes): each
  // face's camera and the objects it draws, those reaching into its frustum (one bit per object).
  const DC = S.dynamic_cube, cube_table = new Float32Array(bytes_of(DC.faces).buffer), cube_draws = bytes_of(DC.draws);
  function cube_view(offset, viewer, face) {
    const k = DC.steps ? Math.round((offset - DC.offsets[0]) / (DC.offsets[1] - DC.offsets[0]) * DC.steps) : 0;
    const at = (k * S.objects.length + viewer) * 6 + face, mask = at * ((S.objects.length + 7) >> 3);
    const view = uniforms_at(cube_table, at);
    view.draws = (j) => ((cube_draws[mask + (j >> 3)] >> (j & 7)) & 1) === 1;
    return view;
  }
  // Each object's triangles as the raster uploads them (raster_object_mesh() in raster/: a sphere's
  // UV mesh or a mesh object's placed triangles, in float): 6 floats per vertex (position, normal)
  // and 3 indices per triangle, and method two-sided's d_N per vertex.
  function object_mesh(m) {
    const v32 = new Float32Array(bytes_of(m.vertices).buffer), idx = new Uint32Array(bytes_of(m.triangles).buffer);
    const d_n = new Float32Array(bytes_of(m.thickness).buffer);
    // Unindexed, in corner_mesh()'s vertex layout with thickness (raster/): each vertex holds its
    // position, then its triangle's three corner positions, normals and d_N (24 floats), read by
    // sphere.vert (the corners' d_N only by two-sided's, GB_TWO_SIDED).
    const out = new Float32Array(24 * idx.length);
    for (let t = 0, o = 0; t < idx.length; t += 3)
      for (let k = 0; k < 3; ++k) {
        out.set(v32.subarray(6 * idx[t + k], 6 * idx[t + k] + 3), o); o += 3;
        for (let c = 0; c < 3; ++c) { out.set(v32.subarray(6 * idx[t + c], 6 * idx[t + c] + 3), o); o += 3; }
        for (let c = 0; c < 3; ++c) { out.set(v32.subarray(6 * idx[t + c] + 3, 6 * idx[t + c] + 6), o); o += 3; }
        for (let c = 0; c < 3; ++c) out[o++] = d_n[idx[t + c]];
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
  // Programs by method and object: D.programs[method] indexes each distinct text once (texts); the
  // shader method's texts hold the placeholder where the editor's text goes (user_text).
  const P = D.programs;
  const program_cache = {};
  let user_text = D.editor.text, user_generation = 0;
  const with_user = (text, user) => text.split(P.placeholder).join(user);
  function object_program_source(method, object, with_map, user) {
    const p = P[method], f = P.texts[object === 0 && with_map ? p.normal_map : p.objects[object]];
    return {vertex: P.texts[p.vertex], fragment: method === 'shader' ? with_user(f, user) : f};
  }
  // Method two-sided's back-face program of an object (P['two-sided'].back_faces).
  function back_face_program(object) {
    const b = P['two-sided'].back_faces, key = 'back_faces:' + b.objects[object];
    if (!program_cache[key]) program_cache[key] = compile('two-sided back faces', P.texts[b.vertex], P.texts[b.objects[object]]);
    return program_cache[key];
  }
  function program(method, object, with_map) {
    if (method === 'background') {
      if (!program_cache.background) program_cache.background = compile('background', P.background.vertex, P.background.fragment);
      return program_cache.background;
    }
    const p = P[method], fi = object === 0 && with_map ? p.normal_map : p.objects[object];
    const key = method + ':' + fi + (method === 'shader' ? ':' + user_generation : '');
    if (!program_cache[key]) {
      const src = object_program_source(method, object, with_map, user_text);
      program_cache[key] = compile(method, src.vertex, src.fragment);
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
  // Texture units as raster_renderer.cpp: 0 environment, 1 normal map, 2 dynamic-cube's cube of the
  // drawn object, 3 two-sided's back faces of it; then the page's own.
  const UNIT = {env: 0, normal_map: 1, dynamic_cube: 2, back_faces: 3, live: 4, reference: 5, coverage: 6, lut: 7, error: 8};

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
  // The objects' coverage in the references, one mask per offset of object 0.
  const coverage_textures = new Map();
  function coverage_texture(offset) {
    if (!coverage_textures.has(offset)) {
      const c = D.coverage.find((x) => x.offset === offset), t = texture(gl.TEXTURE_2D, gl.NEAREST);
      gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
      gl.texImage2D(gl.TEXTURE_2D, 0, gl.R8, N, N, 0, gl.RED, gl.UNSIGNED_BYTE, bytes_of(c.bytes));
      coverage_textures.set(offset, t);
    }
    return coverage_textures.get(offset);
  }
  const lut = bytes_of(D.colormap.lut);
  const lut_tex = (function () {
    const t = texture(gl.TEXTURE_2D, gl.NEAREST);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGB8, 256, 1, 0, gl.RGB, gl.UNSIGNED_BYTE, lut);
    return t;
  })();

  // A framebuffer drawing into `attach` (an RGBA32F texture or cube face: EXT_color_buffer_float),
  // with a size x size depth buffer of `depth_format` when given.
  function framebuffer(size, depth_format, attach) {
    const fb = gl.createFramebuffer();
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
    attach();
    if (depth_format) {
      const rb = gl.createRenderbuffer();
      gl.bindRenderbuffer(gl.RENDERBUFFER, rb);
      gl.renderbufferStorage(gl.RENDERBUFFER, depth_format, size, size);
      gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, rb);
    }
    if (gl.checkFramebufferStatus(gl.FRAMEBUFFER) !== gl.FRAMEBUFFER_COMPLETE) throw new Error('float framebuffer incomplete');
    return fb;
  }
  function target(depth_format, filter) {
    const tex = float_texture_2d(N, N, null, filter || gl.NEAREST);
    const fb = framebuffer(N, depth_format, () => gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 0));
    return {tex: tex, fb: fb};
  }
  // Method two-sided's back-face target, as back_faces.cpp: frame-sized RGBA32F, filtered linearly
  // (OES_texture_float_linear; the front pass reads the exit normal bilinearly at the projected exit
  // point), a 32-bit float depth buffer keeping the nearest back face.
  const live_target = target(gl.DEPTH_COMPONENT24), error_target = target(null);
  const back_target = target(gl.DEPTH_COMPONENT32F, gl.LINEAR);
  // Method dynamic-cube's cube maps, as dynamic_cubes.cpp: RGBA32F, raster.dynamic_cube.size a side,
  // one per object, two from depth 2 on (a level reads the one before); made when first drawn.
  let cubes = null;
  function cube_maps() {
    if (cubes) return cubes;
    gl.activeTexture(gl.TEXTURE0 + UNIT.dynamic_cube);  // creating a texture binds it to the active unit
    const cube = () => {
      const t = texture(gl.TEXTURE_CUBE_MAP, gl.LINEAR);
      for (let f = 0; f < 6; ++f) gl.texImage2D(gl.TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, gl.RGBA32F, DC.size, DC.size, 0, gl.RGBA, gl.FLOAT, null);
      return t;
    };
    const slots = [S.objects.map(cube)];
    if (DC.depth > 1) slots.push(S.objects.map(cube));
    const fb = framebuffer(DC.size, gl.DEPTH_COMPONENT32F,
                           () => gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_CUBE_MAP_POSITIVE_X, slots[0][0], 0));
    return (cubes = {slots: slots, fb: fb, of_level: (level) => slots[(level - 1) % 2]});
  }

  const quad = gl.createVertexArray();
  gl.bindVertexArray(quad);
  gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer());
  gl.bufferData(gl.ARRAY_BUFFER, new Float32Array([-1, -1, 1, 1, 1, -1, 1, 1, -1, 1, 1, 1, 1, 1, 1, 1]), gl.STATIC_DRAW);
  gl.vertexAttribPointer(0, 4, gl.FLOAT, false, 16, 0);
  gl.enableVertexAttribArray(0);
  const meshes = S.meshes.map((data) => {
    const mesh = object_mesh(data), vao = gl.createVertexArray();
    gl.bindVertexArray(vao);
    gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer());
    gl.bufferData(gl.ARRAY_BUFFER, mesh.vertices, gl.STATIC_DRAW);
    for (let a = 0; a < 8; ++a) {
      gl.vertexAttribPointer(a, 3, gl.FLOAT, false, 96, 12 * a);
      gl.enableVertexAttribArray(a);
    }
    return {vao: vao, count: mesh.count};
  });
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
  // The methods and why some are unavailable come from the C++ (page_methods()).
  const methods = D.methods.filter((m) => m.available).map((m) => m.name);
  const finite = S.environment_distance > 0;
  const state = {
    env: D.environments[0].name, method: S.method, normal_map: S.normal_map || 'none', bias: S.bias, scale: S.scale,
    power: S.power, ior: S.ior, strength: S.normal_strength, exposure: 0, heat_max: 1, orbit: S.camera.orbit_deg,
    distance: S.environment_distance, offset: 0,
  };
  const numeric = ['bias', 'scale', 'power', 'ior', 'strength', 'exposure', 'orbit', 'distance', 'offset'];
  // The grids that have references (one axis at a time from the scene's point, docs/live.md).
  const glass_refs = D.references.filter((r) => r.material === 'glass');
  const at_scene = (r, axis) => ['ior', 'distance', 'offset'].every((k) => k === axis || r[k] === (k === 'offset' ? 0 : k === 'ior' ? S.ior : (finite ? S.environment_distance : 0)));
  const grid_of = (axis) => [...new Set(glass_refs.filter((r) => at_scene(r, axis)).map((r) => r[axis]))].sort((a, b) => a - b);
  const grid = grid_of('ior'), distance_grid = grid_of('distance'), offset_grid = grid_of('offset');
  if (finite) {
    for (const [id, g] of [['distance', distance_grid], ['offset', offset_grid]]) {
      const el = $(id), span = g[g.length - 1] - g[0];
      el.min = String(g[0]);
      el.max = String(g[g.length - 1]);
      el.step = span > 0 ? String(span / S.slider_steps) : '1';
      for (const v of g) $(id + '_grid').appendChild(new Option('', v));
    }
  } else {
    for (const id of ['distance', 'offset']) $(id).closest('label').hidden = true;
  }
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
    if ((k === 'distance' || k === 'offset') && !finite) { url_notes.push(k + '=' + v + ' ignored: the environment is infinitely distant'); continue; }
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
    if (k === 'offset') {
      // Method dynamic-cube's views (and the objects each face draws) exist at the slider's steps
      // only, as the slider moves: an offset between two steps goes to the nearer.
      const step = Number($(k).step), at = Number((lo + Math.round((c - lo) / step) * step).toPrecision(12));
      if (Math.abs(at - c) > 1e-9) url_notes.push(k + '=' + v + ' moved to ' + at + ', the slider\'s nearest step (steps of ' + step + ')');
      state[k] = at;
    }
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
  fill_select('method', D.methods.map((m) => m.name));
  for (const m of D.methods)
    if (!m.available) {
      const o = Array.from($('method').options).find((x) => x.value === m.name);
      o.disabled = true;
      o.textContent = m.name + ' (unavailable)';
      o.title = m.why;
    }
  const unavailable = D.methods.filter((m) => !m.available);
  if (unavailable.length) {
    $('method_note').textContent = 'Not on this page: ' + unavailable.map((m) => m.name + ' (' + m.why + ')').join('; ') + '.';
    $('method_note').hidden = false;
  }
  $('heat_max').value = String(state.heat_max);
  for (const g of grid) $('ior_grid').appendChild(new Option('', g));

  // ---- drawing ----------------------------------------------------------------------------------
  const on_grid = (g, v) => g.some((x) => Math.abs(x - v) < 1e-9);
  function reference_for() {
    const why = [];
    if (state.method === 'normal') why.push('the normal program shows a texture lookup, not a material');
    if (state.normal_map !== 'none' && state.strength !== 0) why.push('references are rendered without a normal map');
    if (Math.abs(state.orbit - S.camera.orbit_deg) > 1e-9) why.push('the camera has been orbited (reset view)');
    const material = state.method === 'reflect' ? 'mirror' : state.method === 'dispersion' ? 'dispersion' : 'glass';
    const distance = finite ? state.distance : 0;
    const ref = D.references.find((r) => r.env === state.env && r.material === material &&
                                         (material === 'mirror' || Math.abs(r.ior - state.ior) < 1e-9) &&
                                         Math.abs(r.distance - distance) < 1e-9 && Math.abs(r.offset - state.offset) < 1e-9);
    if (!ref) {
      const before = why.length;
      if (material !== 'mirror' && !on_grid(grid, state.ior)) why.push('IOR ' + state.ior + ' is not on the grid (' + grid.join(', ') + ')');
      if (finite && !on_grid(distance_grid, state.distance))
        why.push('environment distance ' + state.distance + ' is not on the grid (' + distance_grid.join(', ') + ')');
      if (finite && !on_grid(offset_grid, state.offset)) why.push('offset ' + state.offset + ' is not on the grid (' + offset_grid.join(', ') + ')');
      if (why.length === before)
        why.push('the references vary one axis at a time from the scene\'s point (IOR ' + S.ior +
                 (finite ? ', distance ' + S.environment_distance + ', offset 0' : '') + ')' +
                 (material === 'dispersion' ? ', and dispersive glass along the IOR axis only' : ''));
    }
    return why.length ? {why: why} : {ref: ref, material: material};
  }

  // The uniforms the page's controls change, over the C++'s (raster_object_uniforms()): the
  // Fresnel coefficients and the environment's distance for every object; for object 0 (the
  // subject) its index, glass, the normal-map strength and its offset along S.offset_axis.
  function object_uniforms(k) {
    const u = Object.assign({}, S.objects[k].uniforms);
    u.u_fresnel_approx = [state.bias, state.scale, state.power];
    u.u_env_distance = finite ? state.distance : 0;
    if (k !== 0) return u;
    const ior = state.ior;
    const channel = state.method === 'dispersion' ? S.dispersion_offsets.map((o) => ior + o) : [ior, ior, ior];
    const translate = S.offset_axis.map((a) => state.offset * a);
    Object.assign(u, {
      u_normal_strength: state.strength, u_eta_ratio: S.ior_outside / ior, u_eta_ratios: channel.map((c) => S.ior_outside / c),
      u_channel_ior: channel, u_mirror: {int: 0}, u_translate: translate, u_center: u.u_center.map((c, i) => c + translate[i]),
    });
    return u;
  }

  function bind_unit(unit, tex) {
    gl.activeTexture(gl.TEXTURE0 + unit);
    gl.bindTexture(gl.TEXTURE_2D, tex);
  }
  // An object's program with its uniforms (object_uniforms) and view `m` (camera uniforms), then its triangles.
  function draw_object(prog, k, m) {
    gl.useProgram(prog);
    const u = Object.assign(object_uniforms(k), {
      u_view_projection: m.view_projection, u_fragcoord_to_ray: m.fragcoord_to_ray, u_eye: m.eye,
      u_world_to_env: S.world_to_env, u_env: {int: UNIT.env}, u_normal_map: {int: UNIT.normal_map},
      u_dynamic_cube: {int: UNIT.dynamic_cube}, u_back_faces: {int: UNIT.back_faces},
    });
    for (const name in u) set_uniform(prog, name, u[name]);
    const mesh = meshes[S.objects[k].mesh];
    gl.bindVertexArray(mesh.vao);
    gl.drawArrays(gl.TRIANGLES, 0, mesh.count);
  }
  // The seed's background quad through M_tex (`tex`), depth test off.
  function draw_background(tex) {
    const bg = program('background', 0, false);
    gl.useProgram(bg);
    set_uniform(bg, 'u_tex', tex);
    set_uniform(bg, 'u_world_to_env', S.world_to_env);
    set_uniform(bg, 'u_env', {int: UNIT.env});
    gl.disable(gl.DEPTH_TEST);
    gl.bindVertexArray(quad);
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4);
  }
  // Method two-sided, before object k's front pass (back_faces.cpp): its back faces into back_target
  // (front faces culled, the nearest back face kept), then the texture bound for the front pass.
  function draw_back_faces(k, m) {
    gl.bindFramebuffer(gl.FRAMEBUFFER, back_target.fb);
    gl.viewport(0, 0, N, N);
    gl.clearBufferfv(gl.COLOR, 0, [0, 0, 0, 0]);
    gl.clearBufferfv(gl.DEPTH, 0, [1]);
    gl.enable(gl.DEPTH_TEST);
    gl.depthFunc(gl.LESS);
    gl.enable(gl.CULL_FACE);
    gl.cullFace(gl.FRONT);
    draw_object(back_face_program(k), k, m);
    gl.cullFace(gl.BACK);
    bind_unit(UNIT.back_faces, back_target.tex);
  }
  // Method dynamic-cube, before the frame (dynamic_cubes.cpp): for each level 1 ... depth, each
  // object's six faces get the background, then the other objects reaching into the face, at level 1
  // with the first level's programs (the environment), later with dynamic-cube and its own cube of
  // the level before.
  function draw_cubes(with_map) {
    const c = cube_maps();
    gl.bindFramebuffer(gl.FRAMEBUFFER, c.fb);
    gl.viewport(0, 0, DC.size, DC.size);
    for (let level = 1; level <= DC.depth; ++level)
      for (let i = 0; i < S.objects.length; ++i)
        for (let face = 0; face < 6; ++face) {
          gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_CUBE_MAP_POSITIVE_X + face, c.of_level(level)[i], 0);
          gl.clearBufferfv(gl.DEPTH, 0, [1]);
          const view = cube_view(state.offset, i, face);
          draw_background(view.tex);
          gl.enable(gl.DEPTH_TEST);
          gl.enable(gl.CULL_FACE);
          gl.cullFace(gl.BACK);
          for (let j = 0; j < S.objects.length; ++j) {
            if (!view.draws(j)) continue;
            gl.activeTexture(gl.TEXTURE0 + UNIT.dynamic_cube);
            gl.bindTexture(gl.TEXTURE_CUBE_MAP, level === 1 ? null : c.of_level(level - 1)[j]);
            draw_object(program(level === 1 ? P['dynamic-cube'].first_level : 'dynamic-cube', j, with_map), j, view);
          }
          gl.disable(gl.CULL_FACE);
        }
  }

  function draw_live(m) {
    const with_map = state.normal_map !== 'none';
    gl.activeTexture(gl.TEXTURE0 + UNIT.env);
    gl.bindTexture(gl.TEXTURE_CUBE_MAP, env_texture(state.env));
    if (with_map) {
      gl.activeTexture(gl.TEXTURE0 + UNIT.normal_map);
      gl.bindTexture(gl.TEXTURE_2D, normal_texture(state.normal_map));
    }
    if (state.method === 'dynamic-cube') draw_cubes(with_map);
    const bind_live = () => {
      gl.bindFramebuffer(gl.FRAMEBUFFER, live_target.fb);
      gl.viewport(0, 0, N, N);
    };
    bind_live();
    gl.clearBufferfv(gl.COLOR, 0, [0, 0, 0, 0]);
    gl.clearBufferfv(gl.DEPTH, 0, [1]);
    draw_background(m.tex);
    S.objects.forEach((object, k) => {
      // A mirror reflects only: its front pass reads no back faces (raster_renderer.cpp).
      if (state.method === 'two-sided' && object_uniforms(k).u_mirror.int === 0) {
        draw_back_faces(k, m);
        bind_live();
      }
      if (state.method === 'dynamic-cube') {
        gl.activeTexture(gl.TEXTURE0 + UNIT.dynamic_cube);
        gl.bindTexture(gl.TEXTURE_CUBE_MAP, cubes.of_level(DC.depth)[k]);
      }
      gl.enable(gl.DEPTH_TEST);
      gl.depthFunc(gl.LESS);
      gl.enable(gl.CULL_FACE);
      gl.cullFace(gl.BACK);
      draw_object(program(state.method, k, with_map), k, m);
    });
    gl.disable(gl.CULL_FACE);
    gl.disable(gl.DEPTH_TEST);
  }

  function draw_error(ref, ref_tex) {
    gl.bindFramebuffer(gl.FRAMEBUFFER, error_target.fb);
    gl.viewport(0, 0, N, N);
    gl.useProgram(error_prog);
    const coverage = coverage_texture(ref.offset);  // first: creating a texture binds it to the active unit
    bind_unit(UNIT.live, live_target.tex);
    bind_unit(UNIT.reference, ref_tex);
    bind_unit(UNIT.coverage, coverage);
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
      draw_error(r.ref, ref_tex);
      display(2, error_target.tex, 1, false);
      stats = error_stats();
      $('ref_caption').textContent = r.material + (r.material === 'mirror' ? '' : ' IOR ' + r.ref.ior) +
          (finite ? ', distance ' + r.ref.distance + ', offset ' + r.ref.offset : '') + ', ' + state.env + ', ' + r.ref.label;
      $('ref_caption').dataset.spectral = String(r.ref.spectral);
      $('stats').textContent = 'error over the objects (' + stats.pixels + ' pixels): mean ' + stats.mean.toPrecision(4) +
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
  let last_stats = null;  // the figures of the frame on screen
  function update() {
    show_values();
    draw_colour_bar();
    return (last_stats = render());
  }
  for (const k of numeric) {
    const el = $(k);
    if (el) el.addEventListener('input', () => { state[k] = parseFloat(el.value); update(); });
  }
  for (const k of ['env', 'normal_map', 'method', 'heat_max'])
    $(k).addEventListener('change', () => { state[k] = k === 'heat_max' ? parseFloat($(k).value) : $(k).value; update(); });
  $('reset_view').addEventListener('click', () => { state.orbit = S.camera.orbit_deg; update(); });

  // ---- the shader editor: the user's user_shade() (docs/raster.md "Your own shader") spliced into
  // the shader method's programs where the placeholder stands, recompiled 300 ms after the last
  // edit. A text that does not compile leaves the last good programs and frame in place and lists
  // the compiler's errors by the line of the user's text (the programs head it with #line 1 1).
  const editor = $('shader_text');
  editor.value = D.editor.text;
  $('shader_name').textContent = D.editor.name;
  // ANGLE's log lines: "ERROR: S:L: message", S the source string (1: the user's text).
  function user_errors(log) {
    const out = [];
    for (const line of log.split('\n')) {
      const m = /^(?:ERROR|WARNING): (\d+):(\d+): (.*)$/.exec(line.trim());
      if (!m) { if (line.trim()) out.push(line.trim()); continue; }
      out.push(m[1] === '1' ? 'line ' + m[2] + ': ' + m[3]
                            : 'after your text (does it define vec3 user_shade(Surface s)?): ' + m[3]);
    }
    return out;
  }
  let compiles = 0;  // texts the editor has compiled (the test hook reports it)
  function try_compile(text) {
    ++compiles;
    const with_map = state.normal_map !== 'none', built = [];
    try {
      S.objects.forEach((o, k) => {
        const src = object_program_source('shader', k, with_map, text), prog = gl.createProgram();
        for (const [type, t] of [[gl.VERTEX_SHADER, src.vertex], [gl.FRAGMENT_SHADER, src.fragment]]) {
          const sh = gl.createShader(type);
          gl.shaderSource(sh, t);
          gl.compileShader(sh);
          if (!gl.getShaderParameter(sh, gl.COMPILE_STATUS)) throw {log: gl.getShaderInfoLog(sh)};
          gl.attachShader(prog, sh);
        }
        gl.linkProgram(prog);
        if (!gl.getProgramParameter(prog, gl.LINK_STATUS)) throw {log: gl.getProgramInfoLog(prog)};
        built.push(prog);
      });
    } catch (e) {
      for (const prog of built) gl.deleteProgram(prog);
      if (e.log === undefined) throw e;
      return user_errors(e.log);
    }
    for (const prog of built) gl.deleteProgram(prog);  // program() builds them again under the new generation
    return [];
  }
  let edit_timer = null;
  function apply_edit() {
    clearTimeout(edit_timer);
    edit_timer = null;
    const errors = try_compile(editor.value);
    $('shader_errors').textContent = errors.join('\n');
    $('shader_errors').hidden = errors.length === 0;
    $('shader_status').textContent = errors.length ? 'does not compile: the last good frame stays' : 'compiled';
    if (errors.length) return null;
    user_text = editor.value;
    ++user_generation;
    state.method = 'shader';
    $('method').value = 'shader';
    return update();
  }
  // After a compile from the editor's own delay, with the frame's figures (the test hook's capture).
  let after_edit = null;
  const kEditDelayMs = 300;
  editor.addEventListener('input', () => {
    clearTimeout(edit_timer);
    edit_timer = setTimeout(() => {
      const stats = apply_edit();
      if (after_edit) after_edit(stats || last_stats);
    }, kEditDelayMs);
  });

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
  // a real input event and captures again; &typed=TEXT then types TEXT into the editor as four input
  // events in one task, captures at once and again when the editor's delay has run out (the browser
  // runs with a virtual time budget).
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
    pre.dataset.shaderErrors = $('shader_errors').textContent;
    pre.dataset.compiles = String(compiles);
    pre.textContent = btoa(bin);
    document.body.appendChild(pre);
  }

  try {
    const first = update();
    if (params.get('capture') === '1') {
      capture(0, first);
      // then=NAME:VALUE, repeatable, each captured: a slider gets a real input event, a menu (the
      // program, say) a change event; the editor (shader_text) its text, compiled at once instead
      // of after the edit's delay.
      params.getAll('then').forEach((then, i) => {
        const at = then.indexOf(':'), name = then.slice(0, at), value = then.slice(at + 1);
        $(name).value = value;
        $(name).dispatchEvent(new Event($(name).tagName === 'SELECT' ? 'change' : 'input'));
        if (name === 'shader_text') capture(i + 1, apply_edit() || last_stats);
        else capture(i + 1, render());
      });
      const typed = params.get('typed'), next = 1 + params.getAll('then').length;
      if (typed !== null) {
        for (const part of [0.25, 0.5, 0.75, 1]) {
          editor.value = typed.slice(0, Math.round(part * typed.length));
          editor.dispatchEvent(new Event('input'));
        }
        capture(next, last_stats);
        after_edit = (stats) => capture(next + 1, stats);
      }
    }
    document.body.dataset.ready = '1';
  } finally {
    for (const el of document.querySelectorAll('#captions div')) el.style.width = N + 'px';
  }
})();
