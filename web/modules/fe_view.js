// An FE mesh's page (guide chapter IV): the boundary surface coloured by
// Young's modulus or by material, with the colour bar of the legend the
// server puts in the glTF scene's extras (vakhum_legend: quantity, unit,
// min, max, stops, materials). The level switcher is links on the page.
import { createViewer, setState } from './viewer3d.js';

const preview = document.getElementById('preview');
const viewer = createViewer(preview.querySelector('.stage'));
const bar = document.getElementById('colour-bar');
const colour = document.getElementById('colour');
const wireframe = document.getElementById('wireframe');
let shown = null;

function number(value) {
  return Math.abs(value) >= 100 ? value.toFixed(0) : Math.abs(value) >= 1 ? value.toFixed(1) : value.toPrecision(2);
}

function drawBar(legend) {
  bar.replaceChildren();
  if (!legend) { bar.hidden = true; return; }
  const title = document.createElement('div');
  title.className = 'title';
  title.textContent = legend.quantity === 'material' ? `Material (E, ${legend.unit})`
                                                     : `${legend.quantity}${legend.unit ? ` (${legend.unit})` : ''}`;
  bar.append(title);
  if (Array.isArray(legend.materials) && legend.materials.length && legend.quantity === 'material') {
    const list = document.createElement('ul');
    list.className = 'swatches';
    const step = Math.max(1, Math.ceil(legend.materials.length / 12));
    legend.materials.filter((_, i) => i % step === 0).forEach((m) => {
      const item = document.createElement('li');
      item.innerHTML = '<span class="swatch"></span>';
      item.firstChild.style.background = m.colour;
      item.append(` ${m.id}: ${number(m.E)}`);
      list.append(item);
    });
    bar.append(list);
  } else {
    const ramp = document.createElement('div');
    ramp.className = 'ramp';
    const stops = legend.stops && legend.stops.length ? legend.stops : ['#440154', '#21918c', '#fde725'];
    ramp.style.background = `linear-gradient(to top, ${stops.join(', ')})`;
    const labels = document.createElement('div');
    labels.className = 'labels';
    for (const value of [legend.max, (legend.min + legend.max) / 2, legend.min]) {
      const label = document.createElement('span');
      label.textContent = number(value);
      labels.append(label);
    }
    const body = document.createElement('div');
    body.className = 'body';
    body.append(ramp, labels);
    bar.append(body);
  }
  bar.hidden = false;
}

async function show(quantity) {
  setState(preview, 'loading');
  const url = `${preview.dataset.glb}?color=${encodeURIComponent(quantity)}`;
  try {
    const gltf = await viewer.load(url);
    if (shown) viewer.scene.remove(shown);
    const first = !shown;
    shown = gltf.scene;
    viewer.scene.add(shown);
    viewer.setWireframe(shown, wireframe.checked);
    if (first) viewer.frame(shown);
    drawBar(gltf.scene.userData.vakhum_legend);
    setState(preview, 'ready');
  } catch (error) {
    setState(preview, 'error', error.message);
    console.error(error);
  }
}

colour.addEventListener('change', () => show(colour.value));
wireframe.addEventListener('change', () => shown && viewer.setWireframe(shown, wireframe.checked));
await show(colour.value);
window.vakhumViewer = viewer;
