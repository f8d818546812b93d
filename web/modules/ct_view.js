// A CT slice's page (guide chapter II, Figure 1 in the browser): the
// dataset the slice belongs to, resliced by the server in a standard plane
// at the slider's position, windowed, with the contour of a bone model of
// the same subject drawn over it (/api/ct/{id}/slice.png; the planes'
// ranges and the overlays come from /api/ct/{id}/dataset.json).
import { fetchJson, setState } from './viewer3d.js';

const preview = document.getElementById('preview');
const id = preview.dataset.id;
const plane = document.getElementById('plane');
const position = document.getElementById('position');
const positionMm = document.getElementById('position-mm');
const windowPreset = document.getElementById('window');
const overlay = document.getElementById('overlay');
const image = document.getElementById('slice');
let dataset = null;
let pending = null;

function setRange() {
  const range = dataset.planes[plane.value];
  position.min = range.min;
  position.max = range.max;
  position.step = range.step;
  position.value = (range.centre ?? (range.min + range.max) / 2).toFixed(3);
}

function sliceUrl() {
  const query = new URLSearchParams({ plane: plane.value, at: position.value, window: windowPreset.value });
  if (overlay.value) query.set('overlay', overlay.value);
  return `/api/ct/${id}/slice.png?${query}`;
}

function update() {
  positionMm.textContent = Number(position.value).toFixed(1);
  const url = sliceUrl();
  if (pending === url) return;
  pending = url;
  preview.dataset.state = 'loading';
  image.src = url;
}

image.addEventListener('load', () => {
  image.dataset.src = image.getAttribute('src');
  setState(preview, 'ready');
});
image.addEventListener('error', () => {
  setState(preview, 'error', `${image.getAttribute('src')} did not load`);
  console.error(`slice ${image.getAttribute('src')} did not load`);
});

try {
  setState(preview, 'loading');
  dataset = await fetchJson(`/api/ct/${id}/dataset.json`);
  // One choice per bone, side and resolution (the same model in STL, SURF and VRML draws the same contour).
  const seen = new Set();
  for (const o of dataset.overlays || []) {
    const label = [o.bone, o.side, o.resolution].filter(Boolean).join(' ') || o.path;
    if (seen.has(label)) continue;
    seen.add(label);
    const option = document.createElement('option');
    option.value = o.id;
    option.textContent = label;
    overlay.append(option);
  }
  setRange();
  plane.addEventListener('change', () => { setRange(); update(); });
  position.addEventListener('input', update);
  windowPreset.addEventListener('change', update);
  overlay.addEventListener('change', update);
  update();
} catch (error) {
  setState(preview, 'error', error.message);
  console.error(error);
}
