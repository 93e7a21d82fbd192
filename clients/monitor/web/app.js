// skylink-monitor's live fleet map: polls /api/fleet for what changed since its last
// revision (compact deltas), draws every UAV on the coverage map of /api/map, and follows
// one UAV through /api/uav. docs/monitor.md, "Web page".
'use strict';

const POLL_MS = 400;   // at least twice a second
const TRAIL = 8;       // positions kept per UAV for its trail
const STATES = ['accepted', 'connected', 'disconnected', 'done', 'expired', 'rejected', 'lost'];
const css = getComputedStyle(document.documentElement);
const COLOR = Object.fromEntries(STATES.map((s) => [s, css.getPropertyValue('--' + s).trim()]));

const canvas = document.getElementById('map');
const ctx = canvas.getContext('2d');
const dots = new Map();  // uav_id -> {state, x, y, trail: [[x, y], ...]}
let map = null;          // /api/map
let background = null;   // the coverage map, drawn once
let revision = 0;
let selected = null;
let updates = [];        // times of the last updates, for updates / s

const $ = (id) => document.getElementById(id);

function toPixel(x_m, y_m) {
  const g = map.grid;
  const w = (g.nx - 1) * g.step_m, h = (g.ny - 1) * g.step_m;
  return [((x_m - g.x_min_m) / w) * canvas.width, (1 - (y_m - g.y_min_m) / h) * canvas.height];
}

// Serving cells in well-spread pale hues; coverage holes grey, with a hint of the hue.
function cellColour(index, hole) {
  const hue = (index * 137.508) % 360;
  return hslToRgb(hue / 360, hole ? 0.08 : 0.38, hole ? 0.52 : 0.84);
}

function hslToRgb(h, s, l) {
  const f = (n) => {
    const k = (n + h * 12) % 12;
    const a = s * Math.min(l, 1 - l);
    return Math.round(255 * (l - a * Math.max(-1, Math.min(k - 3, 9 - k, 1))));
  };
  return [f(0), f(8), f(4)];
}

function drawBackground() {
  const g = map.grid;
  const grid = document.createElement('canvas');
  grid.width = g.nx;
  grid.height = g.ny;
  const image = grid.getContext('2d').createImageData(g.nx, g.ny);
  for (let j = 0; j < g.ny; ++j) {
    for (let i = 0; i < g.nx; ++i) {
      const k = j * g.nx + i;
      const [r, gr, b] = cellColour(g.serving[k], g.hole[k] === 1);
      const p = ((g.ny - 1 - j) * g.nx + i) * 4;  // north up
      image.data[p] = r;
      image.data[p + 1] = gr;
      image.data[p + 2] = b;
      image.data[p + 3] = 255;
    }
  }
  grid.getContext('2d').putImageData(image, 0, 0);
  background = document.createElement('canvas');
  background.width = canvas.width;
  background.height = canvas.height;
  const b = background.getContext('2d');
  b.imageSmoothingEnabled = false;
  b.drawImage(grid, 0, 0, canvas.width, canvas.height);
  // Sites (one triangle each) and cell ids, set off along each cell's boresight.
  b.font = '9px system-ui, sans-serif';
  b.textAlign = 'center';
  b.textBaseline = 'middle';
  const sites = new Map();
  for (const c of map.cells) sites.set(c.site_id, c);
  for (const c of sites.values()) {
    const [x, y] = toPixel(c.x_m, c.y_m);
    b.fillStyle = '#111';
    b.beginPath();
    b.moveTo(x, y - 5);
    b.lineTo(x - 4.5, y + 3.5);
    b.lineTo(x + 4.5, y + 3.5);
    b.closePath();
    b.fill();
  }
  b.fillStyle = '#23303c';
  for (const c of map.cells) {
    const [x, y] = toPixel(c.x_m, c.y_m);
    const a = (c.azimuth_deg * Math.PI) / 180;
    b.fillText(String(c.cell_id), x + 15 * Math.cos(a), y - 15 * Math.sin(a));
  }
  $('map-caption').textContent =
    `altitude ${map.altitude_m} m, ${map.cells.length} cells, grid ${map.grid.step_m} m; ` +
    `coverage holes: rate below ${map.target_rate_bps / 1000} kbit/s`;
}

