(function () {
  'use strict';
  const data = JSON.parse(document.getElementById('gb-data').textContent);
  const body = document.body;
  const $ = (id) => document.getElementById(id);
  // Every image's base64 RGBE is decoded to linear float RGBA once (page_data.js); a length mismatch
  // leaves it undecoded.
  const rgba = {};
  let decoded = 0;
  for (const [id, im] of Object.entries(data.images)) {
    const b = glassbench_page_data.bytes_of(im.rgbe);
    if (b.length !== im.w * im.h * 4) continue;
    rgba[id] = glassbench_page_data.rgbe_to_rgba(b);
    decoded += 1;
  }
  body.dataset.images = String(Object.keys(data.images).length);
  body.dataset.decoded = String(decoded);
  const srgb = (v) => (v <= 0.0031308 ? 12.92 * v : 1.055 * Math.pow(v, 1 / 2.4) - 0.055);

  function draw(canvas, id) {
    const im = data.images[id], f = rgba[id];
    canvas.dataset.drawn = '';
    if (!f) return;
    canvas.width = im.w;
    canvas.height = im.h;
    const ctx = canvas.getContext('2d');
    const out = ctx.createImageData(im.w, im.h);
    const gain = Math.pow(2, Number($('exposure').value));
    for (let p = 0; p < f.length; p += 4) {
      for (let c = 0; c < 3; ++c) out.data[p + c] = Math.round(255 * Math.min(1, Math.max(0, srgb(f[p + c] * gain))));
      out.data[p + 3] = 255;
    }
    ctx.putImageData(out, 0, 0);
    canvas.dataset.drawn = id;
  }

  // Every image is shown at an integer zoom of its pixels (pixelated, never resampled): the largest
  // that fits its figure, at least 1 (wider images scroll). A click on a figure widens it to the
  // page's full width and back.
  function zoomTo(el, naturalWidth, beside) {
    if (!naturalWidth) return;
    const room = el.closest('figure').clientWidth - (beside ? beside.offsetWidth + 12 : 0);
    const zoom = Math.max(1, Math.floor(room / naturalWidth));
    el.style.width = String(naturalWidth * zoom) + 'px';
    el.dataset.zoom = String(zoom);
  }
  function zoomAll() {
    for (const id of ['ref', 'approx', 'ab']) zoomTo($(id), $(id).width);
    const heat = $('heatmap');
    if (heat.complete && heat.naturalWidth) zoomTo(heat, heat.naturalWidth, $('heatmap-legend'));
  }
  for (const figure of document.querySelectorAll('.images figure')) {
    figure.addEventListener('click', (e) => {
      if (e.target.closest('.legend')) return;
      figure.classList.toggle('full');
      zoomAll();
    });
  }
  window.addEventListener('resize', zoomAll);
  $('heatmap').addEventListener('load', zoomAll);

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
    zoomAll();
    $('exposure-value').textContent = Number($('exposure').value).toFixed(1) + ' stops';
  }
  function show(row) {
    state.row = row;
    const r = data.rows[row];
    drawAll();
    const heat = $('heatmap');
    heat.hidden = !r.heatmap;
    if (r.heatmap) heat.src = data.heatmaps[r.heatmap];
    $('heatmap-legend').innerHTML = r.legend || '';
    $('approx-caption').textContent = 'Approximation: ' + r.method;
    $('ref-caption').textContent = r.reference_label ? 'Reference: ' + r.reference_label : 'Reference';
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
