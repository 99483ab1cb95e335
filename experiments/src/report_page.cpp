// The report page's stylesheet and script, kept here as text so the page stays one file.
#include "report_detail.h"

namespace glassbench::report_detail {

std::string_view report_style() {
    return R"css(
body { font: 14px/1.4 "DejaVu Sans", sans-serif; margin: 1.5em; color: #222; background: #fafafa; }
h1 { font-size: 1.5em; } h2 { margin-top: 1.6em; border-bottom: 1px solid #ccc; }
.controls { display: flex; flex-wrap: wrap; gap: 1.2em; align-items: center; margin: 0.8em 0; }
.images { display: grid; grid-template-columns: repeat(auto-fit, minmax(200px, 1fr)); gap: 0.8em; }
figure { margin: 0; } figcaption { font-size: 0.9em; color: #555; }
canvas, .images img { width: 100%; image-rendering: pixelated; background: #000; display: block; }
.images img { background: none; image-rendering: auto; }
table { border-collapse: collapse; margin: 0.5em 0 1em; font-size: 0.9em; }
th, td { border: 1px solid #ccc; padding: 0.2em 0.5em; text-align: right; }
thead th, tbody th { background: #eee; text-align: left; }
#overview tbody tr { cursor: pointer; } #overview tr.selected td { background: #dde8f8; }
.chart img { width: 100%; max-width: 860px; height: auto; background: #fff; }
pre { background: #fff; border: 1px solid #ddd; padding: 0.5em; overflow: auto; max-height: 20em; }
)css";
}

std::string_view report_script() {
    return R"js(
(function () {
  'use strict';
  const data = JSON.parse(document.getElementById('gb-data').textContent);
  const body = document.body;
  const $ = (id) => document.getElementById(id);
  // Every image's base64 RGBE is decoded to bytes once; a length mismatch leaves it undecoded.
  const bytes = {};
  let decoded = 0;
  for (const [id, im] of Object.entries(data.images)) {
    const bin = atob(im.rgbe);
    if (bin.length !== im.w * im.h * 4) continue;
    const b = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; ++i) b[i] = bin.charCodeAt(i);
    bytes[id] = b;
    decoded += 1;
  }
  body.dataset.images = String(Object.keys(data.images).length);
  body.dataset.decoded = String(decoded);
  // RGBE (Ward 1991): channel = (mantissa + 0.5) * 2^(exponent - 136); exponent 0 is black.
  const unit = new Float32Array(256);
  for (let e = 1; e < 256; ++e) unit[e] = Math.pow(2, e - 136);
  const srgb = (v) => (v <= 0.0031308 ? 12.92 * v : 1.055 * Math.pow(v, 1 / 2.4) - 0.055);

  function draw(canvas, id) {
    const im = data.images[id], b = bytes[id];
    canvas.dataset.drawn = '';
    if (!b) return;
    canvas.width = im.w;
    canvas.height = im.h;
    const ctx = canvas.getContext('2d');
    const out = ctx.createImageData(im.w, im.h);
    const gain = Math.pow(2, Number($('exposure').value));
    for (let p = 0; p < b.length; p += 4) {
      const f = unit[b[p + 3]] * gain;
      for (let c = 0; c < 3; ++c) out.data[p + c] = Math.round(255 * Math.min(1, Math.max(0, srgb((b[p + c] + 0.5) * f))));
      out.data[p + 3] = 255;
    }
    ctx.putImageData(out, 0, 0);
    canvas.dataset.drawn = id;
  }

  const state = { row: 0, approx: false };
  function drawFlip() {
    const r = data.rows[state.row];
    draw($('ab'), state.approx ? r.approx : r.reference);
    $('ab-label').textContent = state.approx ? 'B: approximation' : 'A: reference';
  }
  function drawAll() {
    const r = data.rows[state.row];
    draw($('ref'), r.reference);
    draw($('approx'), r.approx);
    drawFlip();
    $('exposure-value').textContent = Number($('exposure').value).toFixed(1) + ' stops';
  }
  function show(row) {
    state.row = row;
    const r = data.rows[row];
    drawAll();
    const heat = $('heatmap');
    heat.hidden = !r.heatmap;
    if (r.heatmap) heat.src = data.heatmaps[r.heatmap];
    $('approx-caption').textContent = 'Approximation: ' + r.method;
    for (const el of document.querySelectorAll('.row-detail')) el.hidden = Number(el.dataset.row) !== row;
    for (const el of document.querySelectorAll('#overview tbody tr')) el.classList.toggle('selected', Number(el.dataset.row) === row);
    body.dataset.row = String(row);
  }
  function fillPoints(method, row) {
    const select = $('point');
    select.textContent = '';
    data.rows.forEach((r, k) => {
      if (r.method !== method) return;
      const option = document.createElement('option');
      option.value = String(k);
      option.textContent = r.label;
      select.appendChild(option);
    });
    select.value = String(row === undefined ? select.options[0].value : row);
    show(Number(select.value));
  }

  $('method').addEventListener('change', (e) => fillPoints(e.target.value));
  $('point').addEventListener('change', (e) => show(Number(e.target.value)));
  $('exposure').addEventListener('input', drawAll);
  $('flip').addEventListener('click', () => { state.approx = !state.approx; drawFlip(); });
  document.addEventListener('keydown', (e) => {
    if (e.key === 'f' && e.target.tagName !== 'INPUT') { state.approx = !state.approx; drawFlip(); }
  });
  for (const el of document.querySelectorAll('#overview tbody tr')) {
    el.addEventListener('click', () => {
      const row = Number(el.dataset.row);
      $('method').value = data.rows[row].method;
      fillPoints(data.rows[row].method, row);
    });
  }
  // A link may name the view: #row=K&exposure=E&flip=b (each part optional).
  const hash = new URLSearchParams(location.hash.slice(1));
  const first = Math.min(Math.max(0, Math.floor(Number(hash.get('row')) || 0)), data.rows.length - 1);
  if (hash.has('exposure')) $('exposure').value = hash.get('exposure');
  state.approx = hash.get('flip') === 'b';
  $('method').value = data.rows[first].method;
  fillPoints(data.rows[first].method, first);
  body.dataset.ready = '1';
})();
)js";
}

}  // namespace glassbench::report_detail