function draw() {
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  if (background) ctx.drawImage(background, 0, 0);
  if (!map) return;
  ctx.lineWidth = 1;
  for (const d of dots.values()) {
    if (d.trail.length < 2) continue;
    ctx.strokeStyle = COLOR[d.state] + '99';
    ctx.beginPath();
    d.trail.forEach(([x, y], i) => {
      const [px, py] = toPixel(x, y);
      if (i === 0) ctx.moveTo(px, py); else ctx.lineTo(px, py);
    });
    ctx.stroke();
  }
  for (const [id, d] of dots) {
    if (d.x === undefined) continue;
    const [px, py] = toPixel(d.x, d.y);
    ctx.fillStyle = COLOR[d.state];
    ctx.beginPath();
    ctx.arc(px, py, id === selected ? 6.5 : 4, 0, 2 * Math.PI);
    ctx.fill();
    ctx.strokeStyle = id === selected ? '#000' : '#fff';
    ctx.lineWidth = id === selected ? 2.5 : 1;
    ctx.stroke();
    ctx.lineWidth = 1;
  }
}

function applyFleet(f) {
  if (f.full) dots.clear();
  for (const id of f.removed) dots.delete(id);
  for (const [id, s, x, y] of f.dots) {
    const state = f.states[s];
    let d = dots.get(id);
    if (!d) {
      d = { state, trail: [] };
      dots.set(id, d);
    }
    d.state = state;
    if (x !== undefined && (d.x !== x || d.y !== y)) {
      d.x = x;
      d.y = y;
      d.trail.push([x, y]);
      if (d.trail.length > TRAIL) d.trail.shift();
    }
  }
  revision = f.revision;
  $('uav-count').textContent = dots.size;
  for (const s of STATES) $('count-' + s).textContent = f.counts[s];
  $('rate-kpis').textContent = f.rates.kpis_per_s.toFixed(0);
  $('kpi-sample').textContent = '1 in ' + f.rates.sample_modulus;
  const now = performance.now();
  updates.push(now);
  updates = updates.filter((t) => now - t <= 5000);
  const span = (updates[updates.length - 1] - updates[0]) / 1000;
  $('rate-updates').textContent = span > 0 ? ((updates.length - 1) / span).toFixed(1) : '-';
}

function setValue(id, value, text) {
  const cell = $(id);
  cell.dataset.value = value === null || value === undefined ? '' : String(value);
  cell.textContent = text;
}

function chart(id, xs, ys, label, digits) {
  const c = $(id);
  const g = c.getContext('2d');
  g.clearRect(0, 0, c.width, c.height);
  g.fillStyle = '#4a5968';
  g.font = '10px system-ui, sans-serif';
  g.textAlign = 'left';  // the context keeps the last call's alignment
  g.fillText(label, 4, 11);
  if (ys.length === 0) return;
  let lo = Math.min(...ys), hi = Math.max(...ys);
  if (hi - lo < 1e-9) { lo -= 1; hi += 1; }
  const x0 = xs[0], x1 = Math.max(xs[xs.length - 1], x0 + 1);
  const left = 44, right = c.width - 6, top = 16, bottom = c.height - 14;
  g.textAlign = 'right';
  g.fillText(hi.toFixed(digits), left - 4, top + 4);
  g.fillText(lo.toFixed(digits), left - 4, bottom);
  g.textAlign = 'left';
  g.fillText('segment ' + x0, left, c.height - 2);
  g.textAlign = 'right';
  g.fillText(String(x1), right, c.height - 2);
  g.strokeStyle = '#d5dbe1';
  g.strokeRect(left, top, right - left, bottom - top);
  g.strokeStyle = '#2f80ed';
  g.lineWidth = 1.5;
  g.beginPath();
  xs.forEach((x, i) => {
    const px = left + ((x - x0) / (x1 - x0)) * (right - left);
    const py = bottom - ((ys[i] - lo) / (hi - lo)) * (bottom - top);
    if (i === 0) g.moveTo(px, py); else g.lineTo(px, py);
  });
  g.stroke();
}

function showDetail(u) {
  $('detail').hidden = false;
  $('detail-uav').textContent = u.uav_id;
  setValue('detail-state', u.state, u.state);
  const k = u.latest;
  setValue('detail-segment', k ? k.segment_index : null,
           k ? `${k.segment_index + 1} of ${u.segments}` : `- of ${u.segments}`);
  setValue('detail-cell', k ? k.serving_cell : null, k ? (k.serving_cell < 0 ? 'none' : k.serving_cell) : '-');
  setValue('detail-sinr', k ? k.mean_sinr_dB : null, k ? k.mean_sinr_dB.toFixed(2) + ' dB' : '-');
  setValue('detail-rate', k ? k.mean_rate_bps : null, k ? (k.mean_rate_bps / 1000).toFixed(1) + ' kbit/s' : '-');
  setValue('detail-rho', k ? k.rho_d : null, k ? k.rho_d.toFixed(3) : '-');
  const speed = k && k.duration_s > 0 ? k.distance_m / k.duration_s : null;
  setValue('detail-speed', speed, speed === null ? '-' : speed.toFixed(1) + ' m/s');
  setValue('detail-handovers', k ? k.ho_count_total : null, k ? String(k.ho_count_total) : '-');
  setValue('detail-disconnected', u.disconnected_s, u.disconnected_s.toFixed(1) + ' s');
  $('detail-reason-row').hidden = !u.reason;
  $('detail-reason').textContent = u.reason;
  const h = u.history;
  chart('chart-sinr', h.segment_index, h.mean_sinr_dB, 'mean SINR, dB', 1);
  chart('chart-rate', h.segment_index, h.mean_rate_bps.map((r) => r / 1000), 'mean rate, kbit/s', 0);
  chart('chart-speed', h.segment_index, h.mean_speed_mps, 'speed, m/s', 1);
  chart('chart-handovers', h.segment_index, h.ho_count_total, 'handovers since the start', 0);
}

async function getJson(url) {
  const response = await fetch(url, { cache: 'no-store' });
  if (!response.ok) throw new Error(`${url}: HTTP ${response.status}`);
  return response.json();
}

async function poll() {
  try {
    applyFleet(await getJson('/api/fleet?since=' + revision));
    if (selected !== null) {
      try {
        showDetail(await getJson('/api/uav?id=' + selected));
      } catch (e) {
        $('detail-state').textContent = 'not known to the monitor';
      }
    }
    $('link-state').textContent = `live, revision ${revision}`;
    $('link-state').classList.remove('down');
    document.body.dataset.ready = '1';
  } catch (e) {
    $('link-state').textContent = 'monitor unreachable: ' + e.message;
    $('link-state').classList.add('down');
  }
  draw();
  setTimeout(poll, POLL_MS);
}

canvas.addEventListener('click', (event) => {
  if (!map) return;
  const r = canvas.getBoundingClientRect();
  const cx = ((event.clientX - r.left) / r.width) * canvas.width;
  const cy = ((event.clientY - r.top) / r.height) * canvas.height;
  let best = null, bestD = 12 * 12;
  for (const [id, d] of dots) {
    if (d.x === undefined) continue;
    const [px, py] = toPixel(d.x, d.y);
    const dd = (px - cx) ** 2 + (py - cy) ** 2;
    if (dd < bestD) { best = id; bestD = dd; }
  }
  selected = best;
  $('detail').hidden = best === null;
  draw();
});
$('detail-close').addEventListener('click', () => {
  selected = null;
  $('detail').hidden = true;
  draw();
});

(async function start() {
  const wanted = new URLSearchParams(location.search).get('uav');
  if (wanted !== null && /^\d+$/.test(wanted)) selected = Number(wanted);
  try {
    map = await getJson('/api/map');
    drawBackground();
  } catch (e) {
    $('map-caption').textContent = 'no coverage map: ' + e.message;
  }
  poll();
})();
